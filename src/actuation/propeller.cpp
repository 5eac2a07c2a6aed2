#include "uuvtrack/actuation/propeller.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace uuvtrack {

namespace {

constexpr double kSecondsPerMinute = 60.0;

void require(bool ok, const char* field, double value, const char* expected) {
  if (!ok)
    throw std::invalid_argument(
        fmt::format("propeller: {} = {}: expected {}", field, value, expected));
}

const PropellerParams& checked(const PropellerParams& p, double rho) {
  const auto finite = [](double x) { return std::isfinite(x); };
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  const auto fraction = [](double x) { return std::isfinite(x) && x >= 0.0 && x < 1.0; };
  require(positive(rho), "rho", rho, "a finite density > 0 (kg/m^3)");
  require(positive(p.diameter), "diameter", p.diameter, "> 0 (m)");
  require(positive(p.kt0), "kt0", p.kt0, "> 0 (the bollard-pull thrust coefficient)");
  require(finite(p.kt_slope), "kt_slope", p.kt_slope, "finite");
  require(finite(p.kq0) && p.kq0 >= 0.0, "kq0", p.kq0, ">= 0");
  require(finite(p.kq_slope), "kq_slope", p.kq_slope, "finite");
  require(fraction(p.wake_fraction), "wake_fraction", p.wake_fraction, "in [0, 1)");
  require(fraction(p.thrust_deduction), "thrust_deduction", p.thrust_deduction, "in [0, 1)");
  require(finite(p.roll_moment_factor), "roll_moment_factor", p.roll_moment_factor, "finite");
  require(positive(p.max_rpm), "max_rpm", p.max_rpm, "> 0 (rpm)");
  require(positive(p.time_constant), "time_constant", p.time_constant, "> 0 (s)");
  return p;
}

}  // namespace

Propeller::Propeller(const PropellerParams& params, double rho)
    : params_(checked(params, rho)),
      actuator_("propeller", params.max_rpm, params.time_constant),
      rho_(rho) {}

double Propeller::coefficient_law(double n_rpm, double speed, double k0, double slope,
                                  double d_power) const {
  const double n = actuator_.saturate(n_rpm) / kSecondsPerMinute;  // rps
  const double D = params_.diameter;
  const double scale = rho_ * std::pow(D, d_power);
  if (n > 0.0) {
    const double advance_speed = (1.0 - params_.wake_fraction) * speed;  // m/s
    return scale * (k0 * n * std::abs(n) + slope * (advance_speed / D) * std::abs(n));
  }
  return scale * k0 * n * std::abs(n);
}

double Propeller::thrust(double n_rpm, double speed) const {
  return coefficient_law(n_rpm, speed, params_.kt0, params_.kt_slope, 4.0);
}

double Propeller::torque(double n_rpm, double speed) const {
  return coefficient_law(n_rpm, speed, params_.kq0, params_.kq_slope, 5.0);
}

Vec6 Propeller::force(double n_rpm, double speed) const {
  Vec6 tau = Vec6::Zero();
  tau[kX] = (1.0 - params_.thrust_deduction) * thrust(n_rpm, speed);
  tau[kPhi] = params_.roll_moment_factor * torque(n_rpm, speed);
  return tau;
}

double Propeller::surge_force_per_rpm(double n_rpm, double speed) const {
  if (std::abs(n_rpm) >= params_.max_rpm) return 0.0;
  const double n = n_rpm / kSecondsPerMinute;
  const double D = params_.diameter;
  const double scale = (1.0 - params_.thrust_deduction) * rho_ * std::pow(D, 4.0);
  // d/dn of K0 n|n| is 2 K0 |n|; of K' (V_a/D) |n| (n > 0) is K' V_a / D. Per rpm: / 60.
  double per_rps = 2.0 * params_.kt0 * std::abs(n);
  if (n > 0.0) per_rps += params_.kt_slope * (1.0 - params_.wake_fraction) * speed / D;
  return scale * per_rps / kSecondsPerMinute;
}

double Propeller::rpm_for_surge_force(double surge_force, double speed) const {
  const double D = params_.diameter;
  // c = X / ((1 - t) rho D^4): the thrust coefficient law's value, 1/s^2.
  const double c = surge_force / ((1.0 - params_.thrust_deduction) * rho_ * std::pow(D, 4.0));
  const double a = params_.kt0;
  double n = 0.0;  // rps
  if (c > 0.0) {
    // a n^2 + b n = c with b = K_T' V_a / D, n > 0: the larger root (-b + sqrt(b^2 + 4ac))
    // / 2a, in the form 2c / (sqrt(b^2 + 4ac) + b) when b > 0, where the first would cancel.
    const double b = params_.kt_slope * (1.0 - params_.wake_fraction) * speed / D;
    const double root = std::sqrt(b * b + 4.0 * a * c);
    n = b <= 0.0 ? (root - b) / (2.0 * a) : 2.0 * c / (root + b);
  } else if (c < 0.0) {
    n = -std::sqrt(-c / a);  // reversing: -a n^2 = c
  }
  return n * kSecondsPerMinute;
}

}  // namespace uuvtrack
