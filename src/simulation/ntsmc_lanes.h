#pragma once
/// NTSMC's law and its FDO (ntsmc.h) for four runs at once, one run per lane of a vector of four
/// doubles, DOF by DOF: the law's arithmetic is ntsmc_law.h's, as one run's, and the fractional
/// powers of a DOF take one library call for the four runs (fractional_powers.h), so that each
/// run gets exactly the bits of its own NtsmcController::compute and applied. For a study's
/// runs in lanes (simulation_lanes.h) whose controllers are all FDO-NTSMC or all NTSMC.

#include <vector>

#include "uuvtrack/control/laws/ntsmc.h"
#include "simulation/plant_lanes.h"
#include "simulation/simulation_loop.h"

namespace uuvtrack {

/// The laws' gains, by DOF then lane.
struct NtsmcLaneGains {
  double k[6][kRunLanes], q_over_p[6][kRunLanes], alpha[6][kRunLanes], kappa[6][kRunLanes];
  double gain0[6][kRunLanes], gain1[6][kRunLanes], gain2[6][kRunLanes];  ///< the FDO's
};

class NtsmcLanes {
 public:
  /// Whether these controllers can share lanes: all NtsmcController, all with an FDO or all
  /// without, at most kRunLanes of them.
  static bool can_share(const std::vector<Controller*>& controllers);

  /// Lane `lane`'s controller (one of those can_share accepted; kept by pointer) and the model
  /// its tracking errors are in, of lane 0's shape (the force M J^-1 a and the observer's input
  /// J M^-1 tau are computed in lanes too). Throws std::invalid_argument otherwise.
  void set_controller(int lane, NtsmcController* controller, const VehicleModel& model);

  /// p[l].tau_cmd = controller(l).compute(p[l].e) for each lane l with active[l], with the
  /// controllers' states moved on as compute moves them.
  void compute(ControlPeriod (&p)[kRunLanes], const bool (&active)[kRunLanes]);
  /// controller(l).applied(p[l].e, p[l].tau, dt) for each active lane.
  void applied(const ControlPeriod (&p)[kRunLanes], const bool (&active)[kRunLanes], double dt);

  /// Forces the SSE2 build (false) or the widest one this processor runs (true), for tests.
  void use_widest(bool widest) { widest_ = widest; }

 private:
  NtsmcController* c_[kRunLanes] = {};
  NtsmcLaneGains g_{};
  VehicleConstants<RunLanes> model_{};  ///< the controllers' models
  VehicleShape shape_;
  bool widest_ = true;
};

}  // namespace uuvtrack
