#pragma once
/// A saturated first-order actuator: the state a (a fin's deflection in rad, a propeller's
/// speed in rpm) follows its command c with time constant T, both held within [-a_max, a_max]:
///     da/dt = (sat(c) - sat(a)) / T,     sat(x) = min(max(x, -a_max), a_max).
/// With c held constant over a step h the exact solution is
///     a(t + h) = sat(c) + (a(t) - sat(c)) exp(-h / T),
/// so a state that starts within the limits stays there, under the exact step and under any
/// consistent integrator of the rate.
///
/// PythonVehicleSimulator (remus100.py, dynamics()) saturates the state but not the command:
/// da/dt = (c - sat(a)) / T, integrated by forward Euler from sat(a). Inside the limits the two
/// agree; with a command beyond a limit PVS's state overshoots the limit by h (c - a_max) / T
/// within each step and is clamped again at the next, whereas here the rate is zero at the
/// limit. The clamped command keeps the state bounded under RK4 or any continuous integrator,
/// where PVS's form would let it run away.

namespace uuvtrack {

class FirstOrderActuator {
 public:
  /// @param max_magnitude a_max (> 0, in the state's unit)
  /// @param time_constant T (s, > 0)
  /// Throws std::invalid_argument naming `what` and the bad value otherwise.
  FirstOrderActuator(const char* what, double max_magnitude, double time_constant);

  /// x clamped into [-a_max, a_max].
  double saturate(double x) const;
  /// da/dt at state a under command c, state unit per s.
  double rate(double state, double command) const;
  /// The exact state after h (s, >= 0) with the command held constant.
  double step_exact(double state, double command, double h) const;

  double max_magnitude() const { return max_magnitude_; }
  double time_constant() const { return time_constant_; }

 private:
  double max_magnitude_;
  double time_constant_;
};

}  // namespace uuvtrack
