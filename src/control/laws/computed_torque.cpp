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
  return {"computed-torque",
          "feedback linearisation in the controller's model plus PD (or PID)",
          {gain_section("computed-torque", kComputedTorqueGainFields)},
          [](const GainValues& g) {
            return std::make_unique<ComputedTorqueController>(
                gains_from(g, "computed-torque", kComputedTorqueGainFields));
          },
          nullptr,
          "Computed torque",
          "uuvtrack"};
}

}  // namespace uuvtrack
