#pragma once
/// The circle and the helix as analytic references (a circle is a helix that does not dive).
///
/// With the path time tau(t) of ramped_time() and the bearing theta = theta_0 + sigma omega tau
/// (sigma = +1 clockwise seen from above, -1 counterclockwise; omega = 2 pi / period), in NED:
///   x = x_c + R cos(theta),   y = y_c + R sin(theta),   z = z_c + w_z tau,
/// so the start point lies at bearing theta_0 (from north towards east) from the centre, at
/// depth z_c, and the vehicle dives at w_z m/s (z is positive down). The tangent heading is
/// psi = theta + sigma pi / 2 (+ a whole number of turns so that psi(0) is in (-pi, pi]): it is
/// atan2(y_dot, x_dot), already continuous, and its derivatives are theta's.

#include "uuvtrack/reference/path_common.h"

namespace uuvtrack {

struct HelixParameters {
  Vec3 center = Vec3::Zero();    ///< m, NED; the circle's centre at the starting depth
  double radius = 1;             ///< m, R > 0
  double period = 60;            ///< s, one turn at full speed (after the ramp), > 0
  double vertical_speed = 0;     ///< m/s, w_z, positive down (diving); 0 gives a circle
  Turn turn = Turn::kClockwise;  ///< sense seen from above
  double start_phase = 0;        ///< rad, theta_0: bearing of the start point from the centre
  double ramp = 0;               ///< s, ramp-in time of the path speed (0: none)
  PathAttitude attitude;
};

class HelixTrajectory final : public Trajectory {
 public:
  /// Throws std::invalid_argument for a radius or period not > 0, a negative ramp or a value
  /// that is not finite.
  explicit HelixTrajectory(const HelixParameters& parameters);

  ReferenceSample at(double t) const override;
  std::string describe() const override;
  const HelixParameters& parameters() const { return p_; }

  /// The period (s) at which the speed along the path, sqrt((R omega)^2 + w_z^2), is `speed`
  /// (m/s). Throws std::invalid_argument unless speed > |vertical_speed| and radius > 0.
  static double period_for_speed(double radius, double vertical_speed, double speed);

 private:
  HelixParameters p_;
  double omega_;       // rad/s, sigma * 2 pi / period
  double psi_offset_;  // rad, theta + psi_offset_ is the tangent heading
};

}  // namespace uuvtrack
