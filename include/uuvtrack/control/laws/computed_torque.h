#pragma once
/// Computed-torque control (feedback linearisation) with PD or PID, in the controller's own
/// nominal model (Fossen 2021, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd
/// ed., Sec. 16.1 "Feedback linearization", the MIMO acceleration-feedback form; Slotine & Li
/// 1991, Applied Nonlinear Control, Sec. 9.2). In the error system of Eq. 15 per DOF i:
///   a_i = -Theta_e_i - kd_i omega_e_i - kp_i eta_e_i - ki_i xi_i,   xi_i' = eta_e_i,
///   tau = M J(eta)^-1 a.
/// With an exact model and no disturbance the error obeys eta_e'' + kd eta_e' + kp eta_e = 0
/// (ki = 0): its poles are the roots of s^2 + kd s + kp. docs/controllers.md.

#include "uuvtrack/control/controller.h"
#include "uuvtrack/control/controller_registry.h"

namespace uuvtrack {

/// Computed-torque gains, per DOF. Defaults: PD with s^2 + 3 s + 3 (poles -1.5 +- 0.87 j,
/// the same kp and kd as the PID).
struct ComputedTorqueGains {
  Vec6 kp = Vec6::Constant(3.0);  ///< 1/s^2
  Vec6 kd = Vec6::Constant(3.0);  ///< 1/s
  Vec6 ki = Vec6::Zero();         ///< 1/s^3 (0: PD)
};

/// The `computed-torque` section, one row per gain of ComputedTorqueGains (controller_registry.h's
/// GainField).
inline constexpr auto kComputedTorqueGainFields = std::to_array<GainField<ComputedTorqueGains>>({
    {"kp", &ComputedTorqueGains::kp, GainRule::kPositive, "1/s^2", 0.05, 50, "",
     "proportional gain"},
    {"kd", &ComputedTorqueGains::kd, GainRule::kPositive, "1/s", 0.05, 50, "", "derivative gain"},
    {"ki", &ComputedTorqueGains::ki, GainRule::kNonNegative, "1/s^3", 0, 50, "",
     "integral gain (0: PD)"},
});

class ComputedTorqueController final : public Controller {
 public:
  explicit ComputedTorqueController(const ComputedTorqueGains& gains) : gains_(gains) {}

  void reset() override;
  Vec6 compute(const TrackingError& error) override;
  void applied(const TrackingError& error, const Vec6& tau, double dt) override;

 private:
  ComputedTorqueGains gains_;
  Vec6 xi_ = Vec6::Zero();  ///< integral of eta_e, m s and rad s
};

/// The registry entry "computed-torque" (section computed-torque {kp, kd, ki}).
ControllerType computed_torque_controller_type();

}  // namespace uuvtrack
