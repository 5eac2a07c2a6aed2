#pragma once
/// A single-screw propeller on the body x axis: thrust and the torque's roll moment from the
/// shaft speed and the vehicle's speed, and its speed actuator.
///
/// With n the shaft speed (rps, = rpm / 60), D the diameter, V_a = (1 - w) U the advance speed
/// and J = V_a / (n D) the advance number, the open-water coefficients are linear in J:
///     K_T(J) = K_T0 + K_T' J,     K_Q(J) = K_Q0 + K_Q' J,
/// and for n > 0 (forward)
///     T = rho D^4 K_T(J) n |n| = rho D^4 (K_T0 n|n| + K_T' (V_a / D) |n|),
///     Q = rho D^5 K_Q(J) n |n| = rho D^5 (K_Q0 n|n| + K_Q' (V_a / D) |n|),
/// for n <= 0 (reversing, braking) T = rho D^4 K_T0 n|n| and Q = rho D^5 K_Q0 n|n|.
/// The force on the body is tau = [(1 - t) T, 0, 0, k_K Q, 0, 0] with t the thrust-deduction
/// factor and k_K the roll-moment factor.
///
/// This is PythonVehicleSimulator's propeller (remus100.py, dynamics(): "Propeller thrust and
/// propeller-induced roll moment"), with the numbers as parameters. Simplifications PVS makes
/// and this keeps:
/// - K_T and K_Q are straight lines through two points of the Wageningen B-series curves
///   (PVS: J = 0 and J_max = 0.6632); not clipped, so K_T turns negative for J beyond
///   K_T0 / -K_T' (1.094 for REMUS 100);
/// - the advance speed uses the speed U the caller passes: PVS passes the speed over ground
///   sqrt(u^2 + v^2 + w^2) of nu, not the speed through the water of nu_r;
/// - the propeller acts at the CO on the x axis: no moment arm, no side force;
/// - the roll moment is the shaft torque scaled by k_K; PVS takes k_K = +0.1 ("scaled down by
///   a factor of 10 to match exp. results"), its sign (the hull's reaction to the blades'
///   handedness) folded into k_K;
/// - reversing uses the bollard-pull coefficients K_T0, K_Q0 whatever the speed.
/// The shaft speed follows its command through a FirstOrderActuator in rpm (limit max_rpm,
/// symmetric as in PVS; time constant time_constant); force() takes it saturated.

#include "uuvtrack/actuation/first_order_actuator.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

struct PropellerParams {
  double diameter = 0;            ///< D, m (> 0)
  double kt0 = 0;                 ///< K_T at J = 0 (> 0)
  double kt_slope = 0;            ///< dK_T/dJ (any sign; PVS < 0)
  double kq0 = 0;                 ///< K_Q at J = 0 (>= 0)
  double kq_slope = 0;            ///< dK_Q/dJ
  double wake_fraction = 0;       ///< w, V_a = (1 - w) U, in [0, 1)
  double thrust_deduction = 0;    ///< t, X = (1 - t) T, in [0, 1)
  double roll_moment_factor = 0;  ///< k_K, K = k_K Q (signed; PVS 0.1)
  double max_rpm = 0;             ///< n_max, rpm (> 0)
  double time_constant = 0;       ///< T_n, s (> 0)
};

class Propeller {
 public:
  /// Throws std::invalid_argument naming the field, its value and what was expected.
  /// @param rho water density, kg/m^3 (> 0)
  Propeller(const PropellerParams& params, double rho);

  /// The open-water thrust T (N) at shaft speed n_rpm (rpm, saturated first) and speed U (m/s).
  double thrust(double n_rpm, double speed) const;
  /// The shaft torque Q (N m) likewise.
  double torque(double n_rpm, double speed) const;
  /// tau = [(1 - t) T, 0, 0, k_K Q, 0, 0], N and N m.
  Vec6 force(double n_rpm, double speed) const;
  /// d X / d n (N/rpm) of the surge force (1 - t) T, n inside the limits (zero outside).
  double surge_force_per_rpm(double n_rpm, double speed) const;
  /// The shaft speed (rpm, not saturated) whose surge force (1 - t) T equals `surge_force`
  /// (N) at speed U (m/s): the larger root of the quadratic for a force >= 0, the reversing
  /// branch for a force < 0. The inverse of force()[0] within the limits.
  double rpm_for_surge_force(double surge_force, double speed) const;

  /// The speed actuator (rpm): saturate, rate (rpm/s), step_exact.
  const FirstOrderActuator& actuator() const { return actuator_; }
  const PropellerParams& params() const { return params_; }

 private:
  // rho D^k K0 n|n| + rho D^k K' (V_a / D) |n| for n > 0, the K0 term alone otherwise.
  double coefficient_law(double n_rpm, double speed, double k0, double slope, double d_power) const;

  PropellerParams params_;
  FirstOrderActuator actuator_;
  double rho_;
};

}  // namespace uuvtrack
