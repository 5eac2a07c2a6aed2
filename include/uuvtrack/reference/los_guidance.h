#pragma once
/// Line-of-sight (LOS) guidance for path following along straight legs between waypoints:
/// the desired heading psi_ref from the vehicle's measured horizontal position, computed
/// online (unlike a trajectory, which is a function of time).
///
/// Leg k runs from waypoint p_k towards p_{k+1} with the path-tangential angle
/// pi_h = atan2(y_{k+1} - y_k, x_{k+1} - x_k). The vehicle at p = (x, y) (NED, m) has the
/// along-track and cross-track errors
///     x_e =  (x - x_k) cos pi_h + (y - y_k) sin pi_h,
///     y_e = -(x - x_k) sin pi_h + (y - y_k) cos pi_h     (y_e > 0: right of the path),
/// and, with the lookahead distance Delta (m), the three laws (Fossen 2021, ch. 12; Fossen 2023):
///   LOS   psi_ref = pi_h - atan(y_e / Delta)                                (MSS LOSchi)
///   ILOS  psi_ref = pi_h - atan((y_e + kappa y_int) / Delta),
///         y_int' = Delta y_e / (Delta^2 + (y_e + kappa y_int)^2)            (MSS ILOSpsi)
///   ALOS  psi_ref = pi_h - beta_hat - atan(y_e / Delta),
///         beta_hat' = gamma Delta y_e / sqrt(Delta^2 + y_e^2)               (MSS ALOSpsi)
/// where beta_hat estimates the crab angle a current imposes (ALOS), and kappa (m/s) and gamma
/// (rad/(m s)) are the `gain`. The integral states step by forward Euler with the update's h,
/// after the law has used them (as MSS). Plain LOS under a current settles off the path, at
/// y_e = Delta tan(beta) with beta the crab angle; ILOS and ALOS drive y_e to zero.
///
/// Switching: leg k becomes leg k + 1 when the vehicle is inside the circle of acceptance
/// |p - p_{k+1}| < R, or (a circle missed, passing wide) has passed p_{k+1} along the leg
/// (x_e >= the leg's length); with `kAlongTrack`, MSS's rule, when the along-track distance to
/// go is below R (leg length - x_e < R). After the last waypoint the vehicle follows the last
/// leg's extension (as MSS) and `finished` is set. The integral states carry over across legs
/// (as MSS). Unlike MSS, the errors and law of a step in which a switch happens are those of
/// the new leg (MSS switches after computing them, one sample later).
///
/// With `max_estimate` M finite (alos3d, MSS ALOS3D), beta_hat's update is zero while
/// |beta_hat| > M and gamma y_e has beta_hat's sign: the estimate stays near [-M, M].
///
/// The switch makes psi_ref jump: filter it (HeadingReferenceFilter) before a heading
/// controller. Only x and y of the waypoints enter; their z is left to a depth loop.

#include <cmath>
#include <limits>
#include <vector>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

enum class LosLaw { kLos, kIlos, kAlos };
enum class WaypointSwitching { kAcceptanceCircle, kAlongTrack };

struct LosParams {
  LosLaw law = LosLaw::kAlos;
  double lookahead = 10;         ///< Delta, m (> 0)
  double gain = 0;               ///< ILOS kappa (m/s), ALOS gamma (rad/(m s)); >= 0; LOS: unused
  double acceptance_radius = 5;  ///< R, m (> 0, below every leg's horizontal length)
  WaypointSwitching switching = WaypointSwitching::kAcceptanceCircle;
  /// ALOS: M (rad, > 0), MSS ALOS3D's projection: beta_hat's update stops while |beta_hat| > M
  /// and y_e would push it further out. Infinite (the default): no projection, ALOSpsi.
  double max_estimate = std::numeric_limits<double>::infinity();
};

/// MSS ALOS3D's projection: true (the estimate's update is zero) when |estimate| > M and the
/// error pushes it further out (estimate and error of one sign; the gain is positive).
inline bool alos_update_stops(double estimate, double error, double max_estimate) {
  return std::abs(estimate) > max_estimate && estimate * error > 0;
}

struct LosOutput {
  double psi_ref = 0;      ///< desired heading, rad, in [-pi, pi)
  double cross_track = 0;  ///< y_e, m (> 0: right of the path, looking along it)
  double along_track = 0;  ///< x_e from the active leg's first waypoint, m
  double path_angle = 0;   ///< pi_h of the active leg, rad
  /// The crab-angle compensation in psi_ref, rad: ALOS beta_hat; ILOS atan(kappa y_int /
  /// Delta), its equivalent on the path; LOS 0.
  double crab_angle = 0;
  int leg = 0;            ///< index of the active leg's first waypoint (0-based)
  bool finished = false;  ///< the last waypoint is reached: following the last leg's extension
};

class LosGuidance {
 public:
  /// @param waypoints at least two, NED (m); only x and y enter
  /// Throws std::invalid_argument naming the bad parameter or waypoint and what was expected.
  LosGuidance(std::vector<Vec3> waypoints, const LosParams& params);

  /// One guidance step at the measured position (x, y) (NED, m); h (s, >= 0) advances the
  /// integral state after the law has used it.
  LosOutput update(double x, double y, double h);
  /// Back to the first leg, integral states zero.
  void reset();

  const std::vector<Vec3>& waypoints() const { return waypoints_; }
  const LosParams& params() const { return params_; }

 private:
  struct LegErrors {
    double path_angle, along, cross, length;  // rad, m, m, m (length +inf past the last)
  };
  LegErrors errors_on_leg(int leg, double x, double y) const;
  bool should_switch(const LegErrors& e, double x, double y) const;

  std::vector<Vec3> waypoints_;
  LosParams params_;
  int leg_ = 0;
  double integral_ = 0;  // ILOS y_int (s) or ALOS beta_hat (rad)
};

}  // namespace uuvtrack
