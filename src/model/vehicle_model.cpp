#include "uuvtrack/model/vehicle_model.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "uuvtrack/core/rk4.h"
#include "model/vehicle_dynamics.h"
#include "model/vehicle_rhs.h"

namespace uuvtrack {

namespace {

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0;
  return s;
}

/// A six-vector's storage as the array the templated model writes.
double (&six(Vec6& v))[6] { return *reinterpret_cast<double(*)[6]>(v.data()); }

/// C(nu) nu for the Coriolis matrix of Fossen's m2c(M, nu), with a = M nu (vehicle_dynamics.h).
inline Vec6 coriolis_force(const Vec6& a, const Vec6& nu) {
  Vec6 f;
  dynamics::coriolis_force(a.data(), nu.data(), six(f));
  return f;
}

/// Fossen's m2c(M, nu): the Coriolis-centripetal matrix of a symmetric 6x6 M.
Mat6 coriolis_matrix(const Mat6& M, const Vec6& nu) {
  const Vec6 a = M * nu;
  Mat6 c = Mat6::Zero();
  c.block<3, 3>(0, 3) = -skew(a.head<3>());
  c.block<3, 3>(3, 0) = -skew(a.head<3>());
  c.block<3, 3>(3, 3) = -skew(a.tail<3>());
  return c;
}

bool diagonal_matrix(const Mat6& m) { return (m - Mat6(m.diagonal().asDiagonal())).isZero(0.0); }

}  // namespace

Attitude::Attitude(const Vec6& eta) {
  if (eta[kPhi] != 0.0) ::sincos(eta[kPhi], &sphi, &cphi);  // else roll is held: 0 and 1
  ::sincos(eta[kTheta], &st, &ct);
  ::sincos(eta[kPsi], &sp, &cp);
}

Attitude::Attitude(const Attitude& base, const Vec6& eta_base, const Vec6& eta) {
  const double d_phi = eta[kPhi] - eta_base[kPhi];
  const double d_theta = eta[kTheta] - eta_base[kTheta];
  const double d_psi = eta[kPsi] - eta_base[kPsi];
  if (d_phi == 0.0 && d_theta == 0.0 && d_psi == 0.0) {
    *this = base;  // RK4's first stage: what rotate_small gives for d = 0, bit for bit
    return;
  }
  if (std::abs(d_phi) > 0.01 || std::abs(d_theta) > 0.01 || std::abs(d_psi) > 0.01) {
    *this = Attitude(eta);
    return;
  }
  if (d_phi == 0.0) {
    sphi = base.sphi, cphi = base.cphi;  // roll held (a DOF set without it): exact
  } else {
    rotate_small(base.sphi, base.cphi, d_phi, sphi, cphi);
  }
  rotate_small(base.st, base.ct, d_theta, st, ct);
  rotate_small(base.sp, base.cp, d_psi, sp, cp);
}

VehicleModel::VehicleModel(const VehicleParameters& parameters)
    : p_(parameters), mask_(parameters.dofs.mask()) {
  const Mat6 P = mask_.asDiagonal();
  M_RB_ = P * M_RB() * P;
  M_A_ = P * p_.M_A * P;
  M_ = M_RB_ + M_A_;
  D_L_ = P * p_.D_L * P;
  D_quadratic_ = masked(p_.D_quadratic);
  // The inverse on the DOF set: invert M with unit rows and columns outside it, then zero them.
  const Mat6 I_out = Vec6(Vec6::Ones() - mask_).asDiagonal();
  M_inv_ = P * (M_ + I_out).inverse() * P;
  diagonal_ = diagonal_matrix(M_RB_) && diagonal_matrix(M_A_) && diagonal_matrix(D_L_);
  if (diagonal_) {
    Vec6 m_inv_diag;
    for (int i = 0; i < kMaxDofs; ++i) m_inv_diag[i] = mask_[i] > 0 ? 1.0 / M_(i, i) : 0.0;
    M_inv_ = m_inv_diag.asDiagonal();
  }
  constants_ = std::make_shared<const VehicleConstants<double>>(vehicle_constants(*this));
  shape_ = std::make_shared<const VehicleShape>(vehicle_shape(*this));
}

Mat6 VehicleModel::M_RB() const {
  Mat6 m;
  const Mat3 S = skew(p_.r_G);
  m << p_.m * Mat3::Identity(), -p_.m * S, p_.m * S, p_.I_o;
  return m;
}

Mat6 VehicleModel::C(const Vec6& nu) const {
  const Vec6 n = masked(nu);
  const Mat6 P = mask_.asDiagonal();
  return P * (coriolis_matrix(M_RB_, n) + coriolis_matrix(M_A_, n)) * P;
}

Mat6 VehicleModel::D(const Vec6& nu_r) const {
  return D_L_ + Mat6(D_quadratic_.cwiseProduct(nu_r.cwiseAbs()).asDiagonal());
}

Vec6 VehicleModel::g(const Attitude& a) const {
  Vec6 g;
  dynamics::restoring(*shape_, *constants_, attitude_of(a), six(g));
  return masked(g);
}

Mat6 VehicleModel::J(const Vec6& eta) const {
  Mat6 j;
  for (int c = 0; c < kMaxDofs; ++c) j.col(c) = J_times(Attitude(eta), Vec6::Unit(c));
  return j.cwiseProduct(mask_ * mask_.transpose());
}

Mat6 VehicleModel::J_inv(const Vec6& eta) const {
  Mat6 j;
  for (int c = 0; c < kMaxDofs; ++c) j.col(c) = J_inv_times(Attitude(eta), Vec6::Unit(c));
  return j.cwiseProduct(mask_ * mask_.transpose());
}

