#pragma once
/// What the analytic paths (circle, helix, lemniscate) share: the ramped path time that lets
/// a reference start from rest, the sense of travel, and the attitude (heading along the
/// tangent or fixed, fixed roll and pitch).

#include "uuvtrack/reference/trajectory.h"

namespace uuvtrack {

/// The path time tau(t) and its first two derivatives. Without a ramp tau = t. With a ramp of
/// length T_r, the path speed tau_dot rises from 0 to 1 along the cubic smoothstep
/// tau_dot = 3 s^2 - 2 s^3, s = t / T_r, so tau, tau_dot and tau_ddot are continuous (C2
/// blend) and the reference starts at rest with zero acceleration:
///   tau = T_r (s^3 - s^4 / 2) for t < T_r,   tau = t - T_r / 2 after.
struct RampedTime {
  double tau = 0;       ///< s
  double tau_dot = 1;   ///< dimensionless
  double tau_ddot = 0;  ///< 1/s
};

/// tau(t) for a ramp of `ramp` seconds (>= 0; 0: no ramp), t in s (t < 0 is taken as 0).
RampedTime ramped_time(double t, double ramp);

/// Sense of travel seen from above (looking down the NED z axis at a chart, north up, east to
/// the right). Clockwise is north towards east: the NED bearing increases.
enum class Turn { kClockwise, kCounterclockwise };

/// +1 for clockwise (bearing increasing), -1 for counterclockwise.
inline double turn_sign(Turn turn) { return turn == Turn::kClockwise ? 1.0 : -1.0; }

/// The desired attitude along a path.
struct PathAttitude {
  bool tangent_heading = true;  ///< psi = atan2(y_dot, x_dot), continuous (unwrapped)
  double psi = 0;               ///< rad, the fixed heading when tangent_heading is false
  double theta = 0;             ///< rad, fixed pitch
  double phi = 0;               ///< rad, fixed roll
};

/// "heading along the tangent, pitch 0 rad, roll 0 rad" and the like, for describe().
std::string describe_attitude(const PathAttitude& attitude);

/// Throws std::invalid_argument "<what>: <name> = <value>: expected <expected>" unless ok.
void require_parameter(bool ok, const char* what, const char* name, double value,
                       const char* expected);

}  // namespace uuvtrack
