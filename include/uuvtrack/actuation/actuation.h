#pragma once
/// The actuator chain between a controller and the plant (docs/plant.md):
///
///     tau_cmd --[actuator delay]--> --[tau_max box]--> tau_req
///        without thrusters: the plant receives tau_req itself (today's generalized force);
///        with thrusters:    f_cmd = allocate(tau_req)  (weighted least squares, redistribution,
///                           clamp; thrust_allocation.h), f = thruster dynamics (f_cmd, h) at
///                           every plant step (thruster_dynamics.h), and the plant receives B f.
///
/// command() is called once per control period with the controller's tau_cmd; step(h) once
/// per plant step, before the plant is integrated over it, and returns the generalized force
/// held over that step. Without thrusters, or with thrusters without a time constant or rate
/// limit, that force is the same at every plant step of a control period.
///
/// Without thrusters, a zero delay and no box give tau_cmd itself, bit for bit. Nothing
/// allocates after construction.

#include <optional>
#include <vector>

#include "uuvtrack/actuation/actuator_delay.h"
#include "uuvtrack/actuation/thrust_allocation.h"
#include "uuvtrack/actuation/thruster_dynamics.h"
#include "uuvtrack/actuation/thrusters.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// The scenario's `actuator:` section.
struct ActuatorParams {
  int delay = 0;  ///< actuator delay, in control periods
  /// |tau_i| <= tau_max_i (N, N m), +inf for a DOF without a limit; none: no box limit.
  std::optional<Vec6> tau_max;
};

class Actuation {
 public:
  /// `thrusters` (empty: tau is applied directly), the box |tau_i| <= tau_max_i (N, N m; none:
  /// no box), the actuator delay in control periods (>= 0), and the vehicle's DOF set (the
  /// allocation asks for those rows only; B f is applied on those DOFs only).
  /// Throws std::invalid_argument on a bad thruster list or a negative delay.
  Actuation(const std::vector<Thruster>& thrusters, const std::optional<Vec6>& tau_max, int delay,
            DofSet dofs);

  /// Once per control period: the controller's tau_cmd (N, N m) enters the delay; what leaves
  /// it is boxed and, with thrusters, allocated. Returns tau_req, the boxed delayed command.
  const Vec6& command(const Vec6& tau_cmd);
  /// Once per plant step of length h (s): advances the thruster dynamics towards the allocated
  /// forces and returns the generalized force applied over the step (N, N m): B f on the DOF
  /// set with thrusters, tau_req without.
  const Vec6& step(double h);

  bool has_thrusters() const { return n_ > 0; }
  int thrusters() const { return n_; }
  /// The boxed delayed command of the last command(), N and N m.
  const Vec6& requested() const { return requested_; }
  /// The generalized force of the last step() (before any: zero), N and N m.
  const Vec6& applied() const { return applied_; }
  /// The thruster forces after the last step(), N (empty without thrusters).
  const ThrustVector& force() const { return dynamics_ ? dynamics_->force() : no_force_; }
  /// The allocation of the last command() (with thrusters): f_cmd, residual, feasibility.
  const AllocationResult& allocation() const { return allocation_; }
  /// Whether the thrusters follow their command at once (no time constant, no rate limit).
  bool instantaneous() const { return instantaneous_; }

 private:
  std::optional<Vec6> tau_max_;
  ActuatorDelay delay_;
  Vec6 mask_;
  int n_;
  std::optional<ThrustAllocator> allocator_;
  std::optional<ThrusterDynamics> dynamics_;
  ThrustVector no_force_;  // empty
  ThrustMatrix B_;
  AllocationResult allocation_;
  bool instantaneous_ = true;
  bool commanded_ = false;  // a command() since the last step()
  Vec6 requested_ = Vec6::Zero();
  Vec6 applied_ = Vec6::Zero();
};

}  // namespace uuvtrack
