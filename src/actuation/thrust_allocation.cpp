#include "uuvtrack/actuation/thrust_allocation.h"

#include <fmt/format.h>

#include <Eigen/QR>
#include <cmath>
#include <stdexcept>

namespace uuvtrack {

namespace {

ThrustVector weights_of(const std::vector<Thruster>& thrusters) {
  ThrustVector w(static_cast<Eigen::Index>(thrusters.size()));
  for (size_t i = 0; i < thrusters.size(); ++i)
    w[static_cast<Eigen::Index>(i)] = thrusters[i].weight;
  return w;
}

// Minimum-norm least squares of a scaled 6 x k system: y = A^+ b, in fixed-capacity storage.
// The rank threshold is relative to the largest pivot, so that columns of very different
// scale (forces ~1, moments ~0.1) keep their rank.
using Cod = Eigen::CompleteOrthogonalDecomposition<ThrustMatrix>;

}  // namespace

ThrustAllocator::ThrustAllocator(const std::vector<Thruster>& thrusters, DofSet dofs)
    : ThrustAllocator(thrust_configuration_matrix(thrusters), thrust_min(thrusters),
                      thrust_max(thrusters), dofs, weights_of(thrusters)) {}

ThrustAllocator::ThrustAllocator(const ThrustMatrix& B, const ThrustVector& f_min,
                                 const ThrustVector& f_max, DofSet dofs,
                                 const ThrustVector& weights)
    : B_(B), f_min_(f_min), f_max_(f_max), dofs_(dofs), mask_(dofs.mask()) {
  const Eigen::Index n = B.cols();
  if (n < 1 || n > kMaxThrusters)
    throw std::invalid_argument(
        fmt::format("B has {} columns: expected 1 to {}", n, kMaxThrusters));
  if (f_min.size() != n || f_max.size() != n)
    throw std::invalid_argument("the thrust limits must have one entry per column of B");
  if (!B.allFinite()) throw std::invalid_argument("B is not finite");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(f_min[i] < f_max[i]))
      throw std::invalid_argument(
          fmt::format("thruster {}: f_min {} is not below f_max {}", i + 1, f_min[i], f_max[i]));
  ThrustVector w = weights.size() == 0 ? ThrustVector::Ones(n) : weights;
  if (w.size() != n) throw std::invalid_argument("the weights must have one entry per thruster");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(w[i] > 0 && std::isfinite(w[i])))
      throw std::invalid_argument(
          fmt::format("thruster {}: weight {} is not positive", i + 1, w[i]));
  w_inv_sqrt_ = w.cwiseSqrt().cwiseInverse();

  B_active_ = mask_.asDiagonal() * B_;
  const ThrustMatrix scaled = B_active_ * w_inv_sqrt_.asDiagonal();
  Cod cod(scaled);
  rank_ = static_cast<int>(cod.rank());
  // P = W^-1/2 (B_a W^-1/2)^+.
  const Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxThrusters, 6> pinv = cod.pseudoInverse();
  P_ = w_inv_sqrt_.asDiagonal() * pinv;
}

AllocationResult ThrustAllocator::finish(const Vec6& tau, AllocationResult r) const {
  int saturated = 0;
  for (Eigen::Index i = 0; i < r.f.size(); ++i) {
    r.f[i] = std::min(std::max(r.f[i], f_min_[i]), f_max_[i]);
    saturated += (r.f[i] == f_min_[i] || r.f[i] == f_max_[i]);
  }
  r.saturated = saturated;
  r.wrench = B_ * r.f;
  r.residual = mask_.cwiseProduct(tau - r.wrench);
  r.feasible = r.residual.norm() <= 1e-9 * (1.0 + mask_.cwiseProduct(tau).norm());
  return r;
}

AllocationResult ThrustAllocator::allocate_clamped(const Vec6& tau) const {
  AllocationResult r;
  r.f = P_ * tau;
  r.passes = 1;
  return finish(tau, r);
}

AllocationResult ThrustAllocator::allocate(const Vec6& tau) const {
  const Eigen::Index n = B_.cols();
  AllocationResult r;
  r.f = P_ * tau;
  r.passes = 1;
  const AllocationResult clamped = finish(tau, r);
  if (clamped.saturated == 0) return clamped;
  // free[i]: thruster i is still solved for; the others are fixed at a limit.
  Eigen::Matrix<bool, Eigen::Dynamic, 1, 0, kMaxThrusters, 1> free =
      Eigen::Matrix<bool, Eigen::Dynamic, 1, 0, kMaxThrusters, 1>::Constant(n, true);
  std::array<Eigen::Index, kMaxThrusters> index{};
  ThrustMatrix scaled;
  Cod cod;
  for (;;) {
    bool newly = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!free[i]) continue;
      if (r.f[i] > f_max_[i]) {
        r.f[i] = f_max_[i];
        free[i] = false;
        newly = true;
      } else if (r.f[i] < f_min_[i]) {
        r.f[i] = f_min_[i];
        free[i] = false;
        newly = true;
      }
    }
    if (!newly) break;
    // The wrench still wanted from the free thrusters.
    Vec6 remaining = mask_.cwiseProduct(tau);
    Eigen::Index k = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (free[i])
        index[static_cast<size_t>(k++)] = i;
      else
        remaining -= B_active_.col(i) * r.f[i];
    }
    if (k == 0) break;  // every thruster at a limit
    scaled.resize(6, k);
    for (Eigen::Index j = 0; j < k; ++j)
      scaled.col(j) =
          B_active_.col(index[static_cast<size_t>(j)]) * w_inv_sqrt_[index[static_cast<size_t>(j)]];
    cod.compute(scaled);
    const ThrustVector y = cod.solve(remaining);
    for (Eigen::Index j = 0; j < k; ++j) {
      const Eigen::Index i = index[static_cast<size_t>(j)];
      r.f[i] = w_inv_sqrt_[i] * y[j];
    }
    ++r.passes;
  }
  // Fixing every violator at once is a heuristic: in rare corners (several limits hit
  // together) it can leave a larger residual than the plain clamp. Keep the better of the two.
  AllocationResult redistributed = finish(tau, r);
  if (redistributed.residual.squaredNorm() > clamped.residual.squaredNorm()) {
    AllocationResult c = clamped;
    c.passes = redistributed.passes;
    return c;
  }
  return redistributed;
}

}  // namespace uuvtrack
