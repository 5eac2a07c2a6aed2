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
  const SuperTwistingGains d;
  return {"super-twisting",
          "super-twisting second-order sliding mode (Levant 1993): a continuous control",
          {{"super-twisting",
            {{"c", GainRule::kPositive, d.c[0], "1/s", 0.05, 20, "", "surface gain"},
             {"k1", GainRule::kPositive, d.k1[0], "m^(1/2)/s^(3/2) and rad^(1/2)/s^(3/2)", 0.05, 50,
              "", "gain on sig^(1/2)(s)"},
             {"k2", GainRule::kPositive, d.k2[0], "m/s^3 and rad/s^3", 0.01, 50, "",
              "gain on the integral of sign(s)"}}}},
          [](const GainValues& g) {
            SuperTwistingGains c;
            c.c = g.at("super-twisting", "c");
            c.k1 = g.at("super-twisting", "k1");
            c.k2 = g.at("super-twisting", "k2");
            return std::make_unique<SuperTwistingController>(c);
          },
          nullptr,
          "Super-twisting",
          "uuvtrack"};
}

}  // namespace uuvtrack
