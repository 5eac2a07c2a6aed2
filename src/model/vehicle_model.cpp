#include "uuvtrack/model/vehicle_model.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "uuvtrack/core/rk4.h"
#include "model/paper_plant.h"
#include "model/vehicle_rhs.h"

namespace uuvtrack {

namespace {

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0;
  return s;
}

/// C(nu) nu for the Coriolis matrix of Fossen's m2c(M, nu), without forming it:
/// with a = M nu, C(nu) nu = [nu2 x a1; nu1 x a1 + nu2 x a2].
inline Vec6 coriolis_force(const Vec6& a, const Vec6& nu) {
  const double u = nu[0], v = nu[1], w = nu[2], p = nu[3], q = nu[4], r = nu[5];
  Vec6 f;
  f << q * a[2] - r * a[1], r * a[0] - p * a[2], p * a[1] - q * a[0],
      (v * a[2] - w * a[1]) + (q * a[5] - r * a[4]), (w * a[0] - u * a[2]) + (r * a[3] - p * a[5]),
      (u * a[1] - v * a[0]) + (p * a[4] - q * a[3]);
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
    : p_(parameters),
      mask_(parameters.dofs.mask()),
      roll_held_(!parameters.dofs.contains(kPhi)),
      // the roll-held formulas give 0 for roll themselves: only sets without pitch need masks
      output_mask_needed_(!(parameters.dofs == DofSet::all() || parameters.dofs == DofSet::paper())) {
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
  m_diag_ = M_.diagonal();
  gm_ = p_.W * p_.r_G - p_.B * p_.r_B;
  d_lin_diag_ = D_L_.diagonal();
  for (int i = 0; i < kMaxDofs; ++i) m_inv_diag_[i] = mask_[i] > 0 ? 1.0 / m_diag_[i] : 0.0;
  if (diagonal_) M_inv_ = m_inv_diag_.asDiagonal();
  auto paper = std::make_shared<PaperPlantCoefficients<double>>();
  for (int i = 0; i < kMaxDofs; ++i) {
    paper->m[i] = m_diag_[i];
    paper->m_inv[i] = m_inv_diag_[i];
    paper->d_lin[i] = d_lin_diag_[i];
    paper->d_quad[i] = D_quadratic_[i];
  }
  paper->net = p_.W - p_.B;
  for (int i = 0; i < 3; ++i) paper->gm[i] = gm_[i];
  paper_ = std::move(paper);
}

const PaperPlantCoefficients<double>& VehicleModel::paper_coefficients() const { return *paper_; }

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

Vec6 VehicleModel::g(const Attitude& a) const { return masked(restoring(a)); }

Vec6 VehicleModel::restoring(const Attitude& a) const {
  // Fossen's gvect(W, B, theta, phi, r_bg, r_bb), with W r_G - B r_B = gm_ precomputed
  const double net = p_.W - p_.B;  // N, positive when the vehicle is heavy
  const double st = a.st, ct = a.ct;
  Vec6 g;
  if (roll_held_) {  // phi = 0
    g << net * st, 0.0, -net * ct, -gm_[1] * ct, gm_[2] * st + gm_[0] * ct, -gm_[1] * st;
    return g;
  }
  const double sphi = a.sphi, cphi = a.cphi;
  g << net * st, -net * ct * sphi, -net * ct * cphi, -gm_[1] * ct * cphi + gm_[2] * ct * sphi,
      gm_[2] * st + gm_[0] * ct * cphi, -gm_[0] * ct * sphi - gm_[1] * st;
  return g;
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
  if (diagonal_) return m_inv_diag_.cwiseProduct(f);
  return M_inv_ * f;
}

Vec6 VehicleModel::M_times(const Vec6& a) const {
  if (diagonal_) return m_diag_.cwiseProduct(a);
  return M_ * a;
}

inline void VehicleModel::add_damping(const Vec6& nu_r, Vec6& f) const {
  if (diagonal_) {
    for (int i = 0; i < kMaxDofs; ++i)
      f[i] += (d_lin_diag_[i] + D_quadratic_[i] * std::abs(nu_r[i])) * nu_r[i];
  } else {
    f += D_L_ * nu_r + D_quadratic_.cwiseProduct(nu_r.cwiseAbs()).cwiseProduct(nu_r);
  }
}

Vec6 VehicleModel::coriolis_damping_force(const Vec6& nu) const {
  return masked(coriolis_damping(nu));
}

Vec6 VehicleModel::coriolis_damping(const Vec6& nu) const {
  Vec6 f = coriolis_force(diagonal_ ? m_diag_.cwiseProduct(nu) : Vec6(M_ * nu), nu);
  add_damping(nu, f);
  return f;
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
  return M_inv_times(tau - coriolis_damping(nu) - restoring(a)) + J_inv_times(a, delta);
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
  if (!paper_straight_line()) {
    x_dot << J_times(a, nu), nu_dot(a, nu, tau, delta);
    return x_dot;
  }
  // The paper's vehicle (diagonal M and D_L, roll held, x y z theta psi): J_times, then
  // M^-1 (tau - (C nu + D nu) - g) + J^-1 delta, in one straight line (paper_plant.h).
  paper_state_derivative(*paper_, pitch_yaw(a), nu.data(), tau.data(), delta.data(), x_dot.data());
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
  if (paper_straight_line()) return paper_theta(a, nu);
  const Vec6 accel = -M_inv_times(coriolis_damping(nu) + restoring(a));
  return J_times(a, accel) + J_dot_times(a, J_times(a, nu), nu);
}

Vec6 VehicleModel::paper_theta(const Attitude& a, const Vec6& nu) const {
  double theta[6];
  uuvtrack::paper_theta(*paper_, pitch_yaw(a), nu.data(), theta);
  return Eigen::Map<const Vec6>(theta);
}

Vec6 VehicleModel::J_times(const Attitude& a, const Vec6& v) const {
  const double sf = a.sphi, cf = a.cphi, st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  Vec6 out;
  if (roll_held_) {  // phi = 0: R = Rz(psi) Ry(theta), T = [1 0 tan; 0 1 0; 0 0 1/cos]
    out[0] = cp * ct * v[0] - sp * v[1] + cp * st * v[2];
    out[1] = sp * ct * v[0] + cp * v[1] + sp * st * v[2];
    out[2] = -st * v[0] + ct * v[2];
    out[3] = 0.0;
    out[4] = v[4];
    out[5] = v[5] / ct;
    return mask_output(out);
  }
  // R_zyx(phi, theta, psi) [u v w]
  out[0] = cp * ct * v[0] + (-sp * cf + cp * st * sf) * v[1] + (sp * sf + cp * cf * st) * v[2];
  out[1] = sp * ct * v[0] + (cp * cf + sf * st * sp) * v[1] + (-cp * sf + st * sp * cf) * v[2];
  out[2] = -st * v[0] + ct * sf * v[1] + ct * cf * v[2];
  // T_zyx(phi, theta) [p q r]
  out[3] = v[3] + (sf * v[4] + cf * v[5]) * (st / ct);
  out[4] = cf * v[4] - sf * v[5];
  out[5] = (sf * v[4] + cf * v[5]) / ct;
  return mask_output(out);
}

Vec6 VehicleModel::J_inv_times(const Attitude& a, const Vec6& v) const {
  const double sf = a.sphi, cf = a.cphi, st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  Vec6 out;
  if (roll_held_) {  // phi = 0
    out[0] = cp * ct * v[0] + sp * ct * v[1] - st * v[2];
    out[1] = -sp * v[0] + cp * v[1];
    out[2] = cp * st * v[0] + sp * st * v[1] + ct * v[2];
    out[3] = 0.0;
    out[4] = v[4];
    out[5] = v[5] * ct;
    return mask_output(out);
  }
  // R^T [x_dot y_dot z_dot]
  out[0] = cp * ct * v[0] + sp * ct * v[1] - st * v[2];
  out[1] = (-sp * cf + cp * st * sf) * v[0] + (cp * cf + sf * st * sp) * v[1] + ct * sf * v[2];
  out[2] = (sp * sf + cp * cf * st) * v[0] + (-cp * sf + st * sp * cf) * v[1] + ct * cf * v[2];
  // T^-1 [phi_dot theta_dot psi_dot]
  out[3] = v[3] - st * v[5];
  out[4] = cf * v[4] + ct * sf * v[5];
  out[5] = -sf * v[4] + ct * cf * v[5];
  return mask_output(out);
}

Vec6 VehicleModel::J_dot_times(const Attitude& a, const Vec6& eta_dot, const Vec6& v) const {
  const double sf = a.sphi, cf = a.cphi, st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  const Vec6 rate = masked(eta_dot);  // a DOF outside the set does not move
  const double fd = rate[kPhi], td = rate[kTheta], pd = rate[kPsi];
  Vec6 out;
  if (roll_held_) {  // phi = 0, phi_dot = 0: only theta and psi move R and T
    out << (-cp * st * td - sp * ct * pd) * v[0] - cp * pd * v[1] +
               (cp * ct * td - sp * st * pd) * v[2],
        (-sp * st * td + cp * ct * pd) * v[0] - sp * pd * v[1] +
            (sp * ct * td + cp * st * pd) * v[2],
        -ct * td * v[0] - st * td * v[2], 0.0, 0.0, st / (ct * ct) * td * v[5];
    return mask_output(out);
  }
  // dR/dt = dR/dphi phi_dot + dR/dtheta theta_dot + dR/dpsi psi_dot, entry by entry
  const double r00 = -cp * st * td - sp * ct * pd;
  const double r01 =
      (sp * sf + cp * st * cf) * fd + cp * ct * sf * td - (cp * cf + sp * st * sf) * pd;
  const double r02 =
      (sp * cf - cp * st * sf) * fd + cp * ct * cf * td + (cp * sf - sp * st * cf) * pd;
  const double r10 = -sp * st * td + cp * ct * pd;
  const double r11 =
      (-cp * sf + sp * st * cf) * fd + sp * ct * sf * td + (-sp * cf + cp * st * sf) * pd;
  const double r12 =
      (-cp * cf - sp * st * sf) * fd + sp * ct * cf * td + (sp * sf + cp * st * cf) * pd;
  const double r20 = -ct * td;
  const double r21 = ct * cf * fd - st * sf * td;
  const double r22 = -ct * sf * fd - st * cf * td;
  // dT/dt
  const double sec2 = 1.0 / (ct * ct);
  const double t01 = cf * (st / ct) * fd + sf * sec2 * td;
  const double t02 = -sf * (st / ct) * fd + cf * sec2 * td;
  const double t11 = -sf * fd, t12 = -cf * fd;
  const double t21 = cf / ct * fd + sf * st * sec2 * td;
  const double t22 = -sf / ct * fd + cf * st * sec2 * td;
  out << r00 * v[0] + r01 * v[1] + r02 * v[2], r10 * v[0] + r11 * v[1] + r12 * v[2],
      r20 * v[0] + r21 * v[1] + r22 * v[2], t01 * v[4] + t02 * v[5], t11 * v[4] + t12 * v[5],
      t21 * v[4] + t22 * v[5];
  return masked(out);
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
