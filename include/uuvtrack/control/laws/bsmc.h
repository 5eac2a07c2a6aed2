#pragma once
/// Backstepping sliding mode control, the paper's second baseline (spec section 5):
///   z1 = eta_e,  z2 = omega_e + c1 z1,
///   J(eta) M^-1 tau = -Theta_e - c1 omega_e - z1 - c2 z2 - eps sign(z2)
/// (sign replaced by sat(z2 / phi) when a boundary layer phi > 0 is set).
/// With V = (z1'z1 + z2'z2)/2, V_dot = -c1|z1|^2 - c2|z2|^2 - eps|z2|_1 + z2' delta.

#include "uuvtrack/control/controller.h"
#include "uuvtrack/control/controller_registry.h"

namespace uuvtrack {

/// BSMC gains, per DOF.
struct BsmcGains {
  Vec6 c1 = Vec6::Constant(1.0);   ///< position error gain, 1/s
  Vec6 c2 = Vec6::Constant(2.0);   ///< velocity error gain, 1/s
  Vec6 eps = Vec6::Constant(1.0);  ///< switching gain, m/s^2 and rad/s^2
  Vec6 phi = Vec6::Zero();         ///< boundary layer, m/s and rad/s; 0 means pure sign
};

/// The `bsmc` section, one row per gain of BsmcGains (controller_registry.h's GainField).
inline constexpr auto kBsmcGainFields = std::to_array<GainField<BsmcGains>>({
    {"c1", &BsmcGains::c1, GainRule::kPositive, "1/s", 0.05, 20, "", "position error gain"},
    {"c2", &BsmcGains::c2, GainRule::kPositive, "1/s", 0.05, 50, "", "velocity error gain"},
    {"eps", &BsmcGains::eps, GainRule::kNonNegative, "m/s^2 and rad/s^2", 0, 20, "",
     "switching gain"},
    {"phi", &BsmcGains::phi, GainRule::kNonNegative, "m/s and rad/s", 0, 1,
     "a boundary layer >= 0 (0: pure sign)", "boundary layer (0: pure sign)"},
});

class BsmcController final : public Controller {
 public:
  explicit BsmcController(const BsmcGains& gains) : gains_(gains) {}

  void reset() override { s_.setZero(); }
  Vec6 compute(const TrackingError& error) override;

 private:
  BsmcGains gains_;
};

/// The registry entry "bsmc" (section bsmc {c1, c2, eps, phi}).
ControllerType bsmc_controller_type();

}  // namespace uuvtrack
