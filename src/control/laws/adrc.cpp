#include "uuvtrack/control/laws/adrc.h"

namespace uuvtrack {

void AdrcController::reset() {
  started_ = false;
  z1_.setZero();
  z2_.setZero();
  z3_.setZero();
  s_.setZero();
}

Vec6 AdrcController::compute(const TrackingError& e) {
  if (!started_) {
    // The ESO starts on the measured error and knows nothing of the disturbance.
    z1_ = e.eta_e.cwiseProduct(e.dofs.mask());
    z2_ = e.omega_e.cwiseProduct(e.dofs.mask());
    z3_.setZero();
    started_ = true;
  }
  Vec6 a = Vec6::Zero();
  for (int i : e.dofs)
    a[i] = -e.Theta_e[i] - z3_[i] - gains_.kp[i] * z1_[i] - gains_.kd[i] * z2_[i];
  return e.force_for(a);
}

void AdrcController::applied(const TrackingError& e, const Vec6& tau, double dt) {
  const Vec6 b = e.acceleration_of(tau) + e.Theta_e;
  for (int i : e.dofs) {
    const double wo = gains_.wo[i];
    const double innovation = e.eta_e[i] - z1_[i];
    const double z1 = z1_[i], z2 = z2_[i], z3 = z3_[i];
    z1_[i] = z1 + dt * (z2 + 3.0 * wo * innovation);
    z2_[i] = z2 + dt * (z3 + b[i] + 3.0 * wo * wo * innovation);
    z3_[i] = z3 + dt * (wo * wo * wo * innovation);
  }
}

ControllerType adrc_controller_type() {
  return {"adrc",
          "active disturbance rejection: a linear extended state observer with a PD (Han "
          "2009, Gao 2003)",
          {gain_section("adrc", kAdrcGainFields)},
          [](const GainValues& g) {
            return std::make_unique<AdrcController>(gains_from(g, "adrc", kAdrcGainFields));
          },
          nullptr,
          "ADRC",
          "uuvtrack"};
}

}  // namespace uuvtrack
