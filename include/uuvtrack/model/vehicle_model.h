#pragma once
/// Fossen's 6-DOF model of an underwater vehicle (Fossen 2021, ch. 3, 6-8), in a DOF set:
///   eta_dot = J(eta) nu
///   M nu_dot + C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau + M J^-1 delta
/// with M = M_RB + M_A, D(nu_r) = D_L + D_NL(|nu_r|), ZYX Euler angles. The paper's 5-DOF model
/// (Eqs. 5-10) is this model in the DOF set x, y, z, theta, psi: roll removed, phi = p = 0,
/// and its rows and columns dropped.
/// Frames: eta in the NED inertial frame (z down), nu in the body frame, origin CO.
/// nu_r = nu - nu_c is the velocity relative to the water (nu_c: the ocean current,
/// ocean_current.h).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "uuvtrack/actuation/fin.h"
#include "uuvtrack/actuation/propeller.h"
#include "uuvtrack/actuation/thrusters.h"
#include "uuvtrack/core/types.h"
#include "uuvtrack/model/torpedo_hull_params.h"

namespace uuvtrack {

/// Physical parameters of a vehicle, SI units. Matrices are Fossen's (M_A, D_L positive
/// semi-definite); the vehicle file may give them as the usual negative derivatives
/// (X_udot, X_u, X_uu, ...), which the loader converts.
struct VehicleParameters {
  std::string name = "unnamed";
  std::string source;               ///< where the numbers come from (citation)
  DofSet dofs = DofSet::all();      ///< the DOFs the vehicle moves in
  double m = 0;                     ///< mass, kg
  Vec3 r_G = Vec3::Zero();          ///< centre of gravity in the body frame, m
  Vec3 r_B = Vec3::Zero();          ///< centre of buoyancy in the body frame, m
  Mat3 I_o = Mat3::Zero();          ///< inertia about the body origin CO, kg m^2
  Mat6 M_A = Mat6::Zero();          ///< added mass, kg, kg m, kg m^2 (symmetric)
  Mat6 D_L = Mat6::Zero();          ///< linear damping, N s/m, N s, N m s/rad
  Vec6 D_quadratic = Vec6::Zero();  ///< D_NL = diag(D_quadratic) |nu_r|: N s^2/m^2, N m s^2/rad^2
  double W = 0;                     ///< weight, N
  double B = 0;                     ///< buoyancy, N
  std::optional<Vec6> tau_max;      ///< generalized-force limits, N and N m (+inf: none)
  std::vector<Thruster> thrusters;  ///< the thruster layout (empty: tau is applied directly)
  /// A torpedo-shaped AUV (the vehicle file's `hull:`, `fins:`, `propeller:`): its plant is
  /// auv_plant.h's (torpedo_hull.h's kinetics, the fins' and propeller's states); the fields
  /// above are its rigid body, added mass and zero-speed damping (TorpedoHull::vehicle_parameters).
  std::optional<TorpedoHullParams> hull;
  std::vector<FinParams> fins;              ///< in the file's order
  std::optional<PropellerParams> propeller;
};

/// One physical parameter of VehicleParameters, described once for every place that shows it:
/// metrics.json's vehicle `parameters` (results_writer), Python's VehicleModel.parameters, the
/// report's units, and, for a number read under its own key, the vehicle loader (its key, its
/// rule and the message for a value that breaks it). A new parameter is a member and a row.
struct VehicleField {
  /// What a number read under the field's own key must be (kNone: the loader reads the field
  /// its own way, e.g. M_A from a matrix or from the derivatives X_udot, ...).
  enum class Rule { kNone, kPositive, kNonNegative };
  using Member =
      std::variant<double VehicleParameters::*, Vec3 VehicleParameters::*,
                   Mat3 VehicleParameters::*, Vec6 VehicleParameters::*, Mat6 VehicleParameters::*>;
  const char* name;  ///< its key in metrics.json, Python and (Rule != kNone) the vehicle file
  Member member;
  const char* unit;  ///< UTF-8, as the report shows it
  Rule rule = Rule::kNone;
  const char* expected = "";  ///< the loader's "expected ..." for a value that breaks the rule
};

/// VehicleParameters' physical parameters, in the order metrics.json and Python give them
/// (all six DOF, whatever the DOF set; Fossen's M_A and D_L, positive semi-definite).
inline constexpr auto kVehicleFields = std::to_array<VehicleField>({
    {"m", &VehicleParameters::m, "kg", VehicleField::Rule::kPositive, "a positive mass in kg"},
    {"W", &VehicleParameters::W, "N", VehicleField::Rule::kNonNegative, "a weight >= 0 in N"},
    {"B", &VehicleParameters::B, "N", VehicleField::Rule::kNonNegative, "a buoyancy >= 0 in N"},
    {"r_G", &VehicleParameters::r_G, "m"},
    {"r_B", &VehicleParameters::r_B, "m"},
    {"I_o", &VehicleParameters::I_o, "kg m²"},
    {"M_A", &VehicleParameters::M_A, "kg, kg m, kg m²"},
    {"D_L", &VehicleParameters::D_L, "N s/m, N s, N m s/rad"},
    {"D_quadratic", &VehicleParameters::D_quadratic, "N s²/m², N m s²/rad²"},
});

/// Factors on a vehicle's parameters: a controller's model that is deliberately wrong.
struct ParameterScale {
  double mass = 1;        ///< on m (M_RB's mass part)
  double inertia = 1;     ///< on I_o
  double added_mass = 1;  ///< on M_A
  double damping = 1;     ///< on D_L and D_quadratic
  double restoring = 1;   ///< on W and B
};

/// The parameters with the factors applied (name and source say so).
VehicleParameters scale_parameters(const VehicleParameters& p, const ParameterScale& s);

/// The DOF sets a vehicle may move in: all six; x y z theta psi (roll removed, the paper's);
/// x y z psi; x y psi. In each, the angles outside the set are held at zero, so that J and
/// its inverse restricted to the set are each other's inverse.
bool is_supported_dof_set(DofSet dofs);

/// sin and cos of the three Euler angles, computed once and shared by J, J^-1 and g.
struct Attitude {
  double sphi = 0, cphi = 1;  ///< sin(phi), cos(phi)
  double st = 0, ct = 1;      ///< sin(theta), cos(theta)
  double sp = 0, cp = 1;      ///< sin(psi), cos(psi)
  Attitude() = default;
  explicit Attitude(const Vec6& eta);
  /// The attitude after the angles moved by d (rad) from `base` (RK stages move them by
  /// ~1e-4 rad): angle-addition formulas with short Taylor series, no trigonometric calls.
  /// Falls back to sin/cos of `eta`'s angles when an angle moved by more than 0.01 rad.
  Attitude(const Attitude& base, const Vec6& eta_base, const Vec6& eta);
};

/// The model over its number type (the library's own: src/model/vehicle_dynamics.h): its
/// constants, one value per lane, and the branches its code takes.
template <typename T>
struct VehicleConstants;
struct VehicleShape;

/// A const model: holds parameters and what is derived from them; state is always passed in.
/// Vectors are 6-vectors; components outside the DOF set are zero on input and output.
class VehicleModel {
 public:
  explicit VehicleModel(const VehicleParameters& parameters);

