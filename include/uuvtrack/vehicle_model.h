#pragma once
/// The 5-DOF UUV model of the paper (Eqs. 5-10), roll ignored.
/// Frames: eta in the NED inertial frame (z down), nu in the body frame.

#include <string>

#include "uuvtrack/types.h"

namespace uuvtrack {

/// Physical parameters of a vehicle, SI units, Fossen's sign convention
/// (added-mass and damping derivatives are negative).
struct VehicleParameters {
  std::string name = "unnamed";
  std::string source;  ///< where the numbers come from (citation)
  double m = 0;        ///< mass, kg
  double I_y = 0;      ///< pitch moment of inertia, kg m^2
  double I_z = 0;      ///< yaw moment of inertia, kg m^2
  // Added mass, kg (translational) and kg m^2 (rotational).
  double X_udot = 0, Y_vdot = 0, Z_wdot = 0, M_qdot = 0, N_rdot = 0;
  // Linear damping, N s/m (translational) and N m s/rad (rotational).
  double X_u = 0, Y_v = 0, Z_w = 0, M_q = 0, N_r = 0;
  // Quadratic damping, N s^2/m^2 and N m s^2/rad^2.
  double X_uu = 0, Y_vv = 0, Z_ww = 0, M_qq = 0, N_rr = 0;
  double W = 0;    ///< weight, N
  double B = 0;    ///< buoyancy, N
  double z_B = 0;  ///< z of the centre of buoyancy in the body frame, m (negative: above the CG)
};

/// sin and cos of pitch and yaw, computed once and shared by J, J^-1 and g (hot path).
struct Attitude {
  double st, ct;  ///< sin(theta), cos(theta)
  double sp, cp;  ///< sin(psi), cos(psi)
  Attitude() : st(0.0), ct(1.0), sp(0.0), cp(1.0) {}
  explicit Attitude(const Vec5& eta);
  /// The attitude after pitch and yaw moved by d_theta and d_psi from `base` (RK stages move
  /// them by ~1e-4 rad): angle-addition formulas with short Taylor series, no trigonometric
  /// calls. Falls back to sin/cos of theta and psi when an angle moved by more than 0.01 rad.
  Attitude(const Attitude& base, double d_theta, double d_psi, double theta, double psi);
};

/// A const model: holds parameters only; state is always passed in (no hidden state).
class VehicleModel {
 public:
  explicit VehicleModel(const VehicleParameters& parameters);

  const VehicleParameters& parameters() const { return p_; }

  /// Eq. 6: M = diag(m - X_udot, m - Y_vdot, m - Z_wdot, I_y - M_qdot, I_z - N_rdot).
  Mat5 M() const { return m_diag_.asDiagonal(); }
  const Vec5& M_diagonal() const { return m_diag_; }
  const Vec5& M_inv_diagonal() const { return m_inv_diag_; }

  /// Eq. 7: Coriolis-centripetal matrix, skew-symmetric.
  Mat5 C(const Vec5& nu) const;
  /// Eq. 8: damping matrix, diagonal, positive definite for negative derivatives.
  Mat5 D(const Vec5& nu) const;
  /// Eq. 9: restoring forces, N and N m.
  Vec5 g(const Vec5& eta) const;

  /// Eq. 10: eta_dot = J(eta) nu. Singular at theta = +-pi/2.
  static Mat5 J(const Vec5& eta);
  /// Analytic inverse: blockdiag(R^T, diag(1, cos(theta))).
  static Mat5 J_inv(const Vec5& eta);
  /// dJ/dt along a motion with pose rate eta_dot (only theta_dot and psi_dot matter).
  static Mat5 J_dot(const Vec5& eta, const Vec5& eta_dot);

  /// C(nu) nu + D(nu) nu, computed without forming the matrices (hot path).
  Vec5 coriolis_damping_force(const Vec5& nu) const;
  Vec5 g(const Attitude& attitude) const;

  /// Eq. 5 kinetics: nu_dot = M^-1 (tau + M J^-1 delta - C nu - D nu - g).
  /// delta is the disturbance as an inertial-frame acceleration (m/s^2, rad/s^2).
  Vec5 nu_dot(const Vec5& eta, const Vec5& nu, const Vec5& tau, const Vec5& delta) const;
  Vec5 nu_dot(const Attitude& attitude, const Vec5& nu, const Vec5& tau, const Vec5& delta) const;

  /// Eq. 13: Theta(eta, nu) = -J M^-1 [(C + D) nu + g] + J_dot nu.
  Vec5 Theta(const Vec5& eta, const Vec5& nu) const;
  Vec5 Theta(const Attitude& attitude, const Vec5& nu) const;

 private:
  VehicleParameters p_;
  Vec5 m_diag_;
  Vec5 m_inv_diag_;
};

/// J(eta) v without forming J (hot path).
Vec5 J_times(const Attitude& attitude, const Vec5& v);
inline Vec5 J_times(const Vec5& eta, const Vec5& v) { return J_times(Attitude(eta), v); }
/// J(eta)^-1 v without forming J^-1 (hot path).
Vec5 J_inv_times(const Attitude& attitude, const Vec5& v);
inline Vec5 J_inv_times(const Vec5& eta, const Vec5& v) { return J_inv_times(Attitude(eta), v); }
/// J_dot(eta, eta_dot) v without forming J_dot (hot path).
Vec5 J_dot_times(const Attitude& attitude, const Vec5& eta_dot, const Vec5& v);

}  // namespace uuvtrack
