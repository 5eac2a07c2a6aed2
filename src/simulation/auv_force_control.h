#pragma once
/// A registered force controller (controller_registry.h: fdo-ntsmc, pid, ...) closing a torpedo
/// AUV's actuated DOFs (docs/auv.md, "Force controllers"): `control: {dofs: [x, theta, psi]}`.
///
/// The error system is the controller's usual one (tracking_error.h) in the body coordinates
/// of the DOF set S, xi = [s, theta, psi] with s = int u dt the distance run along the body x
/// axis (m), and xi_dot = [u, q, r] (J = I: exact at phi = theta = 0, the rest is the
/// disturbance the controller sees). Its model is the hull's (TorpedoHull) reduced to S:
///   xi_ddot = M_SS^-1 tau_S + f_S(eta, nu) + delta,
/// M_SS the rows and columns of M = M_RB + M_A in S, f_S the S rows of the hull's acceleration
/// without actuator force and without a current (the controller does not know the current).
/// REMUS 100's M does not couple S with y, z, phi (r_G on the z axis, diagonal inertia and
/// added mass), so M^-1 restricted to S is M_SS^-1; for a hull whose M couples them the
/// coupling is the disturbance's.
/// The references, per control period h:
///  - surge: u_d (the path's speed or the setpoint's), s_d = int u_d dt;
///  - pitch, from the depth: z_d = the depth command low-pass filtered (omega_z), then
///        theta_d = Kp_z ((z - z_d) + z_int / T_z),
///        theta_d_dot = Kp_z ((z_dot - z_d_dot) + (z - z_d) / T_z),  theta_d_ddot = 0
///    (the depth-heading autopilot's outer loop, depth_heading_autopilot.h, with its rate);
///    with alos3d the guidance's theta_ref instead, theta_d_dot = 0 (the depth integral held);
///  - yaw: the guidance's (or setpoint's) heading through HeadingReferenceFilter: psi_d, r_d and
///    a_d = omega^2 ssa(psi_ref - psi_d) - 2 omega r_d.
/// The force on S goes to the fins and the propeller by FinPropellerAllocation at the measured
/// velocity. The controller's observer is told the force applied over the period: that of the
/// actuators' measured states (fin angles, shaft speed) moved half a period toward the clamped
/// commands by their first-order lags (the propeller's 1 s lag would otherwise be read as a
/// disturbance, and the loop would chatter).

#include <memory>

#include "uuvtrack/actuation/fin_propeller_allocation.h"
#include "uuvtrack/control/auv_autopilot.h"
#include "uuvtrack/control/controller.h"
#include "uuvtrack/control/controller_factory.h"
#include "uuvtrack/model/auv_plant.h"
#include "uuvtrack/reference/heading_reference_filter.h"
#include "uuvtrack/simulation/scenario.h"

namespace uuvtrack {

struct AuvForceCommand {
  AuvAllocation allocation;  ///< the commands, the force they give, saturation, fin flow
  Vec6 tau_cmd = Vec6::Zero();  ///< the controller's force on S, N and N m
  double theta_d = 0;  ///< rad
  double psi_d = 0;    ///< the filtered heading reference, rad
  double r_d = 0;      ///< rad/s
};

class AuvForceControl {
 public:
  /// Throws std::invalid_argument for a controller type that is not registered, or a vehicle
  /// without the actuator of a DOF in `spec.dofs`.
  AuvForceControl(const AuvControlSpec& spec, const ControllerConfig& controller,
                  const AuvPlant& plant);

  /// One control period h (s) at the measured eta, nu toward `reference` (speed m/s, or NaN
  /// with x outside the set: the propeller holds reference.rpm), the actuators' measured states
  /// `actuators` (rad, rpm).
  AuvForceCommand update(double t, const Vec6& eta, const Vec6& nu,
                         const AutopilotReference& reference, const AuvActuators& actuators,
                         double h);

  DofSet dofs() const { return spec_.dofs; }
  const FinPropellerAllocation& allocation() const { return allocation_; }

 private:
  AuvControlSpec spec_;
  std::unique_ptr<Controller> law_;
  TorpedoHull hull_;
  VehicleModel model_;  // the hull's M (all six DOFs) for the error system's maps, at J = I
  const AuvPlant& plant_;
  FinPropellerAllocation allocation_;
  HeadingReferenceFilter heading_;
  Vec6 mask_;
  bool started_ = false;
  double z_d_ = 0, z_int_ = 0;      // m, m s
  double distance_error_ = 0;       // s - s_d, m
  TrackingError e_;
};

}  // namespace uuvtrack
