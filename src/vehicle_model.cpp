#include "uuvtrack/vehicle_model.h"

#include <cmath>

namespace uuvtrack {

Attitude::Attitude(const Vec5& eta) {
  ::sincos(eta[3], &st, &ct);
  ::sincos(eta[4], &sp, &cp);
}

namespace {

/// sin and cos of a + d from those of a, for |d| <= 0.01: the series below are exact to double
/// precision there (the first omitted terms are below 3e-21).
void rotate_small(double s, double c, double d, double& s_out, double& c_out) {
  const double d2 = d * d;
  const double cos_d = 1.0 - d2 * (1.0 / 2) * (1.0 - d2 * (1.0 / 12) * (1.0 - d2 * (1.0 / 30)));
  const double sin_d =
      d * (1.0 - d2 * (1.0 / 6) * (1.0 - d2 * (1.0 / 20) * (1.0 - d2 * (1.0 / 42))));
  s_out = s * cos_d + c * sin_d;
  c_out = c * cos_d - s * sin_d;
}

}  // namespace

Attitude::Attitude(const Attitude& base, double d_theta, double d_psi, double theta, double psi) {
  if (std::abs(d_theta) > 0.01 || std::abs(d_psi) > 0.01) {
    ::sincos(theta, &st, &ct);
    ::sincos(psi, &sp, &cp);
    return;
  }
  rotate_small(base.st, base.ct, d_theta, st, ct);
  rotate_small(base.sp, base.cp, d_psi, sp, cp);
}

VehicleModel::VehicleModel(const VehicleParameters& parameters) : p_(parameters) {
  m_diag_ << p_.m - p_.X_udot, p_.m - p_.Y_vdot, p_.m - p_.Z_wdot, p_.I_y - p_.M_qdot,
      p_.I_z - p_.N_rdot;
  m_inv_diag_ = m_diag_.cwiseInverse();
}

Mat5 VehicleModel::C(const Vec5& nu) const {
  const double m1 = m_diag_[0], m2 = m_diag_[1], m3 = m_diag_[2];
  const double u = nu[0], v = nu[1], w = nu[2];
  Mat5 c = Mat5::Zero();
  c(0, 3) = m3 * w;
  c(0, 4) = -m2 * v;
  c(1, 4) = m1 * u;
  c(2, 3) = -m1 * u;
  c(3, 0) = -m3 * w;
  c(3, 2) = m1 * u;
  c(4, 0) = m2 * v;
  c(4, 1) = -m1 * u;
  return c;
}

Mat5 VehicleModel::D(const Vec5& nu) const {
  Vec5 d;
  d << p_.X_u + p_.X_uu * std::abs(nu[0]), p_.Y_v + p_.Y_vv * std::abs(nu[1]),
      p_.Z_w + p_.Z_ww * std::abs(nu[2]), p_.M_q + p_.M_qq * std::abs(nu[3]),
      p_.N_r + p_.N_rr * std::abs(nu[4]);
  return (-d).asDiagonal();
}

Vec5 VehicleModel::g(const Vec5& eta) const { return g(Attitude(eta)); }

Vec5 VehicleModel::g(const Attitude& a) const {
  const double st = a.st, ct = a.ct;
  const double net = p_.W - p_.B;  // N, positive when the vehicle is heavy
  Vec5 g;
  g << net * st, 0.0, -net * ct, -p_.z_B * p_.B * st, 0.0;
  return g;
}

Mat5 VehicleModel::J(const Vec5& eta) {
  const double st = std::sin(eta[3]), ct = std::cos(eta[3]);
  const double sp = std::sin(eta[4]), cp = std::cos(eta[4]);
  Mat5 j = Mat5::Zero();
  j(0, 0) = cp * ct;
  j(0, 1) = -sp;
  j(0, 2) = cp * st;
  j(1, 0) = sp * ct;
  j(1, 1) = cp;
  j(1, 2) = sp * st;
  j(2, 0) = -st;
  j(2, 2) = ct;
  j(3, 3) = 1.0;
  j(4, 4) = 1.0 / ct;
  return j;
}

Mat5 VehicleModel::J_inv(const Vec5& eta) {
  Mat5 j = J(eta);
  j.topLeftCorner<3, 3>().transposeInPlace();  // R is a rotation: R^-1 = R^T
  j(4, 4) = std::cos(eta[3]);
  return j;
}

Mat5 VehicleModel::J_dot(const Vec5& eta, const Vec5& eta_dot) {
  const Attitude a(eta);
  const double st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  const double th_dot = eta_dot[3], psi_dot = eta_dot[4];
  Mat5 jd = Mat5::Zero();
  // dR/dt = dR/dtheta * theta_dot + dR/dpsi * psi_dot
  jd(0, 0) = -cp * st * th_dot - sp * ct * psi_dot;
  jd(0, 1) = -cp * psi_dot;
  jd(0, 2) = cp * ct * th_dot - sp * st * psi_dot;
  jd(1, 0) = -sp * st * th_dot + cp * ct * psi_dot;
  jd(1, 1) = -sp * psi_dot;
  jd(1, 2) = sp * ct * th_dot + cp * st * psi_dot;
  jd(2, 0) = -ct * th_dot;
  jd(2, 2) = -st * th_dot;
  jd(4, 4) = st / (ct * ct) * th_dot;  // d(sec theta)/dt
  return jd;
}

Vec5 VehicleModel::coriolis_damping_force(const Vec5& nu) const {
  const double m1 = m_diag_[0], m2 = m_diag_[1], m3 = m_diag_[2];
  const double u = nu[0], v = nu[1], w = nu[2], q = nu[3], r = nu[4];
  Vec5 f;
  // C(nu) nu, Eq. 7 expanded
  f << m3 * w * q - m2 * v * r, m1 * u * r, -m1 * u * q, (m1 - m3) * u * w, (m2 - m1) * u * v;
  // + D(nu) nu, Eq. 8
  f[0] -= (p_.X_u + p_.X_uu * std::abs(u)) * u;
  f[1] -= (p_.Y_v + p_.Y_vv * std::abs(v)) * v;
  f[2] -= (p_.Z_w + p_.Z_ww * std::abs(w)) * w;
  f[3] -= (p_.M_q + p_.M_qq * std::abs(q)) * q;
  f[4] -= (p_.N_r + p_.N_rr * std::abs(r)) * r;
  return f;
}

Vec5 VehicleModel::nu_dot(const Vec5& eta, const Vec5& nu, const Vec5& tau,
                          const Vec5& delta) const {
  return nu_dot(Attitude(eta), nu, tau, delta);
}

Vec5 VehicleModel::nu_dot(const Attitude& a, const Vec5& nu, const Vec5& tau,
                          const Vec5& delta) const {
  // M^-1 tau_delta = M^-1 M J^-1 delta = J^-1 delta
  return m_inv_diag_.cwiseProduct(tau - coriolis_damping_force(nu) - g(a)) + J_inv_times(a, delta);
}

Vec5 VehicleModel::Theta(const Vec5& eta, const Vec5& nu) const { return Theta(Attitude(eta), nu); }

Vec5 VehicleModel::Theta(const Attitude& a, const Vec5& nu) const {
  const Vec5 accel = -m_inv_diag_.cwiseProduct(coriolis_damping_force(nu) + g(a));
  return J_times(a, accel) + J_dot_times(a, J_times(a, nu), nu);
}

Vec5 J_times(const Attitude& a, const Vec5& v) {
  const double st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  Vec5 out;
  out << cp * ct * v[0] - sp * v[1] + cp * st * v[2], sp * ct * v[0] + cp * v[1] + sp * st * v[2],
      -st * v[0] + ct * v[2], v[3], v[4] / ct;
  return out;
}

Vec5 J_inv_times(const Attitude& a, const Vec5& v) {
  const double st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  Vec5 out;
  out << cp * ct * v[0] + sp * ct * v[1] - st * v[2], -sp * v[0] + cp * v[1],
      cp * st * v[0] + sp * st * v[1] + ct * v[2], v[3], v[4] * ct;
  return out;
}

}  // namespace uuvtrack

namespace uuvtrack {

Vec5 J_dot_times(const Attitude& a, const Vec5& eta_dot, const Vec5& v) {
  const double st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  const double th_dot = eta_dot[3], psi_dot = eta_dot[4];
  // The rows of VehicleModel::J_dot applied to v (only the 3x3 block and (4,4) are non-zero).
  Vec5 out;
  out << (-cp * st * th_dot - sp * ct * psi_dot) * v[0] - cp * psi_dot * v[1] +
             (cp * ct * th_dot - sp * st * psi_dot) * v[2],
      (-sp * st * th_dot + cp * ct * psi_dot) * v[0] - sp * psi_dot * v[1] +
          (sp * ct * th_dot + cp * st * psi_dot) * v[2],
      -ct * th_dot * v[0] - st * th_dot * v[2], 0.0, st / (ct * ct) * th_dot * v[4];
  return out;
}

}  // namespace uuvtrack
