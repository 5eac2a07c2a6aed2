#include "uuvtrack/actuation/thruster_dynamics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace uuvtrack {

ThrusterDynamics::ThrusterDynamics(const std::vector<Thruster>& thrusters) {
  check_thrusters(thrusters);
  const auto n = static_cast<Eigen::Index>(thrusters.size());
  f_min_ = thrust_min(thrusters);
  f_max_ = thrust_max(thrusters);
  time_constant_.resize(n);
  rate_limit_.resize(n);
  lag_gain_ = ThrustVector::Ones(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Thruster& t = thrusters[static_cast<size_t>(i)];
    time_constant_[i] = t.time_constant.value_or(0.0);
    rate_limit_[i] = t.rate_limit.value_or(std::numeric_limits<double>::infinity());
  }
  reset(ThrustVector::Zero(n));
}

void ThrusterDynamics::reset(const ThrustVector& f) {
  if (f.size() != f_min_.size())
    throw std::invalid_argument("ThrusterDynamics::reset: one force per thruster expected");
  f_ = f.cwiseMax(f_min_).cwiseMin(f_max_);
}

const ThrustVector& ThrusterDynamics::step(const ThrustVector& f_cmd, double h) {
  if (h != last_h_) {
    for (Eigen::Index i = 0; i < f_.size(); ++i)
      lag_gain_[i] = time_constant_[i] > 0 ? -std::expm1(-h / time_constant_[i]) : 1.0;
    last_h_ = h;
  }
  for (Eigen::Index i = 0; i < f_.size(); ++i) {
    const double target = std::clamp(f_cmd[i], f_min_[i], f_max_[i]);
    const double change = lag_gain_[i] == 1.0 ? target - f_[i] : lag_gain_[i] * (target - f_[i]);
    const double bound = rate_limit_[i] * h;
    f_[i] = std::clamp(f_[i] + std::clamp(change, -bound, bound), f_min_[i], f_max_[i]);
  }
  return f_;
}

}  // namespace uuvtrack
