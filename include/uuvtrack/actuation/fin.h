#pragma once
/// A control surface (rudder, stern plane, bow plane) of a torpedo-shaped vehicle: its
/// generalized force on the body from the relative water velocity and its deflection, and its
/// deflection actuator.
///
/// The fin's chord lies along the body x axis at zero deflection; it turns about its hinge
/// axis `axis` (a unit body vector perpendicular to x), a positive deflection delta being a
/// right-handed rotation about that axis. Only the flow in the fin's plane of motion (the plane
/// of x and the lift direction) reaches it:
///     U_f^2 = |v_r|^2 - (axis . v_r)^2       (v_r the body relative velocity [u, v, w]_r),
///     lift  = 1/2 rho U_f^2 A C_L,delta delta    along  l = axis x e_x,
///     drag  = 1/2 rho U_f^2 A C_L,delta delta^2  along -e_x,
///     tau   = [F; r x F],  F = lift l - drag e_x,  r the fin's position from the CO.
/// This is PythonVehicleSimulator's fin model (remus100.py, dynamics(): "Rudder and stern-plane
/// drag", "Rudder sway force", "Stern-plane heave force"), written for any hinge axis: PVS's
/// rudder is axis [0, 0, -1] (U_f = U_rh = sqrt(u_r^2 + v_r^2), Y_r = -1/2 rho U_rh^2 A_r
/// C_L delta_r, N = x_r Y_r), its stern plane axis [0, 1, 0] (U_f = U_rv = sqrt(u_r^2 + w_r^2),
/// Z_s = -1/2 rho U_rv^2 A_s C_L delta_s, M = -x_s Z_s).
///
/// Simplifications PVS makes and this keeps:
/// - the lift depends on the deflection only, not on the local angle of attack of the flow
///   (sideslip, heave, the rotation's velocity w x r at the fin are left out; the hull's
///   cross-flow drag carries them);
/// - the drag coefficient is C_L,delta delta^2 (no profile or induced-drag model) and acts
///   along body -x, not against the flow;
/// - the force grows with U_f^2 whatever the flow's direction: lift keeps its sign when the
///   vehicle backs (valid for forward motion, u_r > 0);
/// - no stall: the lift is linear up to the deflection limit.
/// The deflection follows its command through a FirstOrderActuator (limit max_deflection, time
/// constant time_constant); force() takes the deflection saturated, as PVS does.

#include <string>

#include "uuvtrack/actuation/first_order_actuator.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

struct FinParams {
  std::string name;           ///< e.g. "rudder", for messages and logs
  Vec3 position{0, 0, 0};     ///< r, body frame from the CO, m
  Vec3 axis{0, 0, 1};         ///< hinge axis, unit body vector perpendicular to x
  double area = 0;            ///< A, m^2 (> 0)
  double lift_slope = 0;      ///< C_L,delta, 1/rad (> 0)
  double max_deflection = 0;  ///< delta_max, rad (> 0, < pi/2)
  double time_constant = 0;   ///< T_delta, s (> 0)
};

class Fin {
 public:
  /// Throws std::invalid_argument naming the fin, the field, its value and what was expected
  /// (axis: unit length and perpendicular to x within 1e-9; the positives above).
  /// @param rho water density, kg/m^3 (> 0)
  Fin(const FinParams& params, double rho);

  /// U_f^2, the squared speed of the flow in the fin's plane, (m/s)^2.
  /// @param v_r relative velocity [u, v, w]_r, body frame, m/s
  double flow_speed_squared(const Vec3& v_r) const;
  /// tau = [X, Y, Z, K, M, N] (N, N m) at relative velocity v_r (m/s) and deflection delta
  /// (rad, saturated first).
  Vec6 force(const Vec3& v_r, double delta) const;
  /// d tau / d delta (N/rad, N m/rad) at v_r and delta inside the limits (zero outside, where
  /// the saturated deflection no longer moves): the fin's speed-dependent effectiveness,
  /// lift part 1/2 rho U_f^2 A C_L,delta [l; r x l] plus the drag's 2 delta term.
  Vec6 force_per_deflection(const Vec3& v_r, double delta) const;

  /// The unit lift direction l = axis x e_x for a positive deflection, body frame.
  Vec3 lift_direction() const { return lift_direction_; }
  /// The deflection actuator: saturate, rate (rad/s), step_exact.
  const FirstOrderActuator& actuator() const { return actuator_; }
  const FinParams& params() const { return params_; }

 private:
  FinParams params_;
  FirstOrderActuator actuator_;
  Vec3 lift_direction_;
  double half_rho_area_slope_;  // 1/2 rho A C_L,delta, kg/m/rad
};

}  // namespace uuvtrack
