#pragma once
/// The hull's hydrodynamic forces of a slender body that Fossen's PythonVehicleSimulator (PVS,
/// lib/gnc.py) and MSS add to the model of a torpedo-shaped AUV, under their names and
/// argument orders (as gnc.h), with the water density an argument (PVS fixes rho = 1026):
///   M nu_r_dot + C(nu_r) nu_r + D nu_r + g(eta) = tau + tau_liftdrag + tau_crossflow.
/// Vectors in Fossen's order, body frame, origin CO; SI units. Nothing allocates or throws.
///
/// Reference: T. I. Fossen (2021), Handbook of Marine Craft Hydrodynamics and Motion Control,
/// 2nd ed., Wiley, Sec. 6.7 (cross-flow drag, strip theory) and Sec. 8.4 (lift and drag of a
/// submerged wing; R. W. Beard and T. W. McLain (2012), Small Unmanned Aircraft, Princeton).

#include "uuvtrack/core/types.h"

namespace uuvtrack::gnc {

/// Hoerner's two-dimensional cross-flow drag coefficient C_D,2D of a hull section of beam B and
/// draft T, interpolated linearly in B / (2T) in the digitized curve (20 points, B/2T from
/// 0.0109 to 4.0031, C_D from 1.9661 to 0.5593), held constant outside it. MSS/PVS: Hoerner(B, T).
/// @param B beam, m  @param T draft, m (> 0)
double Hoerner(double B, double T);

/// The cross-flow drag of a slender hull by strip theory: with C_D = Hoerner(B, T), strips of
/// width dx = L/20 at x = -L/2, -L/2 + dx, ..., +L/2 (21 stations, as PVS sums them),
///   Y = -sum 1/2 rho T C_D |v_r + x r| (v_r + x r) dx,   N = -sum x (the same term).
/// Only sway and yaw: [0, Y, 0, 0, 0, N]. MSS/PVS: crossFlowDrag(L, B, T, nu_r).
/// @param L length, m  @param B beam, m  @param T draft, m
/// @param nu_r velocity relative to the water, m/s and rad/s (v_r = nu_r[1], r = nu_r[5])
/// @param rho water density, kg/m^3  @param strips n (PVS: 20), n + 1 stations of width L/n
/// @return N, N m
Vec6 crossFlowDrag(double L, double B, double T, const Vec6& nu_r, double rho = 1026,
                  int strips = 20);

/// Lift and drag of a submerged "wing" (the hull) in the vertical plane at angle of attack
/// alpha: aspect ratio AR = b^2 / S, C_L = pi AR / (1 + sqrt(1 + (AR/2)^2)) alpha (linear, no
/// stall), C_D = CD_0 + C_L^2 / (pi e AR) with Oswald's e = 0.7; F = 1/2 rho U_r^2 S C, turned
/// from the flow axes into the body:
///   X = -cos(alpha) F_drag + sin(alpha) F_lift,  Z = -sin(alpha) F_drag - cos(alpha) F_lift.
/// MSS/PVS: forceLiftDrag(b, S, CD_0, alpha, U_r).
/// @param b span, m  @param S area, m^2  @param CD_0 parasitic drag coefficient
/// @param alpha angle of attack atan2(w_r, u_r), rad  @param U_r relative speed, m/s
/// @param rho water density, kg/m^3
/// @return [X, 0, Z, 0, 0, 0], N
Vec6 forceLiftDrag(double b, double S, double CD_0, double alpha, double U_r, double rho = 1026);

}  // namespace uuvtrack::gnc
