#include "uuvtrack/control/laws/ismc.h"

#include <cmath>

namespace uuvtrack {

void IsmcController::reset() {
  started_ = false;
  omega_e0_.setZero();
  integral_.setZero();
  s_.setZero();
}

Vec6 IsmcController::compute(const TrackingError& e) {
  if (!started_) {
    omega_e0_ = e.omega_e.cwiseProduct(e.dofs.mask());  // sigma(0) = 0
    started_ = true;
  }
  Vec6 a = Vec6::Zero();
  for (int i : e.dofs) {
    const double nominal = -e.Theta_e[i] - gains_.kd[i] * e.omega_e[i] - gains_.kp[i] * e.eta_e[i];
    const double sigma = e.omega_e[i] - omega_e0_[i] + integral_[i];
    s_[i] = sigma;
    const double switching = gains_.phi[i] > 0.0 ? std::tanh(sigma / gains_.phi[i]) : sign(sigma);
    a[i] = nominal - gains_.rho[i] * switching;
  }
  return e.force_for(a);
}

void IsmcController::applied(const TrackingError& e, const Vec6& tau, double dt) {
  (void)tau;
  for (int i : e.dofs)
    integral_[i] += dt * (gains_.kd[i] * e.omega_e[i] + gains_.kp[i] * e.eta_e[i]);
}

ControllerType ismc_controller_type() {
  return {"ismc",
          "integral sliding mode (Utkin & Shi 1996) on a computed-torque PD, as in "
          "auv_controllers",
          {gain_section("ismc", kIsmcGainFields)},
          [](const GainValues& g) {
            return std::make_unique<IsmcController>(gains_from(g, "ismc", kIsmcGainFields));
          },
          nullptr,
          "ISMC",
          "uuvtrack"};
}

}  // namespace uuvtrack
