#pragma once
/// PID in the pose error with acceleration feedforward and back-calculation anti-windup, the
/// field's most common baseline (Fossen 2021, Handbook of Marine Craft Hydrodynamics and
/// Motion Control, 2nd ed., Sec. 15.3 "PID pole placement"; Astrom & Hagglund 2006, Advanced
/// PID Control, Sec. 3.5 "Integrator windup", back-calculation). Per DOF i of the set:
///   a_i = eta_d_ddot_i - kp_i eta_e_i - kd_i omega_e_i - I_i,    tau = M J(eta)^-1 a
///   I_i' = ki_i eta_e_i + kb_i (a_i - a_sat_i)
/// with a_sat = J M^-1 tau_applied the acceleration of the force actually applied (after the
/// actuator limits, given to applied()). The gains are accelerations per unit error: the
/// model enters only through M J^-1 (no Coriolis, damping or restoring compensation, which
/// is what computed-torque adds). docs/controllers.md.

#include "uuvtrack/control/controller.h"
#include "uuvtrack/control/controller_registry.h"

namespace uuvtrack {

/// PID gains, per DOF. Defaults: a triple pole at -1 rad/s, (s + 1)^3.
struct PidGains {
  Vec6 kp = Vec6::Constant(3.0);  ///< proportional, 1/s^2
  Vec6 ki = Vec6::Constant(1.0);  ///< integral, 1/s^3
  Vec6 kd = Vec6::Constant(3.0);  ///< derivative, 1/s
  Vec6 kb = Vec6::Constant(1.0);  ///< back-calculation anti-windup gain, 1/s (0: none)
};

/// The `pid` section, one row per gain of PidGains (controller_registry.h's GainField).
inline constexpr auto kPidGainFields = std::to_array<GainField<PidGains>>({
    {"kp", &PidGains::kp, GainRule::kPositive, "1/s^2", 0.05, 50, "", "proportional gain"},
    {"ki", &PidGains::ki, GainRule::kNonNegative, "1/s^3", 0, 50, "", "integral gain"},
    {"kd", &PidGains::kd, GainRule::kPositive, "1/s", 0.05, 50, "", "derivative gain"},
    {"kb", &PidGains::kb, GainRule::kNonNegative, "1/s", 0, 50, "",
     "back-calculation anti-windup gain (0: none)"},
});

class PidController final : public Controller {
 public:
  explicit PidController(const PidGains& gains) : gains_(gains) {}

  void reset() override;
  Vec6 compute(const TrackingError& error) override;
  void applied(const TrackingError& error, const Vec6& tau, double dt) override;

  /// The integral term I, m/s^2 and rad/s^2.
  const Vec6& integral() const { return integral_; }

 private:
  PidGains gains_;
  Vec6 integral_ = Vec6::Zero();
  Vec6 a_cmd_ = Vec6::Zero();  ///< the last compute()'s acceleration command
};

/// The registry entry "pid" (section pid {kp, ki, kd, kb}).
ControllerType pid_controller_type();

}  // namespace uuvtrack
