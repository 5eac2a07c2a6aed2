#pragma once
/// Fossen's model of vehicle_model.h written once over its number type T, as Pinocchio writes
/// ModelTpl<Scalar>: `double` is one run (VehicleModel's own hot path), a vector of doubles
/// (RunLanes, plant_lanes.h) holds one run per lane and steps several runs with each operation.
/// Every vehicle the loader gives is covered: full M and M^-1, C(nu) nu from Fossen's m2c, D_L +
/// D_NL, g(eta), roll held or not, any supported DOF set. What branches are taken depends only
/// on the vehicle's VehicleShape, which all lanes share; the values come from VehicleConstants,
/// one per lane. Every operation is the same in both instances, in the same order, so a lane
/// gives exactly the bits of the double instance for its run (no fused multiply-add: the
/// portable build has none).
///
/// Every function here is always inlined: the lanes call them from an AVX2 function and an SSE2
/// one, which pass four-double vectors in different registers, so a shared out-of-line copy
/// would read its arguments wrongly in one of them.
///
/// Symbols as Fossen's: nu = [u v w p q r], eta = [x y z phi theta psi], ZYX Euler angles.
/// Products of a matrix and a vector sum their terms in column order, as Eigen's fixed-size
/// product does.

#include <cmath>

#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack {

/// The branches of a vehicle's model (the same for every lane of a group).
struct VehicleShape {
  bool diagonal = false;            ///< M_RB, M_A and D_L diagonal: elementwise products
  bool roll_held = false;           ///< roll outside the DOF set: phi = p = 0
  bool output_mask_needed = false;  ///< the kinematic outputs must be masked (sets without pitch)
  unsigned dof_bits = 0;            ///< the DOF set
  bool operator==(const VehicleShape&) const = default;
};

/// A vehicle's constants, one value per lane. Matrices are stored by column, m[c][r], as Eigen's.
template <typename T>
struct VehicleConstants {
  T M[6][6];       ///< M_RB + M_A on the DOF set
  T M_inv[6][6];   ///< its inverse on the DOF set (zero outside it)
  T D_L[6][6];     ///< linear damping on the DOF set
  T m_diag[6];     ///< M's diagonal
  T m_inv[6];      ///< 1 / m_diag on the DOF set, 0 outside it
  T d_lin[6];      ///< D_L's diagonal
  T d_quad[6];     ///< the quadratic damping's diagonal, N s^2/m^2 and N m s^2/rad^2
  T mask[6];       ///< 1 on the DOF set, 0 outside it
  T net;           ///< W - B, N (positive when heavy)
  T gm[3];         ///< W r_G - B r_B, N m: the restoring moments' arms
};

/// sin and cos of the Euler angles (Attitude's, over T).
template <typename T>
struct AttitudeOf {
  T sphi, cphi, st, ct, sp, cp;
};

inline AttitudeOf<double> attitude_of(const Attitude& a) {
  return {a.sphi, a.cphi, a.st, a.ct, a.sp, a.cp};
}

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


/// A model's shape and constants (from its public accessors).
inline VehicleShape vehicle_shape(const VehicleModel& model) {
  const DofSet dofs = model.dofs();
  VehicleShape s;
  s.diagonal = model.is_diagonal();
  s.roll_held = !dofs.contains(kPhi);
  s.output_mask_needed = !(dofs == DofSet::all() || dofs == DofSet::paper());
  s.dof_bits = dofs.bits();
  return s;
}

inline VehicleConstants<double> vehicle_constants(const VehicleModel& model) {
  const VehicleParameters& p = model.parameters();
  const Vec6 mask = p.dofs.mask();
  const Mat6& M = model.M();
  const Mat6 D_L = model.D(Vec6::Zero());  // D_L on the DOF set
  VehicleConstants<double> k;
  for (int c = 0; c < 6; ++c)
    for (int r = 0; r < 6; ++r) {
      k.M[c][r] = M(r, c);
      k.M_inv[c][r] = model.M_inv()(r, c);
      k.D_L[c][r] = D_L(r, c);
    }
  for (int i = 0; i < 6; ++i) {
    k.m_diag[i] = M(i, i);
    k.m_inv[i] = mask[i] > 0 ? 1.0 / M(i, i) : 0.0;
    k.d_lin[i] = D_L(i, i);
    k.d_quad[i] = p.D_quadratic[i] * mask[i];
    k.mask[i] = mask[i];
  }
  k.net = p.W - p.B;
  const Vec3 gm = p.W * p.r_G - p.B * p.r_B;
  for (int i = 0; i < 3; ++i) k.gm[i] = gm[i];
  return k;
}

