#include "uuvtrack/actuation/first_order_actuator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace uuvtrack {

namespace {
void require_positive(const char* what, const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(
        fmt::format("{}: {} = {}: expected a finite number > 0", what, name, value));
}
}  // namespace

FirstOrderActuator::FirstOrderActuator(const char* what, double max_magnitude, double time_constant)
    : max_magnitude_(max_magnitude), time_constant_(time_constant) {
  require_positive(what, "max", max_magnitude);
  require_positive(what, "time_constant", time_constant);
}

double FirstOrderActuator::saturate(double x) const {
  return std::clamp(x, -max_magnitude_, max_magnitude_);
}

double FirstOrderActuator::rate(double state, double command) const {
  return (saturate(command) - saturate(state)) / time_constant_;
}

double FirstOrderActuator::step_exact(double state, double command, double h) const {
  const double target = saturate(command);
  return target + (state - target) * std::exp(-h / time_constant_);
}

}  // namespace uuvtrack
