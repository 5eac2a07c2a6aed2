#pragma once
/// Finite-time disturbance observer, FDO (Eqs. 17-18): Levant's second-order robust exact
/// differentiator run on the velocity error. z0 estimates omega_e, z1 estimates delta,
/// z2 estimates delta_dot. Discretised with explicit Euler at the control period.

#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// FDO gains, per DOF (Eq. 18). The paper: beta1 = 2.2, beta2 = 2.6, beta3 = 0.8, L = 30.
struct FdoGains {
  Vec6 beta1 = Vec6::Constant(2.2);
  Vec6 beta2 = Vec6::Constant(2.6);
  Vec6 beta3 = Vec6::Constant(0.8);
  Vec6 L = Vec6::Constant(30.0);  ///< bound on |delta_ddot|-like excitation, 1/s^3 scale
};

/// The `fdo` section, one row per gain of FdoGains (controller_registry.h's GainField); the
/// Python FiniteTimeDisturbanceObserver takes these keywords too.
inline constexpr auto kFdoGainFields = std::to_array<GainField<FdoGains>>({
    {"beta1", &FdoGains::beta1, GainRule::kPositive, "1", 0.1, 10, "", "Eq. 18, z0 channel"},
    {"beta2", &FdoGains::beta2, GainRule::kPositive, "1", 0.1, 10, "", "Eq. 18, z1 channel"},
    {"beta3", &FdoGains::beta3, GainRule::kPositive, "1", 0.05, 10, "", "Eq. 18, z2 channel"},
    {"L", &FdoGains::L, GainRule::kPositive, "m/s^4 and rad/s^4", 1, 1000, "",
     "Lipschitz bound of Eq. 18 (on the second derivative of delta)"},
});

class FiniteTimeDisturbanceObserver {
 public:
  explicit FiniteTimeDisturbanceObserver(const FdoGains& gains);

  /// Starts knowing the measured velocity error and nothing of the disturbance:
  /// z0 = omega_e, z1 = z2 = 0. Observes the DOFs of `dofs` only (the others stay 0).
  void reset(const Vec6& omega_e, DofSet dofs = DofSet::all());

  /// One Euler step of Eq. 17 over dt (s). `input` is J(eta) M^-1 tau + Theta_e with tau the
  /// force actually applied (after any limit), so that saturation is not read as disturbance.
  void update(const Vec6& omega_e, const Vec6& input, double dt);

  const Vec6& z0() const { return z0_; }
  const Vec6& z1() const { return z1_; }  ///< estimate of delta, m/s^2 and rad/s^2
  const Vec6& z2() const { return z2_; }
  const FdoGains& gains() const { return gains_; }

  /// The update for several observers at once, each given its own update's bits
  /// (src/control/laws/fdo_batch.h: the library's, for NTSMC's batch).
  struct Batch;

 private:
  FdoGains gains_;
  Vec6 gain0_, gain1_, gain2_;  ///< beta1 L^(1/3), beta2 L^(1/2), beta3 L
  Vec6 z0_ = Vec6::Zero(), z1_ = Vec6::Zero(), z2_ = Vec6::Zero();
  DofSet dofs_ = DofSet::all();
  Vec6 dof_mask_ = Vec6::Ones();  ///< dofs_.mask(), kept for the update
};

/// The registry's `fdo` section {beta1, beta2, beta3, L}, and its gains from gain values.
GainSectionSpec fdo_gain_section();
FdoGains fdo_gains(const GainValues& g);

}  // namespace uuvtrack
