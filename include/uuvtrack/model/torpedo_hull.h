#pragma once
/// The hull of a torpedo-shaped AUV as Fossen's PythonVehicleSimulator (PVS) models REMUS 100
/// (vehicles/remus100.py, __init__ and dynamics(), commit c717e07; Fossen 2021, Sec. 8.4.2):
/// a prolate spheroid's mass, inertia and added mass, linear damping that fades with speed,
/// the hull's lift and drag and its cross-flow drag (hull_forces.h), and an ocean current
/// entering through nu_r with PVS's current derivative Dnu_c. The kinetics, PVS's form:
///   nu_dot = Dnu_c + M^-1 (tau + tau_liftdrag + tau_crossflow - (C_RB(nu_r) + C_A'(nu_r)
///            + D(U_r)) nu_r - g(eta))
/// with M = M_RB + M_A. The simplifications PVS makes, kept here (docs/auv.md):
///  - C_RB is taken at nu_r (not nu); C_A' is m2c(M_A, nu_r) with its entries (4,0), (0,4),
///    (4,2), (2,4), (5,0), (0,5), (5,1), (1,5) (0-based) set to zero when `zero_munk_terms`
///    (the Munk moment and the pitch terms: "can destabilize the model if quadratic rotational
///    damping is missing");
///  - the current is horizontal and turned into the body by the heading alone:
///    nu_c = [V cos(beta - psi), V sin(beta - psi), 0, 0, 0, 0] (pitch and roll ignored), and
///    Dnu_c = [r v_c, -r u_c, 0, 0, 0, 0] (its heave part q u_c - p v_c dropped);
///  - D = diag(M11/T_surge, M22/T_sway, M33/T_heave, 2 zeta_roll w_roll M44,
///    2 zeta_pitch w_pitch M55, M66/T_yaw), w = sqrt(W (z_G - z_B) / M_ii), its surge and sway
///    entries times exp(-k U_r) (k = linear_damping_fade); no quadratic damping besides the
///    lift, drag and cross-flow terms.
/// Frames and units as vehicle_model.h: eta NED, nu body, origin CO, SI.

#include "uuvtrack/core/types.h"
#include "uuvtrack/model/torpedo_hull_params.h"
#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack {

/// What follows from TorpedoHullParams (all SI), and the kinetics above.
class TorpedoHull {
 public:
  /// Throws std::invalid_argument for a parameter out of range (lengths, rho, g, time
  /// constants > 0; ratios >= 0; the CG above the CB, z_G <= z_B, has no roll frequency).
  explicit TorpedoHull(const TorpedoHullParams& params);

  const TorpedoHullParams& params() const { return p_; }
  double mass() const { return m_; }             ///< 4/3 pi rho a b^2, kg (neutral: W = B)
  double weight() const { return m_ * p_.g; }    ///< W = B, N
  Mat3 inertia_about_cg() const;                 ///< diag(2/5 m b^2, 1/5 m (a^2+b^2) x 2)
  const Mat6& M_RB() const { return M_RB_; }     ///< H(r_G)^T M_RB,CG H(r_G)
  const Mat6& M_A() const { return M_A_; }       ///< Lamb's k-factors, diagonal
  const Mat6& M_inv() const { return M_inv_; }   ///< (M_RB + M_A)^-1
  const Vec6& linear_damping() const { return D_; }  ///< D's diagonal at U_r = 0
  double lift_drag_area() const { return S_; }   ///< S, m^2
  double parasitic_drag() const { return CD_0_; }  ///< CD_0 = C_d pi b^2 / S

  /// The vehicle parameters of the rigid body (m, r_G, r_B, I_o about the CO, M_A, W = B, and
  /// D_L = D at zero speed), all six DOFs: for the controllers' models and the checks.
  VehicleParameters vehicle_parameters(const std::string& name, const std::string& source) const;

  /// PVS's nu_c for a horizontal current of NED velocity v_c (its vertical part ignored).
  static Vec6 current_in_body(const Vec6& eta, const Vec3& v_c_ned);
  /// (C_RB(nu_r) + C_A'(nu_r)) nu_r, N and N m.
  Vec6 coriolis_force(const Vec6& nu_r) const;
  /// D(U_r) nu_r, the fading linear damping, N and N m.
  Vec6 damping_force(const Vec6& nu_r) const;
  /// tau_liftdrag + tau_crossflow (hull_forces.h), N and N m.
  Vec6 hull_force(const Vec6& nu_r) const;
  /// g(eta), N and N m.
  Vec6 restoring_force(const Vec6& eta) const;
  /// The kinetics with the actuators' force tau (N, N m) and the current v_c (NED, m/s).
  Vec6 nu_dot(const Vec6& eta, const Vec6& nu, const Vec6& tau, const Vec3& v_c_ned) const;

 private:
  TorpedoHullParams p_;
  double m_ = 0, a_ = 0, b_ = 0;  // kg; semi-axes, m
  Mat6 M_RB_, M_A_, M_inv_;
  Vec6 D_;
  double S_ = 0, CD_0_ = 0;
};

}  // namespace uuvtrack
