#include "uuvtrack/actuation/fin.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace uuvtrack {

namespace {

std::string fin_label(const FinParams& p) { return fmt::format("fin '{}'", p.name); }

void require(bool ok, const FinParams& p, const char* field, const std::string& value,
             const char* expected) {
  if (!ok)
    throw std::invalid_argument(
        fmt::format("{}: {} = {}: expected {}", fin_label(p), field, value, expected));
}

std::string show(double x) { return fmt::format("{}", x); }
std::string show(const Vec3& v) { return fmt::format("[{}, {}, {}]", v[0], v[1], v[2]); }

// Validates before the actuator's own checks, so the message names the fin's fields.
const FinParams& checked(const FinParams& p, double rho) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  require(positive(rho), p, "rho", show(rho), "a finite density > 0 (kg/m^3)");
  require(p.position.allFinite(), p, "position", show(p.position), "finite (m)");
  require(p.axis.allFinite() && std::abs(p.axis.norm() - 1.0) <= 1e-9, p, "axis", show(p.axis),
          "a unit vector");
  require(std::abs(p.axis[0]) <= 1e-9, p, "axis", show(p.axis),
          "perpendicular to the body x axis (the fin's chord), axis[0] = 0");
  require(positive(p.area), p, "area", show(p.area), "> 0 (m^2)");
  require(positive(p.lift_slope), p, "lift_slope", show(p.lift_slope), "> 0 (1/rad)");
  require(positive(p.max_deflection) && p.max_deflection < kPi / 2, p, "max_deflection",
          show(p.max_deflection), "in (0, pi/2) rad");
  require(positive(p.time_constant), p, "time_constant", show(p.time_constant), "> 0 (s)");
  return p;
}

}  // namespace

Fin::Fin(const FinParams& params, double rho)
    : params_(checked(params, rho)),
      actuator_(fin_label(params).c_str(), params.max_deflection, params.time_constant),
      lift_direction_(params.axis.cross(Vec3::UnitX())),
      half_rho_area_slope_(0.5 * rho * params.area * params.lift_slope) {}

double Fin::flow_speed_squared(const Vec3& v_r) const {
  // The projection onto the fin's plane, exact for an axis along y or z (PVS's u^2 + v^2).
  return (v_r - params_.axis.dot(v_r) * params_.axis).squaredNorm();
}

Vec6 Fin::force(const Vec3& v_r, double delta) const {
  const double d = actuator_.saturate(delta);
  const double q = half_rho_area_slope_ * flow_speed_squared(v_r);  // N/rad
  const Vec3 F = q * d * lift_direction_ - q * d * d * Vec3::UnitX();
  Vec6 tau;
  tau << F, params_.position.cross(F);
  return tau;
}

Vec6 Fin::force_per_deflection(const Vec3& v_r, double delta) const {
  Vec6 dtau = Vec6::Zero();
  if (std::abs(delta) >= params_.max_deflection) return dtau;
  const double q = half_rho_area_slope_ * flow_speed_squared(v_r);
  const Vec3 dF = q * lift_direction_ - 2.0 * q * delta * Vec3::UnitX();
  dtau << dF, params_.position.cross(dF);
  return dtau;
}

}  // namespace uuvtrack
