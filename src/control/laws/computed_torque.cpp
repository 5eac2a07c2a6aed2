#include "uuvtrack/control/laws/computed_torque.h"

namespace uuvtrack {

void ComputedTorqueController::reset() {
  xi_.setZero();
  s_.setZero();
}

Vec6 ComputedTorqueController::compute(const TrackingError& e) {
  Vec6 a = Vec6::Zero();
  for (int i : e.dofs)
    a[i] = -e.Theta_e[i] - gains_.kd[i] * e.omega_e[i] - gains_.kp[i] * e.eta_e[i] -
           gains_.ki[i] * xi_[i];
  return e.force_for(a);
}

void ComputedTorqueController::applied(const TrackingError& e, const Vec6& tau, double dt) {
  (void)tau;
  for (int i : e.dofs) xi_[i] += dt * e.eta_e[i];
}

ControllerType computed_torque_controller_type() {
  const ComputedTorqueGains d;
  return {
      "computed-torque",
      "feedback linearisation in the controller's model plus PD (or PID)",
      {{"computed-torque",
        {{"kp", GainRule::kPositive, d.kp[0], "1/s^2", 0.05, 50, "", "proportional gain"},
         {"kd", GainRule::kPositive, d.kd[0], "1/s", 0.05, 50, "", "derivative gain"},
         {"ki", GainRule::kNonNegative, d.ki[0], "1/s^3", 0, 50, "", "integral gain (0: PD)"}}}},
      [](const GainValues& g) {
        ComputedTorqueGains c;
        c.kp = g.at("computed-torque", "kp");
        c.kd = g.at("computed-torque", "kd");
        c.ki = g.at("computed-torque", "ki");
        return std::make_unique<ComputedTorqueController>(c);
      },
      nullptr,
      "Computed torque",
      "uuvtrack"};
}

}  // namespace uuvtrack
