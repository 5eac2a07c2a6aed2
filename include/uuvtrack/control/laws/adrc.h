#pragma once
/// Active disturbance rejection control, linear form (Han 2009, "From PID to active
/// disturbance rejection control", IEEE Trans. Ind. Electron. 56(3); Gao 2003, "Scaling and
/// bandwidth-parameterization based controller tuning", Proc. ACC): an extended state
/// observer (ESO) estimates the pose error, its rate and the total disturbance, and a PD on
/// the estimates cancels the estimate. The known part of the error dynamics (Theta_e and
/// J M^-1 tau in the controller's model) is fed to the ESO ("model-assisted" ESO), so that the
/// extended state estimates delta plus the model error. Per DOF i, with y = eta_e_i and
/// b = J M^-1 tau_applied + Theta_e:
///   z1' = z2 + l1 (y - z1),  z2' = z3 + b_i + l2 (y - z1),  z3' = l3 (y - z1),
///   l1 = 3 wo, l2 = 3 wo^2, l3 = wo^3  (all observer poles at -wo),
///   a_i = -Theta_e_i - z3 - kp_i z1 - kd_i z2,   tau = M J(eta)^-1 a.
/// Explicit Euler at the control period: keep wo times the period well below 1.
/// docs/controllers.md.

#include "uuvtrack/control/controller.h"
#include "uuvtrack/control/controller_registry.h"

namespace uuvtrack {

/// ADRC gains, per DOF.
struct AdrcGains {
  Vec6 kp = Vec6::Constant(3.0);   ///< 1/s^2
  Vec6 kd = Vec6::Constant(3.0);   ///< 1/s
  Vec6 wo = Vec6::Constant(10.0);  ///< observer bandwidth, rad/s
};

/// The `adrc` section, one row per gain of AdrcGains (controller_registry.h's GainField).
inline constexpr auto kAdrcGainFields = std::to_array<GainField<AdrcGains>>({
    {"kp", &AdrcGains::kp, GainRule::kPositive, "1/s^2", 0.05, 50, "", "proportional gain"},
    {"kd", &AdrcGains::kd, GainRule::kPositive, "1/s", 0.05, 50, "", "derivative gain"},
    {"wo", &AdrcGains::wo, GainRule::kPositive, "rad/s", 1, 100, "",
     "observer bandwidth (poles at -wo)"},
});

class AdrcController final : public Controller {
 public:
  explicit AdrcController(const AdrcGains& gains) : gains_(gains) {}

  void reset() override;
  Vec6 compute(const TrackingError& error) override;
  void applied(const TrackingError& error, const Vec6& tau, double dt) override;
  /// z3, the estimate of delta (plus the model error), m/s^2 and rad/s^2.
  const Vec6* disturbance_estimate() const override { return &z3_; }

  const Vec6& z1() const { return z1_; }  ///< estimate of eta_e
  const Vec6& z2() const { return z2_; }  ///< estimate of omega_e

 private:
  AdrcGains gains_;
  bool started_ = false;
  Vec6 z1_ = Vec6::Zero(), z2_ = Vec6::Zero(), z3_ = Vec6::Zero();
};

/// The registry entry "adrc" (section adrc {kp, kd, wo}).
ControllerType adrc_controller_type();

}  // namespace uuvtrack
