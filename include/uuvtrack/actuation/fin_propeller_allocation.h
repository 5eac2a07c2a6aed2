#pragma once
/// The allocation of a torpedo AUV (docs/auv.md, "Force controllers"): a generalized force on
/// the DOFs its actuators reach, [X, M, N] (N, N m: surge, pitch, yaw), to fin deflections
/// (rad) and a propeller speed (rpm), at the velocity the controller measures.
///  - Moments: each fin acts on the moment (M or N) of its largest lift arm |r x l|; at the
///    flow speed U_f its effectiveness is b_i = d tau_k / d delta at delta = 0
///    (Fin::force_per_deflection: 1/2 rho U_f^2 A C_L,delta (r x l)_k, N m/rad), and the fins of
///    one moment share it by least norm: delta_i = b_i tau_k / sum_j b_j^2. Exact when the fins'
///    drag has no moment arm (r x e_x has no k component: fins on the body x axis, REMUS 100's).
///  - Surge: the fins' drag -1/2 rho U_f^2 A C_L,delta delta^2 at the (saturated) deflections
///    is subtracted, and the propeller gives the rest, n = Propeller::rpm_for_surge_force(X -
///    X_fins, U) (the thrust law inverted at the current speed U = |[u v w]|, PVS's advance speed).
///  - Limits: every command is clamped to its actuator's limit; the result says when.
///  - Below `min_fin_speed` (m/s) the fins cannot act (their force grows with U_f^2): they are
///    commanded to zero and the result says so.
/// The actuators of DOFs outside the controller's set keep the caller's commands (`held`).

#include <span>
#include <vector>

#include "uuvtrack/actuation/fin.h"
#include "uuvtrack/actuation/propeller.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// The actuators' commands: the fins' deflections (rad) in the vehicle file's order, then the
/// propeller's rpm (at most 8 in all, as auv_plant.h's states).
using AuvCommands = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;

struct AuvAllocation {
  AuvCommands commands;        ///< clamped to the limits
  Vec6 achieved = Vec6::Zero();  ///< the force the clamped commands give at the assumed velocity
  bool fin_saturated = false;        ///< a fin's command was clamped
  bool propeller_saturated = false;  ///< the rpm was clamped
  bool fins_effective = true;        ///< the speed was at least min_fin_speed
};

/// The moment a fin's lift turns the vehicle about: kTheta (M) or kPsi (N), whichever of the
/// arm r x l (l = axis x e_x) is larger (a tie: N).
int fin_moment_dof(const FinParams& fin);

class FinPropellerAllocation {
 public:
  /// The fins and the propeller (nullptr: none) stay the caller's and must outlive this.
  /// Throws std::invalid_argument for a negative or non-finite min_fin_speed.
  FinPropellerAllocation(std::span<const Fin> fins, const Propeller* propeller,
                         double min_fin_speed);

  /// The moment (kTheta for M, kPsi for N) fin i acts on.
  int fin_dof(size_t i) const { return fin_dof_[i]; }
  double min_fin_speed() const { return min_fin_speed_; }
  bool has_propeller() const { return propeller_ != nullptr; }
  /// The number of commands: the fins, then the propeller if any.
  size_t commands_size() const { return fins_.size() + (propeller_ ? 1 : 0); }

  /// Commands for the demanded force tau (its X, M, N read, for the DOFs x, theta, psi in
  /// `dofs`) at the body velocity nu (m/s, rad/s: the flow through the fins and the
  /// propeller's speed). `held` gives the commands of the actuators whose DOF is not in `dofs`.
  AuvAllocation allocate(const Vec6& tau, const Vec6& nu, DofSet dofs,
                         const AuvCommands& held) const;

  /// The force of commands c at body velocity nu (the fins at nu's [u v w], the propeller at
  /// its norm), N and N m.
  Vec6 force(const AuvCommands& c, const Vec6& nu) const;

 private:
  std::span<const Fin> fins_;
  const Propeller* propeller_;
  double min_fin_speed_;
  std::vector<int> fin_dof_;
};

}  // namespace uuvtrack
