#include "io/thruster_reach.h"

#include <Eigen/SVD>

#include <algorithm>

namespace uuvtrack {

// The check. Let B be the thrusters' configuration matrix (6 x n, column j the generalized
// force of a unit thrust of thruster j) and B_S its rows of the controller's DOF set S (|S| x n).
// The thrusters produce exactly the generalized forces on S in the column space of B_S. A DOF
// i of S is reachable when a force in i alone, e_i, is in that space, which holds exactly when
// e_i is orthogonal to the left null space of B_S (the directions v with v^T B_S = 0: no thrust
// produces any component along them). So: take the SVD B_S = U Sigma V^T; the columns of U
// beyond the numerical rank span the left null space; DOF i is unreachable when e_i has a
// component in it, |U(i, r:)| > 1e-6. B_S of full rank |S| reaches every DOF of S; a
// coupled pair (two DOFs that only move together) names both DOFs.
std::vector<int> unreachable_dofs(const std::vector<Thruster>& thrusters, DofSet dofs) {
  std::vector<int> out;
  if (thrusters.empty()) return out;  // no thrusters: tau is applied directly
  const ThrustMatrix B = thrust_configuration_matrix(thrusters);
  Eigen::MatrixXd B_S(dofs.size(), B.cols());
  for (int k = 0; k < dofs.size(); ++k) B_S.row(k) = B.row(dofs[k]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B_S, Eigen::ComputeFullU);
  const Eigen::VectorXd& sigma = svd.singularValues();  // descending
  const double tolerance =
      1e-9 * static_cast<double>(std::max(B_S.rows(), B_S.cols())) *
      (sigma.size() > 0 ? sigma[0] : 0.0);
  Eigen::Index rank = 0;
  while (rank < sigma.size() && sigma[rank] > tolerance) ++rank;
  const Eigen::MatrixXd null = svd.matrixU().rightCols(B_S.rows() - rank);
  for (int k = 0; k < dofs.size(); ++k)
    if (null.cols() > 0 && null.row(k).norm() > 1e-6) out.push_back(dofs[k]);
  return out;
}

std::vector<int> pushed_dofs(const std::vector<Thruster>& thrusters, DofSet dofs) {
  std::vector<int> out;
  if (thrusters.empty()) return out;
  const ThrustMatrix B = thrust_configuration_matrix(thrusters);
  for (int i : dofs)
    if (B.row(i).cwiseAbs().maxCoeff() > 1e-12) out.push_back(i);
  return out;
}

}  // namespace uuvtrack
