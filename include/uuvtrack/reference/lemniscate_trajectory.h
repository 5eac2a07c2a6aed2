#pragma once
/// A figure-eight reference: the lemniscate of Gerono, x^4 = a^2 (x^2 - y^2) in its own
/// axes, traced at a constant rate of its parameter (not at constant speed).
///
/// With the path time tau(t) of ramped_time() and theta = theta_0 + omega tau (omega =
/// 2 pi / period), in the lemniscate's axes (x_l along its long axis):
///   x_l = a sin(theta),   y_l = -sigma (a / 2) sin(2 theta),
/// sigma = +1 when the first lobe (x_l > 0) is travelled clockwise seen from above, -1
/// counterclockwise (the other lobe goes the other way). The axes are turned by the
/// orientation beta (bearing of the long axis, from north towards east) and centred on the
/// crossing point; the depth is fixed. theta_0 = 0 starts at the crossing point heading into
/// the first lobe, pi / 2 at its tip. The curve spans [-a, a] x [-a/2, a/2].
///
/// Tangent heading: the tangent never points along -sigma pi / 2 in the lemniscate's axes, so
/// atan2 taken about the opposite direction is continuous without unwrapping; its derivatives
/// are those of the curvature form d psi / d theta = (x' y'' - y' x'') / (x'^2 + y'^2).

#include "uuvtrack/reference/path_common.h"

namespace uuvtrack {

struct LemniscateParameters {
  Vec3 center = Vec3::Zero();    ///< m, NED: the crossing point, and the depth
  double size = 1;               ///< m, a > 0: half the length along the long axis
  double period = 60;            ///< s, one whole figure eight at full speed, > 0
  double orientation = 0;        ///< rad, beta: bearing of the long axis from north
  Turn turn = Turn::kClockwise;  ///< sense of the first lobe seen from above
  double start_phase = 0;        ///< rad, theta_0
  double ramp = 0;               ///< s, ramp-in time of the path speed (0: none)
  PathAttitude attitude;
};

class LemniscateTrajectory final : public Trajectory {
 public:
  /// Throws std::invalid_argument for a size or period not > 0, a negative ramp or a value
  /// that is not finite.
  explicit LemniscateTrajectory(const LemniscateParameters& parameters);

  ReferenceSample at(double t) const override;
  std::string describe() const override;
  const LemniscateParameters& parameters() const { return p_; }

  /// The length (m) of one figure eight of size a (m): a times 6.09722..., the integral of
  /// sqrt(cos^2 theta + cos^2 2 theta) over one period (trapezoidal rule, exact to rounding
  /// for a smooth periodic integrand).
  static double length(double size);

 private:
  LemniscateParameters p_;
  double omega_;       // rad/s
  double psi_offset_;  // rad: beta + the centre of the atan2 branch + whole turns
};

}  // namespace uuvtrack
