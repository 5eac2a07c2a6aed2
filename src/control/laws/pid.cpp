#include "uuvtrack/control/laws/pid.h"

namespace uuvtrack {

void PidController::reset() {
  integral_.setZero();
  a_cmd_.setZero();
  s_.setZero();
}

Vec6 PidController::compute(const TrackingError& e) {
  Vec6 a = Vec6::Zero();
  for (int i : e.dofs)
    a[i] = e.reference.eta_d_ddot[i] - gains_.kp[i] * e.eta_e[i] - gains_.kd[i] * e.omega_e[i] -
           integral_[i];
  a_cmd_ = a;
  s_ = integral_;  // logged as s_*: the integral term
  return e.force_for(a);
}

void PidController::applied(const TrackingError& e, const Vec6& tau, double dt) {
  // Back-calculation: while a limit cuts the command, the integral is bled towards the value
  // that makes the command feasible, at rate kb (Astrom & Hagglund 2006, Sec. 3.5).
  const Vec6 a_sat = e.acceleration_of(tau);
  for (int i : e.dofs)
    integral_[i] += dt * (gains_.ki[i] * e.eta_e[i] + gains_.kb[i] * (a_cmd_[i] - a_sat[i]));
}

ControllerType pid_controller_type() {
  return {"pid",
          "PID in the pose error with acceleration feedforward and back-calculation "
          "anti-windup",
          {gain_section("pid", kPidGainFields)},
          [](const GainValues& g) {
            return std::make_unique<PidController>(gains_from(g, "pid", kPidGainFields));
          },
          nullptr,
          "PID",
          "uuvtrack"};
}

}  // namespace uuvtrack
