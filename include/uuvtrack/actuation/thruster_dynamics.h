#pragma once
/// The thrusters' own dynamics: each force follows its command through a first-order lag
/// (time constant T), a rate limit and the force limits, stepped over the plant step h.
///
/// Per thruster and step, with the command f_cmd held over the step (Fossen 2021, ch. 11.1;
/// the lag discretised exactly, so the step response is f_cmd (1 - exp(-t/T)) at every step):
///     target = clamp(f_cmd, f_min, f_max)
///     f_lag  = f + (1 - exp(-h/T)) (target - f)       (f_lag = target without a lag)
///     f      = f + clamp(f_lag - f, -R h, R h)        (no clamp without a rate limit R)
/// so f stays in [f_min, f_max] once it starts there. Nothing allocates after construction.

#include <vector>

#include "uuvtrack/actuation/thrusters.h"

namespace uuvtrack {

class ThrusterDynamics {
 public:
  /// Forces start at zero (clamped into the limits if zero is outside them).
  explicit ThrusterDynamics(const std::vector<Thruster>& thrusters);

  /// Sets every force to `f` (N), clamped into the limits.
  void reset(const ThrustVector& f);
  /// Advances the forces by `h` (s, > 0) towards `f_cmd` (N, one per thruster) and returns
  /// them.
  const ThrustVector& step(const ThrustVector& f_cmd, double h);
  /// The current forces, N.
  const ThrustVector& force() const { return f_; }
  int size() const { return static_cast<int>(f_.size()); }

 private:
  ThrustVector f_, f_min_, f_max_;
  ThrustVector time_constant_;  // s; 0: no lag
  ThrustVector rate_limit_;     // N/s; +inf: none
  ThrustVector lag_gain_;       // 1 - exp(-h/T) for h = last_h_
  double last_h_ = -1.0;
};

}  // namespace uuvtrack
