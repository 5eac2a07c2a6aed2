#pragma once
/// Fixed-size types, the DOF set, and the element-wise functions the paper uses.
///
/// Every vector of the model is a 6-vector in Fossen's order: pose eta = [x, y, z, phi, theta,
/// psi] (NED position, m; ZYX Euler angles, rad), velocity nu = [u, v, w, p, q, r] (body frame,
/// m/s and rad/s), force tau = [X, Y, Z, K, M, N] (N and N m). A vehicle moves in a DofSet: the
/// paper's AUV in five (roll removed), a fully actuated ROV in six. Components outside the set
/// are held at zero.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

namespace uuvtrack {

using Vec3 = Eigen::Matrix<double, 3, 1>;
using Mat3 = Eigen::Matrix<double, 3, 3>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

inline constexpr int kMaxDofs = 6;
/// Indices into the 6-vectors.
enum Dof : int { kX = 0, kY = 1, kZ = 2, kPhi = 3, kTheta = 4, kPsi = 5 };

inline constexpr std::array<std::string_view, kMaxDofs> kPoseNames{"x",   "y",     "z",
                                                                   "phi", "theta", "psi"};
inline constexpr std::array<std::string_view, kMaxDofs> kVelocityNames{"u", "v", "w",
                                                                       "p", "q", "r"};
inline constexpr std::array<std::string_view, kMaxDofs> kForceNames{"X", "Y", "Z", "K", "M", "N"};

inline constexpr double kPi = 3.14159265358979323846;
/// Standard gravity, m/s^2 (the value Fossen's MSS and PythonVehicleSimulator use).
inline constexpr double kGravity = 9.81;
/// A quiet NaN: "no value" in a statistic or a log column.
inline constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// True for the rotational DOFs phi, theta, psi.
inline constexpr bool is_angle(int dof) { return dof >= kPhi; }

/// The DOFs a vehicle moves in, in Fossen's order. Small and copyable; iterate with
/// `for (int i : dofs)`.
class DofSet {
 public:
  /// All six.
  static constexpr DofSet all() { return DofSet(0b111111); }
  /// The paper's five: x, y, z, theta, psi (roll removed).
  static constexpr DofSet paper() { return DofSet(0b110111); }
  /// From a bit mask (bit i set: DOF i active).
  static constexpr DofSet from_bits(unsigned bits) { return DofSet(bits & 0b111111u); }

  constexpr int size() const { return size_; }
  constexpr bool contains(int dof) const { return (bits_ >> dof) & 1u; }
  constexpr unsigned bits() const { return bits_; }
  /// The k-th active DOF (0 <= k < size()).
  constexpr int operator[](int k) const { return index_[static_cast<size_t>(k)]; }
  const int* begin() const { return index_.data(); }
  const int* end() const { return index_.data() + size_; }
  /// 1 for an active DOF, 0 otherwise.
  Vec6 mask() const {
    Vec6 m;
    for (int i = 0; i < kMaxDofs; ++i) m[i] = contains(i) ? 1.0 : 0.0;
    return m;
  }
  constexpr bool operator==(const DofSet& other) const { return bits_ == other.bits_; }

 private:
  constexpr explicit DofSet(unsigned bits) : bits_(bits) {
    for (int i = 0; i < kMaxDofs; ++i)
      if ((bits >> i) & 1u) index_[static_cast<size_t>(size_++)] = i;
  }
  unsigned bits_ = 0;
  int size_ = 0;
  std::array<int, kMaxDofs> index_{};
};

// Version 0.1's 5-DOF types [x, y, z, theta, psi], until every file has moved to the 6-vectors.
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Vec10 = Eigen::Matrix<double, 10, 1>;
inline constexpr int kDofs = 5;
inline constexpr std::array<std::string_view, kDofs> kPoseNames5{"x", "y", "z", "theta", "psi"};
inline constexpr std::array<std::string_view, kDofs> kVelocityNames5{"u", "v", "w", "q", "r"};

/// sign(x) as in Eq. 24: 1, 0 or -1.
inline double sign(double x) { return (x > 0.0) - (x < 0.0); }

/// sig^a(x) = |x|^a sign(x), the real odd power (defined for negative x, unlike pow).
inline double sig(double x, double a) { return std::pow(std::abs(x), a) * sign(x); }

/// An angle wrapped to (-pi, pi], rad. Angles already inside are returned unchanged (bit for
/// bit), so wrapping costs nothing on the paper's small errors.
inline double wrap_to_pi(double angle) {
  if (angle > -kPi && angle <= kPi) return angle;
  double a = std::remainder(angle, 2.0 * kPi);  // [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace uuvtrack
