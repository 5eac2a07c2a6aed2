#pragma once
/// NTSMC's law and its FDO (ntsmc.h) for four runs at once, one run per lane of a vector of four
/// doubles, DOF by DOF: the law's arithmetic is ntsmc_law.h's, as one run's, and the fractional
/// powers of a DOF take one library call for the four runs (fractional_powers.h), so that each
/// run gets exactly the bits of its own NtsmcController::compute and applied. The force
/// M J^-1 a and the observer's input J M^-1 tau + Theta_e are computed in lanes too, in the
/// models' operations (vehicle_dynamics.h).

#include <span>

#include "uuvtrack/control/laws/ntsmc.h"
#include "model/run_lanes.h"
#include "model/vehicle_dynamics.h"

namespace uuvtrack {

class NtsmcController::Batch final : public ControllerBatch {
 public:
  /// Whether `group` can share a batch: at most kRunLanes NtsmcControllers, all with an FDO or
  /// all without, their models (models[i]: group[i]'s) all of one shape.
  static bool can_take(std::span<Controller* const> group,
                       std::span<const VehicleModel* const> models);

  /// Takes a group can_take accepts (throws std::invalid_argument otherwise). The lanes past the
  /// group's size compute copies of its first controller's lane; nothing of them is kept.
  Batch(std::span<Controller* const> group, std::span<const VehicleModel* const> models);

  void compute(std::span<const TrackingError* const> errors, std::span<Vec6* const> tau_cmd,
               std::span<const bool> active) override;
  void applied(std::span<const TrackingError* const> errors, std::span<const Vec6* const> tau,
               std::span<const bool> active, double dt) override;

  /// Forces the SSE2 build (false) or the widest one this processor runs (true), for tests.
  void use_widest(bool widest) { widest_ = widest; }

 private:
  /// The laws' gains, by DOF then lane.
  struct Gains {
    double k[6][kRunLanes], q_over_p[6][kRunLanes], alpha[6][kRunLanes], kappa[6][kRunLanes];
  };
  NtsmcController* c_[kRunLanes] = {};
  Gains g_{};
  VehicleConstants<RunLanes> model_{};  ///< the controllers' models
  VehicleShape shape_;
  bool widest_ = true;
};

}  // namespace uuvtrack
