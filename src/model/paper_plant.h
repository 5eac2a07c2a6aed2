#pragma once
/// The plant of the paper's vehicle (diagonal M and D_L, roll held, DOFs x y z theta psi) as
/// straight-line code over a number type T: `double` for one run (VehicleModel's hot path), or a
/// vector of doubles holding one run per lane (plant_lanes.h), several runs per operation. Every
/// operation is the same in both, in the same order, so each lane gives exactly the bits of the
/// double code (no fused multiply-add: the portable build has none).
///
/// Every function here is always inlined: plant_lanes.cpp calls them from an AVX2 function and
/// an SSE2 one, which pass four-double vectors in different registers, so a shared out-of-line
/// copy would read its arguments wrongly in one of them (a sanitized build inlines less).
///
/// Symbols as Fossen's and the paper's: nu = [u v w p q r], the attitude as the sines and
/// cosines of theta and psi (phi = 0).

#include <cmath>

#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack {

/// The vehicle's constants that the straight line reads, one value per lane.
template <typename T>
struct PaperPlantCoefficients {
  T m[6];       ///< M's diagonal, kg and kg m^2
  T m_inv[6];   ///< 1 / m on the DOF set, 0 outside it
  T d_lin[6];   ///< D_L's diagonal, N s/m and N m s/rad
  T d_quad[6];  ///< the quadratic damping's diagonal, N s^2/m^2 and N m s^2/rad^2
  T net;        ///< W - B, N (positive when heavy)
  T gm[3];      ///< W r_G - B r_B, N m: the restoring moments' arms
};

/// sin and cos of pitch and yaw.
template <typename T>
struct PitchYaw {
  T st, ct, sp, cp;
};

/// Pitch's and yaw's sines and cosines.
inline PitchYaw<double> pitch_yaw(const Attitude& a) { return {a.st, a.ct, a.sp, a.cp}; }

/// |x|: std::abs for a double, the sign bits cleared for a vector of doubles (so that -0 gives
/// +0 in every lane, as std::abs does).
inline double magnitude(double x) { return std::abs(x); }
template <typename V>
[[gnu::always_inline]] inline V magnitude(V x) {
  using Bits = decltype(x < x);  // the vector of 64-bit integers of V's shape
  return reinterpret_cast<V>(reinterpret_cast<Bits>(x) & (Bits{} + 0x7fffffffffffffffLL));
}

/// sin and cos of a + d from those of a, for |d| <= 0.01: the series below are exact to double
/// precision there (the first omitted terms are below 3e-21).
template <typename T>
[[gnu::always_inline]] inline void rotate_small(T s, T c, T d, T& s_out, T& c_out) {
  const T d2 = d * d;
  const T cos_d = 1.0 - d2 * (1.0 / 2) * (1.0 - d2 * (1.0 / 12) * (1.0 - d2 * (1.0 / 30)));
  const T sin_d = d * (1.0 - d2 * (1.0 / 6) * (1.0 - d2 * (1.0 / 20) * (1.0 - d2 * (1.0 / 42))));
  s_out = s * cos_d + c * sin_d;
  c_out = c * cos_d - s * sin_d;
}

/// C(nu) nu + D(nu) nu (f) and g(eta) (g), in the operations and order of VehicleModel's
/// general coriolis_damping and restoring with phi = 0 (the same bits).
template <typename T>
[[gnu::always_inline]] inline void paper_forces(const PaperPlantCoefficients<T>& c,
                                                const PitchYaw<T>& a, const T* nu, T (&f)[6],
                                                T (&g)[6]) {
  const T u = nu[0], v = nu[1], w = nu[2], p = nu[3], q = nu[4], r = nu[5];
  T m[6];  // M nu
  for (int i = 0; i < 6; ++i) m[i] = c.m[i] * nu[i];
  f[0] = q * m[2] - r * m[1];  // C(nu) nu
  f[1] = r * m[0] - p * m[2];
  f[2] = p * m[1] - q * m[0];
  f[3] = (v * m[2] - w * m[1]) + (q * m[5] - r * m[4]);
  f[4] = (w * m[0] - u * m[2]) + (r * m[3] - p * m[5]);
  f[5] = (u * m[1] - v * m[0]) + (p * m[4] - q * m[3]);
  for (int i = 0; i < 6; ++i)  // + D(nu) nu
    f[i] += (c.d_lin[i] + c.d_quad[i] * magnitude(nu[i])) * nu[i];
  g[0] = c.net * a.st;
  g[1] = T{};
  g[2] = -c.net * a.ct;
  g[3] = -c.gm[1] * a.ct;
  g[4] = c.gm[2] * a.st + c.gm[0] * a.ct;
  g[5] = -c.gm[1] * a.st;
}