Mat6 VehicleModel::J_dot(const Vec6& eta, const Vec6& eta_dot) const {
  Mat6 j;
  for (int c = 0; c < kMaxDofs; ++c) j.col(c) = J_dot_times(Attitude(eta), eta_dot, Vec6::Unit(c));
  return j.cwiseProduct(mask_ * mask_.transpose());
}

Vec6 VehicleModel::M_inv_times(const Vec6& f) const {
  Vec6 out;
  dynamics::M_inv_times(*shape_, *constants_, f.data(), six(out));
  return out;
}

Vec6 VehicleModel::M_times(const Vec6& a) const {
  Vec6 out;
  dynamics::M_times(*shape_, *constants_, a.data(), six(out));
  return out;
}

inline void VehicleModel::add_damping(const Vec6& nu_r, Vec6& f) const {
  if (diagonal_) {
    for (int i = 0; i < kMaxDofs; ++i)
      f[i] += (D_L_(i, i) + D_quadratic_[i] * std::abs(nu_r[i])) * nu_r[i];
  } else {
    f += D_L_ * nu_r + D_quadratic_.cwiseProduct(nu_r.cwiseAbs()).cwiseProduct(nu_r);
  }
}

Vec6 VehicleModel::coriolis_damping_force(const Vec6& nu) const {
  Vec6 f;
  dynamics::coriolis_damping(*shape_, *constants_, nu.data(), six(f));
  return masked(f);
}

Vec6 VehicleModel::coriolis_damping_force(const Vec6& nu, const Vec6& nu_r) const {
  Vec6 f = diagonal_ ? coriolis_force(M_RB_.diagonal().cwiseProduct(nu), nu) +
                           coriolis_force(M_A_.diagonal().cwiseProduct(nu_r), nu_r)
                     : coriolis_force(M_RB_ * nu, nu) + coriolis_force(M_A_ * nu_r, nu_r);
  add_damping(nu_r, f);
  return masked(f);
}

Vec6 VehicleModel::nu_dot(const Attitude& a, const Vec6& nu, const Vec6& tau,
                          const Vec6& delta) const {
  // M^-1 tau_delta = M^-1 M J^-1 delta = J^-1 delta
  // M^-1 is zero outside the DOF set: the forces there need no masking
  Vec6 out;
  dynamics::nu_dot(*shape_, *constants_, attitude_of(a), nu.data(), tau.data(), delta.data(),
                   six(out));
  return out;
}

Vec6 VehicleModel::nu_dot(const Attitude& a, const Vec6& nu, const Vec6& nu_r, const Vec6& tau,
                          const Vec6& delta) const {
  const Vec3 nu_c = (nu - nu_r).head<3>();
  const Vec3 omega = nu.tail<3>();
  Vec6 nu_c_dot = Vec6::Zero();
  nu_c_dot.head<3>() = -omega.cross(nu_c);  // d/dt (R^T v_c^n) = -S(omega) R^T v_c^n
  return M_inv_times(tau + M_A_ * nu_c_dot - coriolis_damping_force(nu, nu_r) - g(a)) +
         J_inv_times(a, delta);
}

Vec12 VehicleModel::state_derivative(const Attitude& a, const Vec6& nu, const Vec6& tau,
                                     const Vec6& delta) const {
  Vec12 x_dot;
  dynamics::state_derivative(*shape_, *constants_, attitude_of(a), nu.data(), tau.data(),
                             delta.data(), x_dot.data());
  return x_dot;
}

Vec12 VehicleModel::rk4_step(const Attitude& attitude, const Vec12& x, const Vec6& tau,
                             const Vec6& delta_start, const Vec6& delta_mid,
                             const Vec6& delta_end, double h) const {
  const Vec6 eta = x.head<6>();
  const auto f = [&](const Vec12& x_stage, const Vec6& delta) {
    return detail::vehicle_rhs(*this, attitude, eta, x_stage, tau, delta);
  };
  return rk4_step_with_input(f, x, h, delta_start, delta_mid, delta_end);
}

Vec6 VehicleModel::Theta(const Attitude& a, const Vec6& nu) const {
  Vec6 out;
  dynamics::theta(*shape_, *constants_, attitude_of(a), nu.data(), six(out));
  return out;
}

Vec6 VehicleModel::J_times(const Attitude& a, const Vec6& v) const {
  Vec6 out;
  dynamics::J_times(*shape_, *constants_, attitude_of(a), v.data(), six(out));
  return out;
}

Vec6 VehicleModel::J_inv_times(const Attitude& a, const Vec6& v) const {
  Vec6 out;
  dynamics::J_inv_times(*shape_, *constants_, attitude_of(a), v.data(), six(out));
  return out;
}

Vec6 VehicleModel::J_dot_times(const Attitude& a, const Vec6& eta_dot, const Vec6& v) const {
  Vec6 out;
  dynamics::J_dot_times(*shape_, *constants_, attitude_of(a), eta_dot.data(), v.data(), six(out));
  return out;
}

VehicleParameters scale_parameters(const VehicleParameters& p, const ParameterScale& s) {
  VehicleParameters out = p;
  out.m *= s.mass;
  out.I_o *= s.inertia;
  out.M_A *= s.added_mass;
  out.D_L *= s.damping;
  out.D_quadratic *= s.damping;
  out.W *= s.restoring;
  out.B *= s.restoring;
  return out;
}

bool is_supported_dof_set(DofSet dofs) {
  constexpr unsigned x = 1u << kX, y = 1u << kY, z = 1u << kZ, phi = 1u << kPhi,
                     theta = 1u << kTheta, psi = 1u << kPsi;
  const unsigned b = dofs.bits();
  return b == (x | y | z | phi | theta | psi) || b == (x | y | z | theta | psi) ||
         b == (x | y | z | psi) || b == (x | y | psi);
}

}  // namespace uuvtrack
