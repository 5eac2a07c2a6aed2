#include "uuvtrack/reference/path_common.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace uuvtrack {

RampedTime ramped_time(double t, double ramp) {
  t = std::max(t, 0.0);
  if (t >= ramp) return {t - 0.5 * ramp, 1.0, 0.0};  // also ramp == 0
  const double s = t / ramp;
  const double s2 = s * s;
  return {ramp * s2 * s * (1.0 - 0.5 * s), s2 * (3.0 - 2.0 * s), 6.0 * s * (1.0 - s) / ramp};
}

std::string describe_attitude(const PathAttitude& attitude) {
  const std::string heading = attitude.tangent_heading
                                  ? std::string("heading along the tangent")
                                  : fmt::format("heading {:g} rad", attitude.psi);
  return fmt::format("{}, pitch {:g} rad, roll {:g} rad", heading, attitude.theta, attitude.phi);
}

void require_parameter(bool ok, const char* what, const char* name, double value,
                       const char* expected) {
  if (!ok)
    throw std::invalid_argument(
        fmt::format("{}: {} = {:g}: expected {}", what, name, value, expected));
}

}  // namespace uuvtrack
