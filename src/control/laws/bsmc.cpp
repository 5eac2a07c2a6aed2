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
  return {"bsmc",
          "backstepping sliding mode, the paper's second baseline (docs/model.md, section 5)",
          {gain_section("bsmc", kBsmcGainFields)},
          [](const GainValues& g) {
            return std::make_unique<BsmcController>(gains_from(g, "bsmc", kBsmcGainFields));
          },
          nullptr,
          "BSMC",
          "uuvtrack"};
}

}  // namespace uuvtrack
