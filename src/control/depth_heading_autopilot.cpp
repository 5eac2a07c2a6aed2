#include "uuvtrack/control/depth_heading_autopilot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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
                                   double psi_ref, double n_ref, double h, double theta_ref) {
  const double z = eta[kZ], theta = eta[kTheta], psi = eta[kPsi];
  const double w = nu[2], q = nu[4], r = nu[5];

  // Depth: filtered command, outer PI loop to a pitch angle, inner PID-type pitch loop.
  const double decay = std::exp(-h * p_.wn_d_z);
  s_.z_d = decay * s_.z_d + (1 - decay) * z_ref;
  const bool pitch_given = std::isfinite(theta_ref);
  const double theta_d =
      pitch_given ? theta_ref : p_.Kp_z * ((z - s_.z_d) + s_.z_int / p_.T_z);
  s_.theta_d = theta_d;
  const double e_theta = gnc::ssa(theta - theta_d);
  const double delta_s =
      p_.Kp_theta * e_theta + p_.Kd_theta * q + p_.Ki_theta * s_.theta_int + p_.K_w * w;
  if (!pitch_given) s_.z_int += h * (z - s_.z_d);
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

void DepthHeadingAutopilot::start_at(double z, double psi) {
  s_.z_d = z;
  s_.psi_d = psi;
}

double DepthHeadingAutopilot::speed_rpm(double u_d, double u, double h) {
  const double e = u_d - u;
  const double n = p_.rpm_per_speed * u_d + p_.Kp_u * e + p_.Ki_u * s_.u_int;
  if (n > 0 && n < p_.max_rpm) s_.u_int += h * e;  // frozen at a limit: no windup
  return n;
}

namespace {

/// The registered autopilot: PVS's depth and heading loops, the propeller holding an rpm or,
/// with a speed reference, the speed loop.
class DepthHeadingController final : public AuvAutopilot {
 public:
  explicit DepthHeadingController(const DepthHeadingAutopilotParams& p) : params_(p), pilot_(p) {}
  void reset() override {
    pilot_ = DepthHeadingAutopilot(params_);
    started_ = false;
  }
  AutopilotCommand update(const Vec6& eta, const Vec6& nu, const AutopilotReference& ref,
                          double h) override {
    if (!started_) pilot_.start_at(eta[kZ], eta[kPsi]);  // from where the vehicle is
    started_ = true;
    AutopilotCommand c;
    c.psi_d = pilot_.state().psi_d;  // the reference the heading law uses in this period
    c.r_d = pilot_.state().r_d;
    const double n_ref = std::isnan(ref.speed) ? ref.rpm : pilot_.speed_rpm(ref.speed, nu[0], h);
    const Vec3 u = pilot_.update(eta, nu, ref.depth, ref.heading, n_ref, h, ref.pitch);
    c.rudder = u[0];
    c.stern_plane = u[1];
    c.rpm = u[2];
    c.theta_d = pilot_.state().theta_d;
    return c;
  }

 private:
  DepthHeadingAutopilotParams params_;
  DepthHeadingAutopilot pilot_;
  bool started_ = false;
};

}  // namespace

AutopilotType depth_heading_autopilot_type() {
  AutopilotType t;
  t.spec.name = "depth-heading";
  t.spec.display_name = "ISMC heading + PID depth (PVS)";
  t.spec.summary =
      "PythonVehicleSimulator's REMUS 100 autopilot: integral sliding-mode heading on the Nomoto "
      "model, PI depth to a pitch reference, PID pitch; outputs rudder, stern-plane and rpm "
      "commands";
  t.spec.defaults_by = "PythonVehicleSimulator";
  t.spec.sections = autopilot_sections(kDepthHeadingGainFields);
  t.make = [](const GainValues& g) -> std::unique_ptr<AuvAutopilot> {
    return std::make_unique<DepthHeadingController>(
        autopilot_params_from(g, kDepthHeadingGainFields));
  };
  return t;
}

}  // namespace uuvtrack
