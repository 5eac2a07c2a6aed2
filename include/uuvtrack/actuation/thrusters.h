#pragma once
/// Thrusters: where each one sits on the body, which way it pushes, what force it can give,
/// and the thrust configuration matrix B that maps the thruster forces f (N) to the body
/// wrench tau = B f (N, N m), Fossen (2021), Handbook of Marine Craft Hydrodynamics and Motion
/// Control, 2nd ed., ch. 11.2 (column i is [d_i; r_i x d_i]).
///
/// Everything has a fixed capacity (kMaxThrusters): nothing here allocates once built.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

inline constexpr int kMaxThrusters = 16;
inline constexpr int kMaxCurveCoefficients = 12;

/// One force per thruster (N), at most kMaxThrusters, stored inline (no heap).
using ThrustVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxThrusters, 1>;
/// The thrust configuration matrix B, 6 x n, stored inline.
using ThrustMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxThrusters>;

/// A thrust curve: the static map from a thruster's command u (e.g. a normalised ESC input in
/// [-1, 1], dimensionless) to its force F(u) = sum_k c_k u^k (N), e.g. the T200's odd
/// polynomial in the normalised voltage fitted by von Benzon et al. (2022), JMSE 10(12):1898.
/// It must increase strictly over [command_min, command_max], so that each force has one
/// command (that T200 fit increases on about [-0.97, 0.97]).
class ThrustCurve {
 public:
  ThrustCurve() = default;
  /// `coefficients` c_0, c_1, ... (N per unit command^k; at most kMaxCurveCoefficients), on
  /// the command range [command_min, command_max]. Throws std::invalid_argument when the range
  /// is empty or the curve does not increase strictly over it (checked on 2001 points).
  ThrustCurve(const std::vector<double>& coefficients, double command_min, double command_max);

  /// F(u), N, for any u (not clamped).
  double force(double command) const;
  /// The command u in [command_min, command_max] whose force is closest to `force` (N):
  /// F^-1(force), clamped to the range. Bisection, 60 halvings (about 1e-18 of the range).
  double command(double force) const;
  /// F(command_min), F(command_max): the forces the curve can give, N.
  double force_min() const { return force(command_min_); }
  double force_max() const { return force(command_max_); }
  double command_min() const { return command_min_; }
  double command_max() const { return command_max_; }
  int size() const { return size_; }
  double coefficient(int k) const { return c_[static_cast<size_t>(k)]; }

 private:
  std::array<double, kMaxCurveCoefficients> c_{};
  int size_ = 0;
  double command_min_ = -1.0;
  double command_max_ = 1.0;
};

/// One thruster. Positions and directions are in the body frame (x forward, y starboard,
/// z down, origin at the CO of the vehicle model).
struct Thruster {
  std::string name;                     ///< for logs: the column f_<name>
  Vec3 r = Vec3::Zero();                ///< position, m
  Vec3 direction = Vec3::UnitX();       ///< direction of positive thrust, a unit vector
  double f_min = -1.0;                  ///< most negative force, N
  double f_max = 1.0;                   ///< most positive force, N (f_min < f_max)
  double weight = 1.0;                  ///< allocation weight w_i (> 0, dimensionless): a larger
                                        ///< weight makes the thruster cost more (W = diag(w))
  std::optional<double> time_constant;  ///< first-order lag T, s (none: instantaneous)
  std::optional<double> rate_limit;     ///< |df/dt| bound, N/s (none: unbounded)
  std::optional<ThrustCurve> curve;     ///< command -> force (none: the command is the force)

  /// The wrench of a unit force: [d; r x d] (N per N, N m per N).
  Vec6 unit_wrench() const;
};

/// Throws std::invalid_argument naming the thruster when the list is empty or too long, a
/// direction is not a unit vector (to 1e-9), a limit is not finite, or f_min >= f_max, or a
/// time constant, rate limit or weight is not positive.
void check_thrusters(const std::vector<Thruster>& thrusters);

/// B = [d_1 ... d_n; r_1 x d_1 ... r_n x d_n] (6 x n), Fossen (2021) ch. 11.2 with the
/// force coefficient matrix K = I (each thruster's input is its force). Checks the list first.
ThrustMatrix thrust_configuration_matrix(const std::vector<Thruster>& thrusters);

/// The limits of each thruster, N.
ThrustVector thrust_min(const std::vector<Thruster>& thrusters);
ThrustVector thrust_max(const std::vector<Thruster>& thrusters);

}  // namespace uuvtrack
