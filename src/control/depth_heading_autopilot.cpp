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

GainSpec gain(const char* key, GainRule rule, double value, const char* unit, const char* what) {
  GainSpec g;
  g.key = key;
  g.rule = rule;
  g.default_value = value;
  g.unit = unit;
  g.lower = value / 4;
  g.upper = value * 4;
  g.description = what;
  return g;
}

}  // namespace

AutopilotType depth_heading_autopilot_type() {
  using R = GainRule;
  const DepthHeadingAutopilotParams d;
  AutopilotType t;
  t.spec.name = "depth-heading";
  t.spec.display_name = "ISMC heading + PID depth (PVS)";
  t.spec.summary =
      "PythonVehicleSimulator's REMUS 100 autopilot: integral sliding-mode heading on the Nomoto "
      "model, PI depth to a pitch reference, PID pitch; outputs rudder, stern-plane and rpm "
      "commands";
  t.spec.defaults_by = "PythonVehicleSimulator";
  t.spec.sections = {
      {"heading",
       {gain("T_nomoto", R::kPositive, d.T_nomoto, "s", "Nomoto time constant"),
        gain("K_nomoto", R::kPositive, d.K_nomoto, "1/s", "Nomoto gain"),
        gain("wn_d", R::kPositive, d.wn_d, "rad/s", "reference model natural frequency"),
        gain("zeta_d", R::kPositive, d.zeta_d, "", "reference model damping"),
        gain("r_max", R::kPositive, d.r_max, "rad/s", "reference model rate limit"),
        gain("lambda", R::kPositive, d.lambda, "1/s", "sliding surface"),
        gain("phi_b", R::kPositive, d.phi_b, "rad/s", "boundary layer"),
        gain("K_d", R::kNonNegative, d.K_d, "1/s", "sliding-variable feedback"),
        gain("K_sigma", R::kNonNegative, d.K_sigma, "rad/s^2", "switching gain")}},
      {"depth",
       {gain("wn_d_z", R::kPositive, d.wn_d_z, "rad/s", "depth command filter"),
        gain("Kp_z", R::kPositive, d.Kp_z, "rad/m", "depth to pitch, proportional"),
        gain("T_z", R::kPositive, d.T_z, "s", "depth loop integral time"),
        gain("Kp_theta", R::kPositive, d.Kp_theta, "", "pitch, proportional"),
        gain("Kd_theta", R::kNonNegative, d.Kd_theta, "s", "pitch, derivative"),
        gain("Ki_theta", R::kNonNegative, d.Ki_theta, "1/s", "pitch, integral"),
        gain("K_w", R::kNonNegative, d.K_w, "s/m", "heave velocity feedback")}},
      {"speed",
       {gain("rpm_per_speed", R::kNonNegative, d.rpm_per_speed, "rpm s/m", "feedforward"),
        gain("Kp_u", R::kNonNegative, d.Kp_u, "rpm s/m", "speed, proportional"),
        gain("Ki_u", R::kNonNegative, d.Ki_u, "rpm/m", "speed, integral"),
        gain("max_rpm", R::kPositive, d.max_rpm, "rpm", "anti-windup limit")}}};
  t.make = [](const GainValues& g) -> std::unique_ptr<AuvAutopilot> {
    // One number per gain: the loader reads a scalar onto every DOF; take the first.
    const auto v = [&g](const char* section, const char* key) { return g.at(section, key)[0]; };
    DepthHeadingAutopilotParams p;
    p.T_nomoto = v("heading", "T_nomoto");
    p.K_nomoto = v("heading", "K_nomoto");
    p.wn_d = v("heading", "wn_d");
    p.zeta_d = v("heading", "zeta_d");
    p.r_max = v("heading", "r_max");
    p.lambda = v("heading", "lambda");
    p.phi_b = v("heading", "phi_b");
    p.K_d = v("heading", "K_d");
    p.K_sigma = v("heading", "K_sigma");
    p.wn_d_z = v("depth", "wn_d_z");
    p.Kp_z = v("depth", "Kp_z");
    p.T_z = v("depth", "T_z");
    p.Kp_theta = v("depth", "Kp_theta");
    p.Kd_theta = v("depth", "Kd_theta");
    p.Ki_theta = v("depth", "Ki_theta");
    p.K_w = v("depth", "K_w");
    p.rpm_per_speed = v("speed", "rpm_per_speed");
    p.Kp_u = v("speed", "Kp_u");
    p.Ki_u = v("speed", "Ki_u");
    p.max_rpm = v("speed", "max_rpm");
    return std::make_unique<DepthHeadingController>(p);
  };
  return t;
}

}  // namespace uuvtrack
