#include "uuvtrack/control/depth_heading_autopilot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "uuvtrack/model/gnc.h"

namespace uuvtrack {

DepthHeadingAutopilot::DepthHeadingAutopilot(const DepthHeadingAutopilotParams& params)
    : p_(params) {
  if (!(p_.T_nomoto > 0 && p_.K_nomoto != 0 && p_.phi_b > 0 && p_.T_z > 0 && p_.r_max > 0 &&
        p_.wn_d > 0 && p_.wn_d_z > 0))
    throw std::invalid_argument(
        "depth-heading autopilot: T_nomoto, phi_b, T_z, r_max, wn_d, wn_d_z > 0 and K_nomoto != 0");
}

Vec3 DepthHeadingAutopilot::update(const Vec6& eta, const Vec6& nu, double z_ref,
                                   double psi_ref, double n_ref, double h) {
  const double z = eta[kZ], theta = eta[kTheta], psi = eta[kPsi];
  const double w = nu[2], q = nu[4], r = nu[5];

  // Depth: filtered command, outer PI loop to a pitch angle, inner PID-type pitch loop.
  const double decay = std::exp(-h * p_.wn_d_z);
  s_.z_d = decay * s_.z_d + (1 - decay) * z_ref;
  const double theta_d = p_.Kp_z * ((z - s_.z_d) + s_.z_int / p_.T_z);
  const double e_theta = gnc::ssa(theta - theta_d);
  const double delta_s =
      p_.Kp_theta * e_theta + p_.Kd_theta * q + p_.Ki_theta * s_.theta_int + p_.K_w * w;
  s_.z_int += h * (z - s_.z_d);
  s_.theta_int += h * e_theta;

  // Heading: integral SMC on the Nomoto model, errors against the reference model's states.
  const double e = gnc::ssa(psi - s_.psi_d), e_r = r - s_.r_d;
  const double lam = p_.lambda;
  const double r_r_dot = s_.a_d - 2 * lam * e_r - lam * lam * e;  // reference yaw acceleration
  const double r_r = s_.r_d - 2 * lam * e - lam * lam * s_.e_psi_int;
  const double sigma = e_r + 2 * lam * e + lam * lam * s_.e_psi_int;
  const double switching = std::abs(sigma / p_.phi_b) > 1.0 ? (sigma > 0 ? 1.0 : -1.0)
                                                            : sigma / p_.phi_b;
  const double delta_r =
      (p_.T_nomoto * r_r_dot + r_r - p_.K_d * sigma - p_.K_sigma * switching) / p_.K_nomoto;
  s_.e_psi_int += h * e;

  // The third-order reference model psi_d, r_d, a_d toward psi_ref (forward Euler), rate-limited.
  const double wn = p_.wn_d, k = 2 * p_.zeta_d + 1;
  const double jerk = wn * wn * wn * (psi_ref - s_.psi_d) - k * wn * wn * s_.r_d - k * wn * s_.a_d;
  s_.psi_d += h * s_.r_d;
  s_.r_d = std::clamp(s_.r_d + h * s_.a_d, -p_.r_max, p_.r_max);
  s_.a_d += h * jerk;

  return Vec3(delta_r, delta_s, n_ref);
}

}  // namespace uuvtrack
