#pragma once
/// The observer's truth (observer_truth.h) of four runs at once, one run per lane (run_lanes.h):
/// J(eta) (nu_dot_plant - nu_dot_model), the plant's acceleration under the applied force and
/// delta less what the controller's model predicts from the same state and force. A study whose
/// plants differ from the controllers' model (a robustness study varies the plant) needs it at
/// every control period, for the observer's error metric. Each lane gives exactly the bits of
/// detail::observer_truth(model, attitude, nu, tau, plant.nu_dot(attitude, nu, tau, delta)):
/// the same model code (vehicle_dynamics.h) in lanes. Private to the library.

#include <vector>

#include "uuvtrack/model/vehicle_model.h"
#include "model/run_lanes.h"
#include "model/vehicle_dynamics.h"

namespace uuvtrack {

/// One run's state, applied force and delta at the control instant.
struct ObserverTruthInputs {
  const Attitude* attitude = nullptr;  ///< the plant's attitude at the instant
  const double* nu = nullptr;          ///< the body velocity (6 values; m/s, rad/s)
  const double* tau = nullptr;         ///< the applied force (6 values; N, N m)
  const double* delta = nullptr;       ///< the plant's delta (6 values; m/s^2, rad/s^2)
};

class ObserverTruthLanes {
 public:
  /// Whether these runs can share the lanes: one to kRunLanes of them, the plants of one shape
  /// and the models of one shape (the plants' shape and the models' may differ).
  static bool can_share(const std::vector<const VehicleModel*>& plants,
                        const std::vector<const VehicleModel*>& models);
  /// Lane `lane`'s plant and controller's model (shapes as can_share says, else
  /// std::invalid_argument).
  void set_run(int lane, const VehicleModel& plant, const VehicleModel& model);
  /// Every lane's observer's truth (m/s^2, rad/s^2: J times an acceleration, as delta is).
  void compute(const ObserverTruthInputs (&in)[kRunLanes], Vec6 (&out)[kRunLanes]) const;
  /// Forces the SSE2 build (false) or the widest one this processor runs (true), for tests.
  void use_widest(bool widest) { widest_ = widest; }

 private:
  VehicleConstants<RunLanes> plant_{}, model_{};
  VehicleShape plant_shape_, model_shape_;
  bool shapes_set_ = false;
  bool widest_ = true;
};

}  // namespace uuvtrack
