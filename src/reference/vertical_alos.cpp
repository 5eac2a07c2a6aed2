#include "uuvtrack/reference/vertical_alos.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace uuvtrack {

VerticalAlos::VerticalAlos(const VerticalAlosParams& params) : params_(params) {
  const auto check = [](bool ok, const char* name, double value, const char* expected) {
    if (!ok)
      throw std::invalid_argument(
          fmt::format("ALOS 3-D guidance: {} = {}: expected {}", name, value, expected));
  };
  check(std::isfinite(params_.lookahead) && params_.lookahead > 0, "vertical_lookahead",
        params_.lookahead, "> 0 (m)");
  check(std::isfinite(params_.gain) && params_.gain >= 0, "vertical_gain", params_.gain,
        ">= 0 (rad/(m s))");
  check(params_.max_estimate > 0, "max_estimate", params_.max_estimate, "> 0 (rad)");
}

VerticalAlosOutput VerticalAlos::update(const Vec3& from, const Vec3& to, const Vec3& p,
                                        double along, double h) {
  VerticalAlosOutput out;
  out.path_angle = std::atan2(-(to[2] - from[2]), (to - from).head<2>().norm());
  out.vertical_track =
      std::sin(out.path_angle) * along + std::cos(out.path_angle) * (p[2] - from[2]);
  const double Delta = params_.lookahead, z_e = out.vertical_track;
  out.theta_ref = out.path_angle + alpha_hat_ + std::atan(z_e / Delta);
  out.crab_angle = alpha_hat_;
  if (!alos_update_stops(alpha_hat_, z_e, params_.max_estimate))
    alpha_hat_ += h * params_.gain * Delta * z_e / std::hypot(Delta, z_e);
  return out;
}

}  // namespace uuvtrack
