#include "uuvtrack/control/laws/bsmc.h"

#include <algorithm>

namespace uuvtrack {

Vec6 BsmcController::compute(const TrackingError& e) {
  Vec6 a = Vec6::Zero();  // the commanded J M^-1 tau
  for (int i : e.dofs) {
    const double z1 = e.eta_e[i];
    const double z2 = e.omega_e[i] + gains_.c1[i] * z1;
    s_[i] = z2;
    const double switching =
        gains_.phi[i] > 0.0 ? std::clamp(z2 / gains_.phi[i], -1.0, 1.0) : sign(z2);
    a[i] = -e.Theta_e[i] - gains_.c1[i] * e.omega_e[i] - z1 - gains_.c2[i] * z2 -
           gains_.eps[i] * switching;
  }
  return e.force_for(a);
}

}  // namespace uuvtrack

namespace uuvtrack {

ControllerType bsmc_controller_type() {
  const BsmcGains d;
  return {"bsmc",
          "backstepping sliding mode, the paper's second baseline (docs/model.md, section 5)",
          {{"bsmc",
            {{"c1", GainRule::kPositive, d.c1[0], "1/s", 0.05, 20, "", "position error gain"},
             {"c2", GainRule::kPositive, d.c2[0], "1/s", 0.05, 50, "", "velocity error gain"},
             {"eps", GainRule::kNonNegative, d.eps[0], "m/s^2 and rad/s^2", 0, 20, "",
              "switching gain"},
             {"phi", GainRule::kNonNegative, d.phi[0], "m/s and rad/s", 0, 1,
              "a boundary layer >= 0 (0: pure sign)", "boundary layer (0: pure sign)"}}}},
          [](const GainValues& g) {
            BsmcGains b;
            b.c1 = g.at("bsmc", "c1");
            b.c2 = g.at("bsmc", "c2");
            b.eps = g.at("bsmc", "eps");
            b.phi = g.at("bsmc", "phi");
            return std::make_unique<BsmcController>(b);
          },
          nullptr,
          "BSMC",
          "uuvtrack"};
}

}  // namespace uuvtrack
