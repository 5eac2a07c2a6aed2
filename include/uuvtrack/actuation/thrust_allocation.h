#pragma once
/// Thrust allocation: the thruster forces f (N) that give a commanded wrench tau (N, N m)
/// through tau = B f, within each thruster's limits [f_min, f_max].
///
/// Unconstrained, f is the weighted least-squares (minimum W-norm) solution, the weighted
/// pseudo-inverse of Fossen (2021), Handbook of Marine Craft Hydrodynamics and Motion Control,
/// 2nd ed., ch. 11.2 (the generalized inverse):
///     f = W^-1 B^T (B W^-1 B^T)^-1 tau,   W = diag(w_1 ... w_n) > 0,
/// computed as W^-1/2 (B W^-1/2)^+ tau, which is the same when B has full row rank and is the
/// minimum-norm least-squares solution when it has not. Only the rows of the active DOFs take
/// part: with the paper's five DOFs, the roll row of B is dropped (the roll moment the forces
/// happen to make is not asked for, and not reported as an error).
///
/// Saturation is handled by redistribution (the redistributed pseudo-inverse, see Johansen and
/// Fossen 2013, "Control allocation - A survey", Automatica 49(5)): the thrusters whose force
/// exceeds a limit are fixed at that limit, the others are re-solved for the remaining wrench, and
/// this repeats until no free thruster exceeds a limit (at most n passes). The forces are then
/// clamped, and the residual wrench tau - B f on the active DOFs says how far the command was
/// infeasible. Fixing all violators at once is a heuristic, not a box-constrained optimum: in rare
/// corners the plain clamp of the first solution leaves a smaller residual (Euclidean norm over N
/// and N m), and then that is returned, so redistribution is never worse than clamping.
///
/// The pseudo-inverse of the no-saturation case is computed once, at construction; the
/// redistribution passes factor a 6 x n_free matrix in fixed-capacity storage. Nothing
/// allocates after construction.

#include <Eigen/Core>
#include <vector>

#include "uuvtrack/actuation/thrusters.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// n x 6, stored inline.
using AllocationMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxThrusters, 6>;

/// What one allocation gives.
struct AllocationResult {
  ThrustVector f;                ///< thruster forces, within their limits, N
  Vec6 wrench = Vec6::Zero();    ///< B f, the wrench they make (all six rows), N, N m
  Vec6 residual = Vec6::Zero();  ///< tau - B f on the active DOFs (0 elsewhere), N, N m
  int saturated = 0;             ///< how many thrusters are at a limit
  int passes = 0;                ///< least-squares solves made (1 without saturation)
  bool feasible = true;          ///< |residual| <= 1e-9 (1 + |tau|)
};

class ThrustAllocator {
 public:
  /// From the thrusters (their B, limits and weights), allocating the wrench rows of `dofs`.
  /// Throws std::invalid_argument on a bad thruster list (see check_thrusters).
  explicit ThrustAllocator(const std::vector<Thruster>& thrusters, DofSet dofs = DofSet::all());
  /// From B (6 x n), the limits (N) and the weights (> 0; empty: all 1).
  ThrustAllocator(const ThrustMatrix& B, const ThrustVector& f_min, const ThrustVector& f_max,
                  DofSet dofs = DofSet::all(), const ThrustVector& weights = ThrustVector());

  /// f for tau (N, N m) with saturation handled by redistribution, then clamped.
  AllocationResult allocate(const Vec6& tau) const;
  /// f = clamp(P tau): the unconstrained solution clamped, no redistribution (for comparison).
  AllocationResult allocate_clamped(const Vec6& tau) const;

  /// P = W^-1/2 (B_a W^-1/2)^+ (n x 6), the no-saturation solution f = P tau. B_a is B with
  /// the rows of the inactive DOFs set to zero, so P's columns for those DOFs are zero.
  const AllocationMatrix& pseudo_inverse() const { return P_; }
  /// The rank of B_a: dofs.size() when every active DOF can be actuated.
  int rank() const { return rank_; }
  int thrusters() const { return static_cast<int>(B_.cols()); }
  const ThrustMatrix& B() const { return B_; }
  DofSet dofs() const { return dofs_; }

 private:
  AllocationResult finish(const Vec6& tau, AllocationResult r) const;

  ThrustMatrix B_;         // 6 x n
  ThrustMatrix B_active_;  // B with inactive rows zeroed
  ThrustVector f_min_, f_max_;
  ThrustVector w_inv_sqrt_;  // W^-1/2, diagonal
  AllocationMatrix P_;
  DofSet dofs_;
  Vec6 mask_;
  int rank_ = 0;
};

}  // namespace uuvtrack