  const VehicleParameters& parameters() const { return p_; }
  DofSet dofs() const { return p_.dofs; }

  /// M_RB from m, r_G and I_o (Fossen 2021, eq. 3.44), 6x6.
  Mat6 M_RB() const;
  /// M = M_RB + M_A restricted to the DOF set (rows and columns outside it zero).
  const Mat6& M() const { return M_; }
  /// The inverse of M on the DOF set (zero outside it).
  const Mat6& M_inv() const { return M_inv_; }
  /// True when M and D_L are diagonal (the paper's vehicle): the hot path skips matrix products.
  bool is_diagonal() const { return diagonal_; }
  /// The hot path's constants and branches (vehicle_dynamics.h): the library's runs alone and
  /// in vector lanes both compute with them.
  const VehicleConstants<double>& constants() const { return *constants_; }
  const VehicleShape& shape() const { return *shape_; }

  /// C(nu) = C_RB(nu) + C_A(nu) (nu_r = nu), restricted to the DOF set; skew-symmetric.
  Mat6 C(const Vec6& nu) const;
  /// D(nu_r) = D_L + D_NL(|nu_r|), restricted to the DOF set.
  Mat6 D(const Vec6& nu_r) const;
  /// g(eta): restoring forces (Fossen's gvect), N and N m, restricted to the DOF set.
  Vec6 g(const Vec6& eta) const { return g(Attitude(eta)); }
  Vec6 g(const Attitude& attitude) const;

  /// J(eta) = blockdiag(R_zyx, T_zyx), restricted to the DOF set. Singular at theta = +-pi/2.
  Mat6 J(const Vec6& eta) const;
  /// Its inverse on the DOF set: blockdiag(R^T, T^-1).
  Mat6 J_inv(const Vec6& eta) const;
  /// dJ/dt along a motion with pose rate eta_dot (Euler angle rates), on the DOF set.
  Mat6 J_dot(const Vec6& eta, const Vec6& eta_dot) const;

