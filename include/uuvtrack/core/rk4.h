#pragma once
/// The classical fourth-order Runge-Kutta step for fixed-size states.

namespace uuvtrack {

/// x(t + h) from x(t) for x_dot = f(t, x); f is called at t, t + h/2 (twice) and t + h.
template <typename State, typename F>
State rk4_step(const F& f, double t, const State& x, double h) {
  const State k1 = f(t, x);
  const State k2 = f(t + 0.5 * h, (x + 0.5 * h * k1).eval());
  const State k3 = f(t + 0.5 * h, (x + 0.5 * h * k2).eval());
  const State k4 = f(t + h, (x + h * k3).eval());
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// The same step for x_dot = f(x, u) where the time-varying input u is given at the start,
/// the middle and the end of the step (so each is evaluated once, not at every stage).
template <typename State, typename Input, typename F>
State rk4_step_with_input(const F& f, const State& x, double h, const Input& u_start,
                          const Input& u_mid, const Input& u_end) {
  const State k1 = f(x, u_start);
  const State k2 = f((x + 0.5 * h * k1).eval(), u_mid);
  const State k3 = f((x + 0.5 * h * k2).eval(), u_mid);
  const State k4 = f((x + h * k3).eval(), u_end);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace uuvtrack
