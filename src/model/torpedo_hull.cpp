#include "uuvtrack/model/torpedo_hull.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "uuvtrack/model/gnc.h"
#include "uuvtrack/model/hull_forces.h"

namespace uuvtrack {

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("torpedo hull: ") + what);
}

}  // namespace

TorpedoHull::TorpedoHull(const TorpedoHullParams& params) : p_(params) {
  require(p_.length > 0 && p_.diameter > 0 && p_.diameter < p_.length,
          "length and diameter > 0, the diameter below the length (a prolate spheroid)");
  require(p_.rho > 0 && p_.g > 0, "rho and g > 0");
  require(p_.T_surge > 0 && p_.T_sway > 0 && p_.T_heave > 0 && p_.T_yaw > 0,
          "time constants > 0");
  require(p_.zeta_roll >= 0 && p_.zeta_pitch >= 0 && p_.added_roll_inertia_ratio >= 0 &&
              p_.linear_damping_fade >= 0 && p_.wetted_area_ratio > 0 && p_.drag_coefficient >= 0,
          "damping ratios, fade and drag coefficient >= 0, wetted-area ratio > 0");
  require(p_.cross_flow_strips >= 1 && p_.cross_flow_strips <= 1000, "cross_flow_strips in 1..1000");
  require(p_.r_G[2] > p_.r_B[2], "the CG below the CB (z_G > z_B), for a roll frequency");

  a_ = p_.length / 2;
  b_ = p_.diameter / 2;
  m_ = 4.0 / 3.0 * kPi * p_.rho * a_ * b_ * b_;  // the spheroid's displaced water
  Mat6 M_cg = Mat6::Zero();
  M_cg.diagonal() << m_, m_, m_, inertia_about_cg().diagonal();
  const Mat6 H = gnc::Hmtrx(p_.r_G);
  M_RB_ = H.transpose() * M_cg * H;

  // Lamb's k-factors of a prolate spheroid of eccentricity e (Fossen 2021, Sec. 8.4.2)
  const double e = std::sqrt(1 - (b_ / a_) * (b_ / a_));
  const double e2 = e * e, e3 = e2 * e;
  const double log_ratio = std::log((1 + e) / (1 - e));
  const double alpha_0 = 2 * (1 - e2) / e3 * (0.5 * log_ratio - e);
  const double beta_0 = 1 / e2 - (1 - e2) / (2 * e3) * log_ratio;
  const double k1 = alpha_0 / (2 - alpha_0), k2 = beta_0 / (2 - beta_0);
  const double k_rot = e2 * e2 * (beta_0 - alpha_0) /
                       ((2 - e2) * (2 * e2 - (2 - e2) * (beta_0 - alpha_0)));
  const Vec3 I = inertia_about_cg().diagonal();
  M_A_ = Mat6::Zero();
  M_A_.diagonal() << m_ * k1, m_ * k2, m_ * k2, p_.added_roll_inertia_ratio * I[0],
      k_rot * I[1], k_rot * I[1];
  const Mat6 M = M_RB_ + M_A_;
  M_inv_ = M.inverse();

  const double W = weight();
  const double w_roll = std::sqrt(W * (p_.r_G[2] - p_.r_B[2]) / M(3, 3));   // rad/s
  const double w_pitch = std::sqrt(W * (p_.r_G[2] - p_.r_B[2]) / M(4, 4));  // rad/s
  D_ << M(0, 0) / p_.T_surge, M(1, 1) / p_.T_sway, M(2, 2) / p_.T_heave,
      M(3, 3) * 2 * p_.zeta_roll * w_roll, M(4, 4) * 2 * p_.zeta_pitch * w_pitch,
      M(5, 5) / p_.T_yaw;

  S_ = p_.wetted_area_ratio * p_.length * p_.diameter;
  CD_0_ = p_.drag_coefficient * kPi * b_ * b_ / S_;
}

Mat3 TorpedoHull::inertia_about_cg() const {
  const double I_x = 2.0 / 5.0 * m_ * b_ * b_;
  const double I_y = 1.0 / 5.0 * m_ * (a_ * a_ + b_ * b_);
  return Vec3(I_x, I_y, I_y).asDiagonal();
}

VehicleParameters TorpedoHull::vehicle_parameters(const std::string& name,
                                                  const std::string& source) const {
  VehicleParameters v;
  v.name = name;
  v.source = source;
  v.dofs = DofSet::all();
  v.m = m_;
  v.r_G = p_.r_G;
  v.r_B = p_.r_B;
  v.I_o = M_RB_.bottomRightCorner<3, 3>();  // = I_CG - m S(r_G)^2, the inertia about the CO
  v.M_A = M_A_;
  v.D_L = D_.asDiagonal();
  v.W = weight();
  v.B = weight();
  return v;
}

Vec6 TorpedoHull::current_in_body(const Vec6& eta, const Vec3& v_c_ned) {
  const double cp = std::cos(eta[kPsi]), sp = std::sin(eta[kPsi]);
  Vec6 nu_c = Vec6::Zero();
  nu_c[0] = cp * v_c_ned[0] + sp * v_c_ned[1];   // V cos(beta - psi)
  nu_c[1] = -sp * v_c_ned[0] + cp * v_c_ned[1];  // V sin(beta - psi)
  return nu_c;
}

Vec6 TorpedoHull::coriolis_force(const Vec6& nu_r) const {
  Mat6 C_A = gnc::m2c(M_A_, nu_r);
  if (p_.zero_munk_terms)
    for (const auto& [i, j] : {std::pair{4, 0}, {0, 4}, {4, 2}, {2, 4}, {5, 0}, {0, 5}, {5, 1},
                               {1, 5}})
      C_A(i, j) = 0;
  return (gnc::m2c(M_RB_, nu_r) + C_A) * nu_r;
}

Vec6 TorpedoHull::damping_force(const Vec6& nu_r) const {
  const double U_r = nu_r.head<3>().norm();
  Vec6 d = D_;
  const double fade = std::exp(-p_.linear_damping_fade * U_r);
  d[0] *= fade;
  d[1] *= fade;
  return d.cwiseProduct(nu_r);
}

Vec6 TorpedoHull::hull_force(const Vec6& nu_r) const {
  const double U_r = nu_r.head<3>().norm();
  const double alpha = std::atan2(nu_r[2], nu_r[0]);
  return gnc::forceLiftDrag(p_.diameter, S_, CD_0_, alpha, U_r, p_.rho) +
         gnc::crossFlowDrag(p_.length, p_.diameter, p_.diameter, nu_r, p_.rho,
                            p_.cross_flow_strips);
}

Vec6 TorpedoHull::restoring_force(const Vec6& eta) const {
  return gnc::gvect(weight(), weight(), eta[kTheta], eta[kPhi], p_.r_G, p_.r_B);
}

Vec6 TorpedoHull::nu_dot(const Vec6& eta, const Vec6& nu, const Vec6& tau,
                         const Vec3& v_c_ned) const {
  const Vec6 nu_c = current_in_body(eta, v_c_ned);
  const Vec6 nu_r = nu - nu_c;
  Vec6 Dnu_c = Vec6::Zero();
  Dnu_c[0] = nu[5] * nu_c[1];
  Dnu_c[1] = -nu[5] * nu_c[0];
  const Vec6 sum = tau + hull_force(nu_r) - coriolis_force(nu_r) - damping_force(nu_r) -
                   restoring_force(eta);
  return Dnu_c + M_inv_ * sum;
}

}  // namespace uuvtrack
