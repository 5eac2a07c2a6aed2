#pragma once
/// Integral sliding mode control (Utkin & Shi 1996, "Integral sliding mode in systems
/// operating under uncertainty conditions", Proc. 35th IEEE CDC), the structure of the
/// ROS 2 auv_controllers package's IntegralSlidingModeController (Robotic Decision Making Lab,
/// velocity_controllers/src/integral_sliding_mode_controller.cpp: a computed-torque nominal
/// control tau0 plus rho tanh(s / lambda) on an integral surface that is zero at the start),
/// here for pose tracking (second order) in the error system of Eq. 15. Per DOF i:
///   nominal:   a0_i = -Theta_e_i - kd_i omega_e_i - kp_i eta_e_i
///   surface:   sigma_i = omega_e_i - omega_e_i(0) + int_0^t (kd_i omega_e_i + kp_i eta_e_i) dt
///   switching: a1_i = -rho_i tanh(sigma_i / phi_i)    (-rho_i sign(sigma_i) when phi_i = 0)
///   tau = M J(eta)^-1 (a0 + a1).
/// sigma(0) = 0 and sigma' = a1 + delta (exact model), so with rho > |delta| sigma stays at 0
/// from the first instant: no reaching phase, and on sigma = 0 the error follows the nominal
/// PD. auv_controllers controls velocity (first order, surface e + kp int e); its error sign is
/// reference minus state, ours state minus reference. docs/controllers.md.

#include "uuvtrack/control/controller.h"
#include "uuvtrack/control/controller_registry.h"

namespace uuvtrack {

/// ISMC gains, per DOF.
struct IsmcGains {
  Vec6 kp = Vec6::Constant(3.0);    ///< nominal proportional gain, 1/s^2
  Vec6 kd = Vec6::Constant(3.0);    ///< nominal derivative gain, 1/s
  Vec6 rho = Vec6::Constant(1.0);   ///< switching gain, m/s^2 and rad/s^2 (> |delta|)
  Vec6 phi = Vec6::Constant(0.05);  ///< tanh boundary layer, m/s and rad/s (0: pure sign)
};

/// The `ismc` section, one row per gain of IsmcGains (controller_registry.h's GainField).
inline constexpr auto kIsmcGainFields = std::to_array<GainField<IsmcGains>>({
    {"kp", &IsmcGains::kp, GainRule::kPositive, "1/s^2", 0.05, 50, "", "nominal proportional gain"},
    {"kd", &IsmcGains::kd, GainRule::kPositive, "1/s", 0.05, 50, "", "nominal derivative gain"},
    {"rho", &IsmcGains::rho, GainRule::kNonNegative, "m/s^2 and rad/s^2", 0, 20, "",
     "switching gain"},
    {"phi", &IsmcGains::phi, GainRule::kNonNegative, "m/s and rad/s", 0, 1,
     "a boundary layer >= 0 (0: pure sign)", "tanh boundary layer (0: pure sign)"},
});

class IsmcController final : public Controller {
 public:
  explicit IsmcController(const IsmcGains& gains) : gains_(gains) {}

  void reset() override;
  /// s() is sigma.
  Vec6 compute(const TrackingError& error) override;
  void applied(const TrackingError& error, const Vec6& tau, double dt) override;

 private:
  IsmcGains gains_;
  bool started_ = false;
  Vec6 omega_e0_ = Vec6::Zero();  ///< omega_e at the first compute()
  Vec6 integral_ = Vec6::Zero();  ///< int (kd omega_e + kp eta_e) dt
};

/// The registry entry "ismc" (section ismc {kp, kd, rho, phi}).
ControllerType ismc_controller_type();

}  // namespace uuvtrack
