#pragma once
/// The arithmetic of NTSMC's law (Eqs. 19, 22, 23) and of the FDO's update (Eqs. 17-18) on a
/// vector V of components: DoublePair (two DOFs of one run: ntsmc.cpp, fdo.cpp) or RunLanes
/// (one DOF of four runs: ntsmc_batch.cpp, fdo_batch.cpp). The operations are the same in the same order for
/// both, so each lane gives exactly the bits of the other (no fused multiply-add: the portable
/// build has none).
///
/// Every function is always inlined, for the reason vehicle_dynamics.h gives: ntsmc_batch.cpp calls
/// them from an AVX2 function and an SSE2 one, which pass vectors in different registers.

#include <cmath>

namespace uuvtrack {

/// sign(x) of types.h lane by lane: 1, 0 or -1 (0 for NaN).
template <typename V>
[[gnu::always_inline]] inline V sign_of(V x) {
  const V zero{}, one = zero + 1.0;
  return x > zero ? one : (x < zero ? -one : zero);
}

/// |x| lane by lane, the sign bit cleared (-0 gives +0, as std::abs does).
template <typename V>
[[gnu::always_inline]] inline V abs_of(V x) {
  using Bits = decltype(x < x);  // the vector of 64-bit integers of V's shape
  return reinterpret_cast<V>(reinterpret_cast<Bits>(x) & (Bits{} + 0x7fffffffffffffffLL));
}

/// sqrt lane by lane (correctly rounded, so any square-root instruction gives these bits).
template <typename V>
[[gnu::always_inline]] inline V sqrt_of(V x) {
  V r = x;
  for (int i = 0; i < static_cast<int>(sizeof(V) / sizeof(double)); ++i) r[i] = std::sqrt(x[i]);
  return r;
}

/// Eq. 19: s = eta_e + k sig^(q/p)(omega_e), with pow_r = |omega_e|^(q/p).
template <typename V>
[[gnu::always_inline]] inline V ntsmc_surface(V eta_e, V k, V omega_e, V pow_r) {
  return eta_e + k * sign_of(omega_e) * pow_r;
}

/// Eqs. 22-23: the commanded J M^-1 tau (m/s^2, rad/s^2), with sig^(2-r)(we) = we^2 / sig^r(we)
/// (0 where we = 0), pow_r = |we|^r, r = q/p, and pow_alpha = |s|^alpha.
template <typename V>
[[gnu::always_inline]] inline V ntsmc_acceleration(V omega_e, V pow_r, V q_over_p, V k, V z1,
                                                   V Theta_e, V kappa, V pow_alpha, V s) {
  const V abs_we = abs_of(omega_e), zero{};
  const V sig_2_minus_r = abs_we > zero ? omega_e * abs_we / pow_r : zero;
  const V equivalent = sig_2_minus_r / (q_over_p * k) + z1 + Theta_e;  // Eq. 22
  const V reaching = kappa * (pow_alpha * sign_of(s));                 // Eq. 23
  return -(equivalent + reaching);
}

/// The FDO's three estimates of some components.
template <typename V>
struct FdoEstimates {
  V z0, z1, z2;
};

/// One Euler step dt (s) of Eqs. 17-18 from z, with e0 = z0 - omega_e, c = cbrt(e0) (so that
/// sig^(2/3)(e0) = sign(e0) c^2), the gains beta1 L^(1/3), beta2 L^(1/2), beta3 L, and
/// input = J M^-1 tau + Theta_e.
template <typename V>
[[gnu::always_inline]] inline FdoEstimates<V> fdo_step(const FdoEstimates<V>& z, V e0, V c, V gain0,
                                                       V gain1, V gain2, V input, double dt) {
  const V xi0 = -gain0 * sign_of(e0) * c * c + z.z1;
  const V e1 = z.z1 - xi0;
  const V xi1 = -gain1 * sign_of(e1) * sqrt_of(abs_of(e1)) + z.z2;
  const V xi2 = -gain2 * sign_of(z.z2 - xi1);
  return {z.z0 + dt * (xi0 + input), z.z1 + dt * xi1, z.z2 + dt * xi2};
}

}  // namespace uuvtrack
