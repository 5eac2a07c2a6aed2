#include "uuvtrack/control/laws/super_twisting.h"

#include <cmath>

namespace uuvtrack {

void SuperTwistingController::reset() {
  v_.setZero();
  s_.setZero();
}

Vec6 SuperTwistingController::compute(const TrackingError& e) {
  Vec6 a = Vec6::Zero();
  for (int i : e.dofs) {
    const double s = e.omega_e[i] + gains_.c[i] * e.eta_e[i];
    s_[i] = s;
    a[i] = -e.Theta_e[i] - gains_.c[i] * e.omega_e[i] -
           gains_.k1[i] * sign(s) * std::sqrt(std::abs(s)) + v_[i];
  }
  return e.force_for(a);
}

void SuperTwistingController::applied(const TrackingError& e, const Vec6& tau, double dt) {
  (void)tau;
  for (int i : e.dofs) v_[i] -= dt * gains_.k2[i] * sign(s_[i]);  // s_ of this instant
}

ControllerType super_twisting_controller_type() {
  return {"super-twisting",
          "super-twisting second-order sliding mode (Levant 1993): a continuous control",
          {gain_section("super-twisting", kSuperTwistingGainFields)},
          [](const GainValues& g) {
            return std::make_unique<SuperTwistingController>(
                gains_from(g, "super-twisting", kSuperTwistingGainFields));
          },
          nullptr,
          "Super-twisting",
          "uuvtrack"};
}

}  // namespace uuvtrack
