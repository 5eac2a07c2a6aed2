#pragma once
/// The tracking errors (tracking_error.h) of four runs at once, one run per lane: eta_e,
/// omega_e and Theta_e from each run's measured state, attitude and reference sample, for
/// controllers' models of one shape (any vehicle: vehicle_dynamics.h). The arithmetic is the
/// model's own J(eta) and Theta in set_tracking_error's order, so each lane gets exactly the
/// bits of its own set_tracking_error. For a study's runs in lanes (simulation_lanes.h).

#include <vector>

#include "model/vehicle_dynamics.h"
#include "simulation/plant_lanes.h"
#include "simulation/simulation_loop.h"

namespace uuvtrack {

class TrackingErrorLanes {
 public:
  /// Whether these models can share lanes: 1 to kRunLanes of them, all of one shape.
  static bool can_share(const std::vector<const VehicleModel*>& models);

  /// Lane `lane`'s model (one can_share accepted).
  void set_model(int lane, const VehicleModel& model);

  /// p[l].e's eta_e, omega_e and Theta_e for each lane l with active[l], from its inputs
  /// (set_tracking_error_inputs, SimulationLoop::begin_control with errors given later).
  void compute(ControlPeriod (&p)[kRunLanes], const bool (&active)[kRunLanes]) const;

  /// Forces the SSE2 build (false) or the widest one this processor runs (true), for tests.
  void use_widest(bool widest) { widest_ = widest; }

 private:
  VehicleConstants<RunLanes> c_{};
  VehicleShape shape_;
  bool widest_ = true;
};

}  // namespace uuvtrack
