#pragma once
/// Small rotation helpers for the navigation sensors and the ESKF: the ZYX Euler rotation
/// R(phi, theta, psi) (body to NED), its inverse, the skew matrix and the rotation vector's
/// exponential. Angles in rad.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// S(v) with S(v) w = v x w.
inline Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

/// R = Rz(psi) Ry(theta) Rx(phi): body to NED.
inline Mat3 rotation_zyx(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(psi, Vec3::UnitZ()) * Eigen::AngleAxisd(theta, Vec3::UnitY()) *
          Eigen::AngleAxisd(phi, Vec3::UnitX()))
      .toRotationMatrix();
}

/// The ZYX Euler angles [phi, theta, psi] of R (theta in [-pi/2, pi/2]).
inline Vec3 euler_zyx(const Mat3& R) {
  const double theta = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
  return Vec3(std::atan2(R(2, 1), R(2, 2)), theta, std::atan2(R(1, 0), R(0, 0)));
}

/// The unit quaternion of the rotation vector a (rad): exp(a/2).
inline Eigen::Quaterniond quaternion_of_rotation_vector(const Vec3& a) {
  const double angle = a.norm();
  if (angle < 1e-12) return Eigen::Quaterniond(1.0, 0.5 * a.x(), 0.5 * a.y(), 0.5 * a.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, a / angle));
}

/// The rotation vector of a unit quaternion (rad), the shorter way round.
inline Vec3 rotation_vector_of(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.w() < 0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis();
}

}  // namespace uuvtrack
