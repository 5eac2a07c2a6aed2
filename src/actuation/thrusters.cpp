#include "uuvtrack/actuation/thrusters.h"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace uuvtrack {

ThrustCurve::ThrustCurve(const std::vector<double>& coefficients, double command_min,
                         double command_max)
    : command_min_(command_min), command_max_(command_max) {
  if (coefficients.empty() || coefficients.size() > static_cast<size_t>(kMaxCurveCoefficients))
    throw std::invalid_argument(fmt::format("a thrust curve has 1 to {} coefficients, not {}",
                                            kMaxCurveCoefficients, coefficients.size()));
  for (double c : coefficients)
    if (!std::isfinite(c)) throw std::invalid_argument("a thrust curve coefficient is not finite");
  if (!(std::isfinite(command_min) && std::isfinite(command_max) && command_min < command_max))
    throw std::invalid_argument(
        fmt::format("a thrust curve's command range [{}, {}] must be finite and not empty",
                    command_min, command_max));
  size_ = static_cast<int>(coefficients.size());
  for (int k = 0; k < size_; ++k) c_[static_cast<size_t>(k)] = coefficients[static_cast<size_t>(k)];
  // Strictly increasing on a fine grid: one command per force, and bisection finds it.
  constexpr int kPoints = 2000;
  double previous = force(command_min_);
  for (int i = 1; i <= kPoints; ++i) {
    const double u = command_min_ + (command_max_ - command_min_) * i / kPoints;
    const double f = force(u);
    if (!(f > previous))
      throw std::invalid_argument(fmt::format(
          "the thrust curve does not increase at command {:.4g} (F = {:.6g} N after {:.6g} N): "
          "restrict the command range to where it increases",
          u, f, previous));
    previous = f;
  }
}

double ThrustCurve::force(double command) const {
  double f = 0.0;  // Horner
  for (int k = size_ - 1; k >= 0; --k) f = f * command + c_[static_cast<size_t>(k)];
  return f;
}

double ThrustCurve::command(double f) const {
  if (f <= force_min()) return command_min_;
  if (f >= force_max()) return command_max_;
  double lo = command_min_, hi = command_max_;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) < f ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Vec6 Thruster::unit_wrench() const {
  Vec6 w;
  w.head<3>() = direction;
  w.tail<3>() = r.cross(direction);
  return w;
}

void check_thrusters(const std::vector<Thruster>& thrusters) {
  if (thrusters.empty()) throw std::invalid_argument("a thruster list needs at least one thruster");
  if (thrusters.size() > static_cast<size_t>(kMaxThrusters))
    throw std::invalid_argument(
        fmt::format("{} thrusters: at most {} are supported", thrusters.size(), kMaxThrusters));
  for (size_t i = 0; i < thrusters.size(); ++i) {
    const Thruster& t = thrusters[i];
    const std::string who = fmt::format("thruster {} ('{}')", i + 1, t.name);
    if (!t.r.allFinite()) throw std::invalid_argument(who + ": position not finite");
    if (!t.direction.allFinite() || std::abs(t.direction.norm() - 1.0) > 1e-9)
      throw std::invalid_argument(who + ": direction is not a unit vector");
    if (!(std::isfinite(t.f_min) && std::isfinite(t.f_max) && t.f_min < t.f_max))
      throw std::invalid_argument(fmt::format(
          "{}: limits [{}, {}] N: expected finite f_min < f_max", who, t.f_min, t.f_max));
    if (!(t.weight > 0 && std::isfinite(t.weight)))
      throw std::invalid_argument(who + ": allocation weight must be positive");
    if (t.time_constant && !(*t.time_constant > 0 && std::isfinite(*t.time_constant)))
      throw std::invalid_argument(who + ": time constant must be positive");
    if (t.rate_limit && !(*t.rate_limit > 0 && std::isfinite(*t.rate_limit)))
      throw std::invalid_argument(who + ": rate limit must be positive");
  }
}

ThrustMatrix thrust_configuration_matrix(const std::vector<Thruster>& thrusters) {
  check_thrusters(thrusters);
  ThrustMatrix B(6, static_cast<Eigen::Index>(thrusters.size()));
  for (size_t i = 0; i < thrusters.size(); ++i)
    B.col(static_cast<Eigen::Index>(i)) = thrusters[i].unit_wrench();
  return B;
}

ThrustVector thrust_min(const std::vector<Thruster>& thrusters) {
  ThrustVector f(static_cast<Eigen::Index>(thrusters.size()));
  for (size_t i = 0; i < thrusters.size(); ++i)
    f[static_cast<Eigen::Index>(i)] = thrusters[i].f_min;
  return f;
}

ThrustVector thrust_max(const std::vector<Thruster>& thrusters) {
  ThrustVector f(static_cast<Eigen::Index>(thrusters.size()));
  for (size_t i = 0; i < thrusters.size(); ++i)
    f[static_cast<Eigen::Index>(i)] = thrusters[i].f_max;
  return f;
}

}  // namespace uuvtrack
