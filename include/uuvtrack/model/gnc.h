#pragma once
/// The textbook guidance-navigation-control functions of Fossen's Marine Systems Simulator
/// (MSS, MATLAB) and PythonVehicleSimulator (PVS), under their names and with their argument
/// orders, so that a user of either can read and port code one to one.
///
/// Reference: T. I. Fossen (2021), Handbook of Marine Craft Hydrodynamics and Motion Control,
/// 2nd ed., Wiley. Chapter 2 (kinematics), Chapter 3 (rigid-body and added-mass kinetics),
/// Chapter 4 (hydrostatics). Vectors in Fossen's order: eta = [x, y, z, phi, theta, psi]
/// (NED position, m; zyx Euler angles, rad), nu = [u, v, w, p, q, r] (body frame, m/s and
/// rad/s). Plain free functions of fixed-size Eigen types: nothing allocates, nothing throws.
///
/// The Euler-angle functions (Tzyx, eulerang, eulerang_inv, J_dot) are singular at
/// theta = +-pi/2 (cos theta = 0): their entries grow without bound there.

#include "uuvtrack/core/types.h"

namespace uuvtrack::gnc {

/// The skew-symmetric cross-product matrix S(a) = -S(a)^T with S(a) b = a x b (Fossen 2021,
/// Sec. 2.1, the cross-product operator). MSS/PVS: Smtrx(a).
/// @param a any 3-vector (its unit is the unit of the product's first factor)
Mat3 Smtrx(const Vec3& a);

/// The 6x6 system transformation matrix H(r) = [I3, S(r)^T; 0, I3] (Fossen 2021, Ch. 3): with
/// r = r_bg from CO to CG, M_CO = H^T M_CG H and tau_CO = H^T tau_CG. H(r)^-1 = H(-r).
/// MSS/PVS: Hmtrx(r).
/// @param r position of the point relative to CO, body frame, m
Mat6 Hmtrx(const Vec3& r);

/// The smallest signed angle: `angle` mapped to [-pi, pi), rad, as MSS's
/// mod(angle + pi, 2 pi) - pi and PVS's Python `%` (the result takes the divisor's sign).
/// Note the interval differs from wrap_to_pi's (-pi, pi] in types.h at the end point: ssa(pi)
/// is -pi. (Where rounding would give +pi, i.e. angle just below an odd multiple of -pi,
/// PVS returns pi; this returns -pi, keeping the promised interval.) MSS/PVS: ssa(angle).
/// @param angle rad
double ssa(double angle);

/// The rotation matrix R_b^n from BODY to NED in the zyx convention, R = Rz(psi) Ry(theta)
/// Rx(phi) (Fossen 2021, Sec. 2.2.1): p_dot^n = R v^b. MSS/PVS: Rzyx(phi, theta, psi).
/// @param phi roll, rad  @param theta pitch, rad  @param psi yaw, rad
Mat3 Rzyx(double phi, double theta, double psi);

/// The Euler-angle attitude transformation T(Theta) with Theta_dot = T [p, q, r] in the zyx
/// convention (Fossen 2021, Sec. 2.2.1); singular at theta = +-pi/2. MSS/PVS: Tzyx(phi, theta).
/// @param phi roll, rad  @param theta pitch, rad
Mat3 Tzyx(double phi, double theta);

/// T(Theta)^-1 = [1, 0, -sin theta; 0, cos phi, cos theta sin phi; 0, -sin phi, cos theta
/// cos phi]: [p, q, r] = T^-1 Theta_dot (Fossen 2021, Sec. 2.2.1). Defined for every angle (it
/// is T that is singular). Not in MSS/PVS under this name.
/// @param phi roll, rad  @param theta pitch, rad
Mat3 Tzyx_inv(double phi, double theta);

/// The 6-DOF kinematic transformation J(eta) = blockdiag(Rzyx, Tzyx) with eta_dot = J nu
/// (Fossen 2021, Sec. 2.2.1). MSS: [J, J11, J22] = eulerang(phi, theta, psi); this returns J
/// (J11 is Rzyx, J22 is Tzyx).
/// @param phi roll, rad  @param theta pitch, rad  @param psi yaw, rad
Mat6 eulerang(double phi, double theta, double psi);

/// J(eta)^-1 = blockdiag(Rzyx^T, Tzyx_inv), computed in closed form (no matrix inversion):
/// nu = J^-1 eta_dot.
/// @param phi roll, rad  @param theta pitch, rad  @param psi yaw, rad
Mat6 eulerang_inv(double phi, double theta, double psi);

/// The time derivative of J(eta) along a motion, analytic: d/dt Rzyx = R S(omega) with the
/// body angular velocity omega = Tzyx^-1 Theta_dot (Fossen 2021, Sec. 2.2.1), and d/dt Tzyx
/// differentiated entry by entry. Needed to write the model in NED coordinates,
/// eta_ddot = J nu_dot + J_dot nu (Fossen 2021, Ch. 7). Only the attitude parts of eta and
/// eta_dot enter.
/// @param eta pose [x, y, z, phi, theta, psi], m and rad
/// @param eta_dot its time derivative, m/s and rad/s
Mat6 J_dot(const Vec6& eta, const Vec6& eta_dot);

/// One forward-Euler step of the kinematics, as PVS's attitudeEuler(eta, nu, sampleTime):
/// [x, y, z] += h Rzyx(phi, theta, psi) [u, v, w], [phi, theta, psi] += h Tzyx(phi, theta)
/// [p, q, r], both with the attitude at the start of the step; no angle wrapping. (PVS
/// updates eta in place; this returns the new pose.)
/// @param eta pose at the start of the step, m and rad
/// @param nu velocity used over the step, m/s and rad/s
/// @param sample_time the step h, s
Vec6 attitudeEuler(const Vec6& eta, const Vec6& nu, double sample_time);

/// The Coriolis-centripetal matrix C(nu) of a 6x6 inertia matrix (rigid-body M_RB or added
/// mass M_A), Fossen (2021, Theorem 3.2): with M symmetrized to (M + M^T)/2 and split into
/// 3x3 blocks M11, M12, M21 = M12^T, M22,
///   C = [0, -S(M11 nu1 + M12 nu2); -S(M11 nu1 + M12 nu2), -S(M21 nu1 + M22 nu2)],
/// nu1 = [u, v, w], nu2 = [p, q, r]. C is skew-symmetric, so nu^T C nu = 0.
/// MSS/PVS: m2c(M, nu).
/// @param M inertia matrix, kg, kg m and kg m^2 blocks
/// @param nu velocity [u, v, w, p, q, r], m/s and rad/s
Mat6 m2c(const Mat6& M, const Vec6& nu);

/// The 3-DOF (surge, sway, yaw) form of m2c for a 3x3 M and nu = [u, v, r], M symmetrized
/// first: C = [0, 0, -M22 v - M23 r; 0, 0, M11 u; M22 v + M23 r, -M11 u, 0] (1-based indices,
/// as MSS writes it). MSS/PVS: m2c(M, nu) with a 3x3 M.
/// @param M inertia matrix of [u, v, r], kg, kg m and kg m^2
/// @param nu velocity [u, v, r], m/s, m/s, rad/s
Mat3 m2c(const Mat3& M, const Vec3& nu);

/// The restoring forces and moments g(eta) about CO of a submerged body of weight W and
/// buoyancy B (Fossen 2021, Sec. 4.1): g = -[f_g + f_b; r_bg x f_g + r_bb x f_b] with
/// f_g = R^T [0, 0, W], f_b = -R^T [0, 0, B]. Note MSS/PVS's argument order, pitch BEFORE
/// roll: gvect(W, B, theta, phi, r_bg, r_bb).
/// @param W weight, N  @param B buoyancy, N
/// @param theta pitch, rad  @param phi roll, rad
/// @param r_bg CG relative to CO, body frame, m  @param r_bb CB relative to CO, body frame, m
/// @return [X, Y, Z, K, M, N], N and N m
Vec6 gvect(double W, double B, double theta, double phi, const Vec3& r_bg, const Vec3& r_bb);

}  // namespace uuvtrack::gnc
