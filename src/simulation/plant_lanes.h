#pragma once
/// The RK4 plant steps of four runs at once, one run per lane of a vector of four doubles: each
/// operation of the model (vehicle_dynamics.h, the code VehicleModel runs alone) serves the
/// four runs. For a study's runs of any vehicle whose models share one VehicleShape (the same
/// branches: diagonal or full M, roll held or not, the DOF set); their constants may differ.
/// Each lane gives exactly the bits of VehicleModel::rk4_step for its run.
///
/// Built for SSE2 (each operation as two two-lane instructions) and, where the processor has it,
/// for AVX2 (one four-lane instruction), chosen once at the first call as the fractional powers'
/// way is (fractional_powers.h). Neither uses fused multiply-add, so both give the same bits.

#include <vector>

#include "uuvtrack/model/vehicle_model.h"
#include "model/run_lanes.h"
#include "model/vehicle_dynamics.h"

namespace uuvtrack {

/// What one run's plant step takes: VehicleModel::rk4_step's arguments. A lane may instead
/// step an Eq. 11 reference (vehicle_rhs.h's eq11_reference_step): its force tau_d varies over
/// the step (tau at the start, tau_mid and tau_end) and its deltas are zero.
struct PlantStepInputs {
  Attitude attitude;  ///< the attitude of x
  Vec12 x = Vec12::Zero();
  Vec6 tau = Vec6::Zero(), delta_start = Vec6::Zero(), delta_mid = Vec6::Zero(),
       delta_end = Vec6::Zero();
  bool tau_varies = false;  ///< tau_mid and tau_end are used (else tau is held over the step)
  Vec6 tau_mid = Vec6::Zero(), tau_end = Vec6::Zero();
};

class PlantLanes {
 public:
  /// Whether these models can share the lanes: one to kRunLanes of them, of one shape.
  static bool can_share(const std::vector<const VehicleModel*>& models);
  /// Lane `lane`'s vehicle. The first set gives the lanes' shape; a vehicle of another shape
  /// throws std::invalid_argument.
  void set_vehicle(int lane, const VehicleModel& model);

  /// One RK4 step h (s) of every lane's plant: x_next[l] gets the bits of
  /// model.rk4_step(in[l].attitude, in[l].x, in[l].tau, in[l].delta_start, in[l].delta_mid,
  /// in[l].delta_end, h) for lane l's model, or, for a lane whose tau varies, those of
  /// rk4_step_with_input over vehicle_rhs with the three forces and the three deltas (with zero
  /// deltas: eq11_reference_step's). A lane nobody uses may hold another's inputs.
  void rk4_step(const PlantStepInputs (&in)[kRunLanes], double h, Vec12 (&x_next)[kRunLanes]) const;
  /// The same with each lane's inputs by pointer: lanes may share one.
  void rk4_step(const PlantStepInputs* const (&in)[kRunLanes], double h,
                Vec12 (&x_next)[kRunLanes]) const;

  /// Forces the SSE2 build (false) or the widest one this processor runs (true), for tests and
  /// benchmarks of both.
  void use_widest(bool widest) { widest_ = widest; }

 private:
  VehicleConstants<RunLanes> c_{};
  VehicleShape shape_;
  bool shape_set_ = false;
  bool widest_ = true;
};

}  // namespace uuvtrack
