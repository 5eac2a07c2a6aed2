#pragma once
/// Super-twisting sliding mode control (Levant 1993, "Sliding order and sliding accuracy in
/// sliding mode control", Int. J. Control 58(6); gains after Moreno & Osorio 2012, "Strict
/// Lyapunov functions for the super-twisting algorithm", IEEE TAC 57(4)). A second-order
/// sliding mode whose control is continuous: the discontinuous sign acts on v's derivative.
/// In the error system of Eq. 15 per DOF i:
///   s_i = omega_e_i + c_i eta_e_i
///   a_i = -Theta_e_i - c_i omega_e_i - k1_i |s_i|^(1/2) sign(s_i) + v_i,   v_i' = -k2_i sign(s_i)
///   tau = M J(eta)^-1 a.
/// With an exact model s' = -k1 sig^(1/2)(s) + v + delta: for |delta'| <= L, k1 = 1.5 sqrt(L)
/// and k2 = 1.1 L, s and s' reach 0 in finite time, v -> -delta, and then eta_e decays as
/// exp(-c t). docs/controllers.md.

#include "uuvtrack/control/controller.h"
#include "uuvtrack/control/controller_registry.h"

namespace uuvtrack {

/// Super-twisting gains, per DOF. Defaults: k1 = 1.5 sqrt(L), k2 = 1.1 L for L = 1.8 m/s^3,
/// above condition 1's largest |delta'| (0.6 x 0.6 pi = 1.13 m/s^3).
struct SuperTwistingGains {
  Vec6 c = Vec6::Constant(1.0);   ///< surface gain, 1/s
  Vec6 k1 = Vec6::Constant(2.0);  ///< proportional-like gain, m^(1/2)/s^(3/2) (rad for angles)
  Vec6 k2 = Vec6::Constant(2.0);  ///< integral-like gain, m/s^3 and rad/s^3
};

/// The `super-twisting` section, one row per gain of SuperTwistingGains (controller_registry.h's
/// GainField).
inline constexpr auto kSuperTwistingGainFields = std::to_array<GainField<SuperTwistingGains>>({
    {"c", &SuperTwistingGains::c, GainRule::kPositive, "1/s", 0.05, 20, "", "surface gain"},
    {"k1", &SuperTwistingGains::k1, GainRule::kPositive, "m^(1/2)/s^(3/2) and rad^(1/2)/s^(3/2)",
     0.05, 50, "", "gain on sig^(1/2)(s)"},
    {"k2", &SuperTwistingGains::k2, GainRule::kPositive, "m/s^3 and rad/s^3", 0.01, 50, "",
     "gain on the integral of sign(s)"},
});

class SuperTwistingController final : public Controller {
 public:
  explicit SuperTwistingController(const SuperTwistingGains& gains) : gains_(gains) {}

  void reset() override;
  /// s() is the surface s.
  Vec6 compute(const TrackingError& error) override;
  void applied(const TrackingError& error, const Vec6& tau, double dt) override;

  /// The integral state v, m/s^2 and rad/s^2 (tends to -delta on the surface).
  const Vec6& v() const { return v_; }

 private:
  SuperTwistingGains gains_;
  Vec6 v_ = Vec6::Zero();
};

/// The registry entry "super-twisting" (section super-twisting {c, k1, k2}).
ControllerType super_twisting_controller_type();

}  // namespace uuvtrack