namespace dynamics {

/// out = A v for a 6x6 matrix stored by column, the terms summed in column order.
template <typename T>
[[gnu::always_inline]] inline void matrix_times(const T (&A)[6][6], const T* v, T (&out)[6]) {
  for (int r = 0; r < 6; ++r) out[r] = A[0][r] * v[0];
  for (int c = 1; c < 6; ++c)
    for (int r = 0; r < 6; ++r) out[r] = out[r] + A[c][r] * v[c];
}

template <typename T>
[[gnu::always_inline]] inline void mask_output(const VehicleShape& s, const VehicleConstants<T>& k,
                                               T (&v)[6]) {
  if (s.output_mask_needed)
    for (int i = 0; i < 6; ++i) v[i] = v[i] * k.mask[i];
}

/// M^-1 f on the DOF set.
template <typename T>
[[gnu::always_inline]] inline void M_inv_times(const VehicleShape& s, const VehicleConstants<T>& k,
                                               const T* f, T (&out)[6]) {
  if (s.diagonal) {
    for (int i = 0; i < 6; ++i) out[i] = k.m_inv[i] * f[i];
  } else {
    matrix_times(k.M_inv, f, out);
  }
}

/// M a on the DOF set.
template <typename T>
[[gnu::always_inline]] inline void M_times(const VehicleShape& s, const VehicleConstants<T>& k,
                                           const T* a, T (&out)[6]) {
  if (s.diagonal) {
    for (int i = 0; i < 6; ++i) out[i] = k.m_diag[i] * a[i];
  } else {
    matrix_times(k.M, a, out);
  }
}

/// C(nu) nu for Fossen's m2c(M, nu), without forming it: with a = M nu,
/// C(nu) nu = [nu2 x a1; nu1 x a1 + nu2 x a2].
template <typename T>
[[gnu::always_inline]] inline void coriolis_force(const T* a, const T* nu, T (&f)[6]) {
  const T u = nu[0], v = nu[1], w = nu[2], p = nu[3], q = nu[4], r = nu[5];
  f[0] = q * a[2] - r * a[1];
  f[1] = r * a[0] - p * a[2];
  f[2] = p * a[1] - q * a[0];
  f[3] = (v * a[2] - w * a[1]) + (q * a[5] - r * a[4]);
  f[4] = (w * a[0] - u * a[2]) + (r * a[3] - p * a[5]);
  f[5] = (u * a[1] - v * a[0]) + (p * a[4] - q * a[3]);
}

/// C(nu) nu + D(nu) nu without a current (nu_r = nu), not masked.
template <typename T>
[[gnu::always_inline]] inline void coriolis_damping(const VehicleShape& s,
                                                    const VehicleConstants<T>& k, const T* nu,
                                                    T (&f)[6]) {
  T a[6];
  M_times(s, k, nu, a);
  coriolis_force(a, nu, f);
  if (s.diagonal) {
    for (int i = 0; i < 6; ++i) f[i] = f[i] + (k.d_lin[i] + k.d_quad[i] * magnitude(nu[i])) * nu[i];
  } else {
    T d_nu[6];
    matrix_times(k.D_L, nu, d_nu);
    for (int i = 0; i < 6; ++i)
      f[i] = f[i] + (d_nu[i] + (k.d_quad[i] * magnitude(nu[i])) * nu[i]);
  }
}

/// g(eta), Fossen's gvect, not masked.
template <typename T>
[[gnu::always_inline]] inline void restoring(const VehicleShape& s, const VehicleConstants<T>& k,
                                             const AttitudeOf<T>& a, T (&g)[6]) {
  const T net = k.net, st = a.st, ct = a.ct;
  if (s.roll_held) {  // phi = 0
    g[0] = net * st;
    g[1] = T{};
    g[2] = -net * ct;
    g[3] = -k.gm[1] * ct;
    g[4] = k.gm[2] * st + k.gm[0] * ct;
    g[5] = -k.gm[1] * st;
    return;
  }
  const T sphi = a.sphi, cphi = a.cphi;
  g[0] = net * st;
  g[1] = -net * ct * sphi;
  g[2] = -net * ct * cphi;
  g[3] = -k.gm[1] * ct * cphi + k.gm[2] * ct * sphi;
  g[4] = k.gm[2] * st + k.gm[0] * ct * cphi;
  g[5] = -k.gm[0] * ct * sphi - k.gm[1] * st;
}

/// J(eta) v on the DOF set.
template <typename T>
[[gnu::always_inline]] inline void J_times(const VehicleShape& s, const VehicleConstants<T>& k,
                                           const AttitudeOf<T>& a, const T* v, T (&out)[6]) {
  const T sf = a.sphi, cf = a.cphi, st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  if (s.roll_held) {  // phi = 0: R = Rz(psi) Ry(theta), T = [1 0 tan; 0 1 0; 0 0 1/cos]
    out[0] = cp * ct * v[0] - sp * v[1] + cp * st * v[2];
    out[1] = sp * ct * v[0] + cp * v[1] + sp * st * v[2];
    out[2] = -st * v[0] + ct * v[2];
    out[3] = T{};
    out[4] = v[4];
    out[5] = v[5] / ct;
  } else {
    // R_zyx(phi, theta, psi) [u v w]
    out[0] = cp * ct * v[0] + (-sp * cf + cp * st * sf) * v[1] + (sp * sf + cp * cf * st) * v[2];
    out[1] = sp * ct * v[0] + (cp * cf + sf * st * sp) * v[1] + (-cp * sf + st * sp * cf) * v[2];
    out[2] = -st * v[0] + ct * sf * v[1] + ct * cf * v[2];
    // T_zyx(phi, theta) [p q r]
    out[3] = v[3] + (sf * v[4] + cf * v[5]) * (st / ct);
    out[4] = cf * v[4] - sf * v[5];
    out[5] = (sf * v[4] + cf * v[5]) / ct;
  }
  mask_output(s, k, out);
}

/// J(eta)^-1 v on the DOF set.
template <typename T>
[[gnu::always_inline]] inline void J_inv_times(const VehicleShape& s, const VehicleConstants<T>& k,
                                               const AttitudeOf<T>& a, const T* v, T (&out)[6]) {
  const T sf = a.sphi, cf = a.cphi, st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  if (s.roll_held) {  // phi = 0
    out[0] = cp * ct * v[0] + sp * ct * v[1] - st * v[2];
    out[1] = -sp * v[0] + cp * v[1];
    out[2] = cp * st * v[0] + sp * st * v[1] + ct * v[2];
    out[3] = T{};
    out[4] = v[4];
    out[5] = v[5] * ct;
  } else {
    // R^T [x_dot y_dot z_dot]
    out[0] = cp * ct * v[0] + sp * ct * v[1] - st * v[2];
    out[1] = (-sp * cf + cp * st * sf) * v[0] + (cp * cf + sf * st * sp) * v[1] + ct * sf * v[2];
    out[2] = (sp * sf + cp * cf * st) * v[0] + (-cp * sf + st * sp * cf) * v[1] + ct * cf * v[2];
    // T^-1 [phi_dot theta_dot psi_dot]
    out[3] = v[3] - st * v[5];
    out[4] = cf * v[4] + ct * sf * v[5];
    out[5] = -sf * v[4] + ct * cf * v[5];
  }
  mask_output(s, k, out);
}

/// J_dot(eta, eta_dot) v on the DOF set.
template <typename T>
[[gnu::always_inline]] inline void J_dot_times(const VehicleShape& s, const VehicleConstants<T>& k,
                                               const AttitudeOf<T>& a, const T* eta_dot,
                                               const T* v, T (&out)[6]) {
  const T sf = a.sphi, cf = a.cphi, st = a.st, ct = a.ct, sp = a.sp, cp = a.cp;
  // A DOF outside the set does not move. (With pitch and yaw in the set and roll held, the
  // rates read below are multiplied by one: skipped, the same bits.)
  T rate[6];
  for (int i = 0; i < 6; ++i)
    rate[i] = s.roll_held && !s.output_mask_needed ? eta_dot[i] : eta_dot[i] * k.mask[i];
  const T fd = rate[kPhi], td = rate[kTheta], pd = rate[kPsi];
  if (s.roll_held) {  // phi = 0, phi_dot = 0: only theta and psi move R and T
    out[0] = (-cp * st * td - sp * ct * pd) * v[0] - cp * pd * v[1] +
             (cp * ct * td - sp * st * pd) * v[2];
    out[1] = (-sp * st * td + cp * ct * pd) * v[0] - sp * pd * v[1] +
             (sp * ct * td + cp * st * pd) * v[2];
    out[2] = -ct * td * v[0] - st * td * v[2];
    out[3] = T{};
    out[4] = T{};
    out[5] = st / (ct * ct) * td * v[5];
    mask_output(s, k, out);
    return;
  }
  // dR/dt = dR/dphi phi_dot + dR/dtheta theta_dot + dR/dpsi psi_dot, entry by entry
  const T r00 = -cp * st * td - sp * ct * pd;
  const T r01 = (sp * sf + cp * st * cf) * fd + cp * ct * sf * td - (cp * cf + sp * st * sf) * pd;
  const T r02 = (sp * cf - cp * st * sf) * fd + cp * ct * cf * td + (cp * sf - sp * st * cf) * pd;
  const T r10 = -sp * st * td + cp * ct * pd;
  const T r11 =
      (-cp * sf + sp * st * cf) * fd + sp * ct * sf * td + (-sp * cf + cp * st * sf) * pd;
  const T r12 =
      (-cp * cf - sp * st * sf) * fd + sp * ct * cf * td + (sp * sf + cp * st * cf) * pd;
  const T r20 = -ct * td;
  const T r21 = ct * cf * fd - st * sf * td;
  const T r22 = -ct * sf * fd - st * cf * td;
  // dT/dt
  const T sec2 = 1.0 / (ct * ct);
  const T t01 = cf * (st / ct) * fd + sf * sec2 * td;
  const T t02 = -sf * (st / ct) * fd + cf * sec2 * td;
  const T t11 = -sf * fd, t12 = -cf * fd;
  const T t21 = cf / ct * fd + sf * st * sec2 * td;
  const T t22 = -sf / ct * fd + cf * st * sec2 * td;
  out[0] = r00 * v[0] + r01 * v[1] + r02 * v[2];
  out[1] = r10 * v[0] + r11 * v[1] + r12 * v[2];
  out[2] = r20 * v[0] + r21 * v[1] + r22 * v[2];
  out[3] = t01 * v[4] + t02 * v[5];
  out[4] = t11 * v[4] + t12 * v[5];
  out[5] = t21 * v[4] + t22 * v[5];
  for (int i = 0; i < 6; ++i) out[i] = out[i] * k.mask[i];
}

/// Kinetics without a current: M^-1 (tau - (C nu + D nu) - g) + J^-1 delta.
template <typename T>
[[gnu::always_inline]] inline void nu_dot(const VehicleShape& s, const VehicleConstants<T>& k,
                                          const AttitudeOf<T>& a, const T* nu, const T* tau,
                                          const T* delta, T (&out)[6]) {
  T f[6], g[6], net[6], j_inv_delta[6];
  coriolis_damping(s, k, nu, f);
  restoring(s, k, a, g);
  for (int i = 0; i < 6; ++i) net[i] = (tau[i] - f[i]) - g[i];
  M_inv_times(s, k, net, out);
  J_inv_times(s, k, a, delta, j_inv_delta);
  for (int i = 0; i < 6; ++i) out[i] = out[i] + j_inv_delta[i];
}

/// [J(eta) nu; nu_dot] into x_dot (12 values).
template <typename T>
[[gnu::always_inline]] inline void state_derivative(const VehicleShape& s,
                                                    const VehicleConstants<T>& k,
                                                    const AttitudeOf<T>& a, const T* nu,
                                                    const T* tau, const T* delta, T* x_dot) {
  T eta_dot[6], acc[6];
  J_times(s, k, a, nu, eta_dot);
  nu_dot(s, k, a, nu, tau, delta, acc);
  for (int i = 0; i < 6; ++i) x_dot[i] = eta_dot[i], x_dot[6 + i] = acc[i];
}

/// Eq. 13: Theta(eta, nu) = J M^-1 (-(C nu + D nu) - g) + J_dot(eta, J nu) nu.
template <typename T>
[[gnu::always_inline]] inline void theta(const VehicleShape& s, const VehicleConstants<T>& k,
                                         const AttitudeOf<T>& a, const T* nu, T (&out)[6]) {
  T f[6], g[6], sum[6], acc[6], j_acc[6], j_nu[6], j_dot_nu[6];
  coriolis_damping(s, k, nu, f);
  restoring(s, k, a, g);
  for (int i = 0; i < 6; ++i) sum[i] = f[i] + g[i];
  M_inv_times(s, k, sum, acc);
  for (int i = 0; i < 6; ++i) acc[i] = -acc[i];
  J_times(s, k, a, acc, j_acc);
  J_times(s, k, a, nu, j_nu);
  J_dot_times(s, k, a, j_nu, nu, j_dot_nu);
  for (int i = 0; i < 6; ++i) out[i] = j_acc[i] + j_dot_nu[i];
}

}  // namespace dynamics

}  // namespace uuvtrack
