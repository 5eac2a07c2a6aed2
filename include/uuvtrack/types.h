#pragma once
/// Fixed-size types and the element-wise power functions the paper uses.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string_view>

namespace uuvtrack {

/// 5-DOF vectors: pose eta = [x, y, z, theta, psi], velocity nu = [u, v, w, q, r],
/// forces tau = [X, Y, Z, M, N]. Always in this order.
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Vec10 = Eigen::Matrix<double, 10, 1>;

inline constexpr int kDofs = 5;
inline constexpr std::array<std::string_view, kDofs> kPoseNames{"x", "y", "z", "theta", "psi"};
inline constexpr std::array<std::string_view, kDofs> kVelocityNames{"u", "v", "w", "q", "r"};

/// sign(x) as in Eq. 24: 1, 0 or -1.
inline double sign(double x) { return (x > 0.0) - (x < 0.0); }

/// sig^a(x) = |x|^a sign(x), the real odd power (defined for negative x, unlike pow).
inline double sig(double x, double a) { return std::pow(std::abs(x), a) * sign(x); }

}  // namespace uuvtrack