  /// C(nu) nu + D(nu) nu without a current (nu_r = nu), without forming the matrices (hot path).
  Vec6 coriolis_damping_force(const Vec6& nu) const;
  /// C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r, with the velocity nu_r relative to the water.
  Vec6 coriolis_damping_force(const Vec6& nu, const Vec6& nu_r) const;

  /// Kinetics: nu_dot = M^-1 (tau + M J^-1 delta - C nu - D nu - g), on the DOF set.
  /// delta is the disturbance as an inertial-frame acceleration (m/s^2, rad/s^2).
  Vec6 nu_dot(const Attitude& attitude, const Vec6& nu, const Vec6& tau, const Vec6& delta) const;
  Vec6 nu_dot(const Vec6& eta, const Vec6& nu, const Vec6& tau, const Vec6& delta) const {
    return nu_dot(Attitude(eta), nu, tau, delta);
  }
  /// Kinetics in a current, with the velocity relative to the water nu_r = nu - nu_c of an
  /// irrotational current that is constant in NED (Fossen 2021, ch. 10.3):
  ///   M_RB nu_dot + M_A nu_r_dot + C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r + g = tau + M J^-1
  ///   delta
  /// with nu_r_dot = nu_dot - nu_c_dot, nu_c_dot = [-S(omega) nu_c_lin; 0] (omega = [p q r]:
  /// the body frame turns under the fixed NED current), hence
  ///   nu_dot = M^-1 (tau + M_A nu_c_dot - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r - g)
  ///            + J^-1 delta.
  /// A slowly varying current's own rate R^T v_c_dot^n is neglected (a Gauss-Markov process has
  /// none). The simulator uses the 4-argument form when there is no current (its bits).
  Vec6 nu_dot(const Attitude& attitude, const Vec6& nu, const Vec6& nu_r, const Vec6& tau,
              const Vec6& delta) const;

  /// [J(eta) nu; nu_dot(attitude, nu, tau, delta)]: the state derivative the plant's RK4 takes,
  /// in one call (a straight line for the paper's vehicle: diagonal, roll held); the same bits
  /// as J_times and nu_dot.
  Vec12 state_derivative(const Attitude& attitude, const Vec6& nu, const Vec6& tau,
                         const Vec6& delta) const;

  /// One classical RK4 step h of the plant state x = [eta; nu] (attitude: x's), the force tau
  /// held, delta given at the step's start, middle and end: rk4_step_with_input (rk4.h) over
  /// state_derivative at each stage's Attitude(attitude, eta, eta_stage), the same bits, in one
  /// function where the compiler inlines them.
  Vec12 rk4_step(const Attitude& attitude, const Vec12& x, const Vec6& tau,
                 const Vec6& delta_start, const Vec6& delta_mid, const Vec6& delta_end,
                 double h) const;

  /// Eq. 13: Theta(eta, nu) = -J M^-1 [C nu + D nu + g] + J_dot nu, the inertial acceleration
  /// of a vehicle without force and disturbance.
  Vec6 Theta(const Attitude& attitude, const Vec6& nu) const;
  Vec6 Theta(const Vec6& eta, const Vec6& nu) const { return Theta(Attitude(eta), nu); }

  /// M^-1 f on the DOF set (hot path).
  Vec6 M_inv_times(const Vec6& f) const;
  /// M a on the DOF set (hot path).
  Vec6 M_times(const Vec6& a) const;

  /// J(eta) v on the DOF set without forming J (hot path).
  Vec6 J_times(const Attitude& attitude, const Vec6& v) const;
  /// J(eta)^-1 v on the DOF set without forming J^-1 (hot path).
  Vec6 J_inv_times(const Attitude& attitude, const Vec6& v) const;
  /// J_dot(eta, eta_dot) v on the DOF set without forming J_dot.
  Vec6 J_dot_times(const Attitude& attitude, const Vec6& eta_dot, const Vec6& v) const;

 private:
  Vec6 masked(const Vec6& v) const { return v.cwiseProduct(mask_); }
  /// f += D(nu_r) nu_r.
  void add_damping(const Vec6& nu_r, Vec6& f) const;

  VehicleParameters p_;
  Vec6 mask_;
  Mat6 M_;      ///< M_RB + M_A on the DOF set
  Mat6 M_inv_;  ///< (M on the DOF set)^-1, embedded
  Mat6 M_A_;    ///< M_A on the DOF set
  Mat6 M_RB_;   ///< M_RB on the DOF set
  Mat6 D_L_;    ///< D_L on the DOF set
  Vec6 D_quadratic_;
  bool diagonal_ = false;
  /// The hot path's; immutable, shared by copies of the model.
  std::shared_ptr<const VehicleConstants<double>> constants_;
  std::shared_ptr<const VehicleShape> shape_;
};

}  // namespace uuvtrack