/// J(eta) v (roll held), as VehicleModel::J_times does it (the same bits).
template <typename T>
[[gnu::always_inline]] inline void paper_J_times(const PitchYaw<T>& a, const T* v, T (&out)[6]) {
  const T st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  out[0] = cp * ct * v[0] - sp * v[1] + cp * st * v[2];
  out[1] = sp * ct * v[0] + cp * v[1] + sp * st * v[2];
  out[2] = -st * v[0] + ct * v[2];
  out[3] = T{};
  out[4] = v[4];
  out[5] = v[5] / ct;
}

/// J(eta)^-1 v (roll held), as VehicleModel::J_inv_times does it (the same bits).
template <typename T>
[[gnu::always_inline]] inline void paper_J_inv_times(const PitchYaw<T>& a, const T* v,
                                                     T (&out)[6]) {
  const T st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  out[0] = cp * ct * v[0] + sp * ct * v[1] - st * v[2];
  out[1] = -sp * v[0] + cp * v[1];
  out[2] = cp * st * v[0] + sp * st * v[1] + ct * v[2];
  out[3] = T{};
  out[4] = v[4];
  out[5] = v[5] * ct;
}

/// Theta(eta, nu) = J(eta) M^-1 (-(C nu + D nu) - g) + J_dot(eta, J nu) nu, in the operations
/// and order of VehicleModel's general composition (J_times, coriolis_damping, restoring,
/// M_inv_times, J_dot_times) with phi = 0: the same bits.
template <typename T>
[[gnu::always_inline]] inline void paper_theta(const PaperPlantCoefficients<T>& c,
                                               const PitchYaw<T>& a, const T* nu, T (&theta)[6]) {
  const T st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  const T u = nu[0], v = nu[1], w = nu[2], q = nu[4], r = nu[5];
  T f[6], g[6];
  paper_forces(c, a, nu, f, g);
  T acc[6];  // -M^-1 (C nu + D nu + g)
  for (int i = 0; i < 6; ++i) acc[i] = -(c.m_inv[i] * (f[i] + g[i]));
  // J(eta) acc
  const T j0 = cp * ct * acc[0] - sp * acc[1] + cp * st * acc[2];
  const T j1 = sp * ct * acc[0] + cp * acc[1] + sp * st * acc[2];
  const T j2 = -st * acc[0] + ct * acc[2];
  const T j5 = acc[5] / ct;
  // J_dot(eta, J nu) nu: the pitch and yaw rates of J nu
  const T td = q, pd = r / ct;
  theta[0] = j0 + ((-cp * st * td - sp * ct * pd) * u - cp * pd * v +
                   (cp * ct * td - sp * st * pd) * w);
  theta[1] =
      j1 + ((-sp * st * td + cp * ct * pd) * u - sp * pd * v + (sp * ct * td + cp * st * pd) * w);
  theta[2] = j2 + (-ct * td * u - st * td * w);
  theta[3] = T{} + 0.0 + 0.0;
  theta[4] = acc[4] + 0.0;
  theta[5] = j5 + st / (ct * ct) * td * r;
}

/// [J(eta) nu; M^-1 (tau - (C nu + D nu) - g) + J^-1 delta] into x_dot (12 values), each
/// operation as VehicleModel's J_times and nu_dot do it (the same bits).
template <typename T>
[[gnu::always_inline]] inline void paper_state_derivative(const PaperPlantCoefficients<T>& c,
                                                          const PitchYaw<T>& a, const T* nu,
                                                          const T* tau, const T* delta, T* x_dot) {
  const T st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  const T u = nu[0], v = nu[1], w = nu[2], q = nu[4], r = nu[5];
  x_dot[0] = cp * ct * u - sp * v + cp * st * w;
  x_dot[1] = sp * ct * u + cp * v + sp * st * w;
  x_dot[2] = -st * u + ct * w;
  x_dot[3] = T{};
  x_dot[4] = q;
  x_dot[5] = r / ct;
  T f[6], g[6];
  paper_forces(c, a, nu, f, g);
  const T j_inv_delta[6] = {cp * ct * delta[0] + sp * ct * delta[1] - st * delta[2],
                            -sp * delta[0] + cp * delta[1],
                            cp * st * delta[0] + sp * st * delta[1] + ct * delta[2],
                            T{},
                            delta[4],
                            delta[5] * ct};
  for (int i = 0; i < 6; ++i) x_dot[6 + i] = c.m_inv[i] * ((tau[i] - f[i]) - g[i]) + j_inv_delta[i];
}

}  // namespace uuvtrack
