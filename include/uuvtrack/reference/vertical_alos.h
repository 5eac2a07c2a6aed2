#pragma once
/// The vertical half of 3-D adaptive line-of-sight guidance (alos3d; MSS GNC/ALOS3D.m, Fossen
/// and Aguiar 2024, Automatica 163, 111556): the desired pitch theta_ref on a sloped leg from
/// the vehicle's position, with the vertical crab angle alpha_c (the angle of attack a current
/// or a trim imposes on the climb) estimated and compensated. The horizontal half is ALOS
/// (los_guidance.h) with the same projection.
///
/// Leg k from p_k towards p_{k+1}, its azimuth pi_h and elevation (positive: climbing, z down)
///     pi_v = atan2(-(z_{k+1} - z_k), sqrt((x_{k+1} - x_k)^2 + (y_{k+1} - y_k)^2)),
/// the errors e = R_y(pi_v)^T R_z(pi_h)^T (p - p_k): with x_h the horizontal along-track
/// distance from p_k (los_guidance.h's x_e),
///     z_e = sin(pi_v) x_h + cos(pi_v) (z - z_k)        (m, > 0: below the leg),
/// and the law
///     theta_ref  = pi_v + alpha_hat + atan(z_e / Delta_v),
///     alpha_hat' = gamma_v Delta_v / sqrt(Delta_v^2 + z_e^2) Proj(alpha_hat, z_e),
/// Proj zero while |alpha_hat| > M and z_e pushes it further out (alos_update_stops). The
/// estimate steps by forward Euler after the law has used it (as MSS). After the last
/// waypoint the leg is level at the last waypoint's depth (pi_v = 0, as MSS).

#include "uuvtrack/reference/los_guidance.h"

namespace uuvtrack {

struct VerticalAlosParams {
  double lookahead = 20;          ///< Delta_v, m (> 0)
  double gain = 0.001;            ///< gamma_v, rad/(m s) (>= 0; 0: plain LOS in pitch)
  double max_estimate = 0.3490658503988659;  ///< M, rad (> 0): MSS's 20 deg
};

struct VerticalAlosOutput {
  double theta_ref = 0;       ///< desired pitch, rad (> 0: nose up)
  double vertical_track = 0;  ///< z_e, m (> 0: below the leg, across it)
  double path_angle = 0;      ///< pi_v, rad
  double crab_angle = 0;      ///< alpha_hat used in theta_ref, rad
};

class VerticalAlos {
 public:
  /// Throws std::invalid_argument naming the bad parameter and what was expected.
  explicit VerticalAlos(const VerticalAlosParams& params);

  /// One step on the leg from `from` to `to` (NED, m; `to` level with `from` past the last
  /// waypoint) at the position p, x_h metres along it horizontally; h (s, >= 0) advances
  /// alpha_hat after the law has used it.
  VerticalAlosOutput update(const Vec3& from, const Vec3& to, const Vec3& p, double along,
                            double h);
  void reset() { alpha_hat_ = 0; }

  const VerticalAlosParams& params() const { return params_; }

 private:
  VerticalAlosParams params_;
  double alpha_hat_ = 0;
};

}  // namespace uuvtrack
