#include "uuvtrack/reference/helix_trajectory.h"

#include <fmt/format.h>

#include <cmath>

namespace uuvtrack {

HelixTrajectory::HelixTrajectory(const HelixParameters& parameters) : p_(parameters) {
  const char* what = "helix";
  require_parameter(p_.center.allFinite(), what, "center (one coordinate)", p_.center.sum(),
                    "finite numbers (m)");
  require_parameter(std::isfinite(p_.radius) && p_.radius > 0, what, "radius", p_.radius, "> 0 m");
  require_parameter(std::isfinite(p_.period) && p_.period > 0, what, "period", p_.period, "> 0 s");
  require_parameter(std::isfinite(p_.vertical_speed), what, "vertical_speed", p_.vertical_speed,
                    "a finite speed (m/s)");
  require_parameter(std::isfinite(p_.start_phase), what, "start_phase", p_.start_phase,
                    "a finite angle (rad)");
  require_parameter(std::isfinite(p_.ramp) && p_.ramp >= 0, what, "ramp", p_.ramp, ">= 0 s");
  require_parameter(std::isfinite(p_.attitude.psi) && std::isfinite(p_.attitude.theta) && std::isfinite(p_.attitude.phi),
                    what, "attitude angle", p_.attitude.psi + p_.attitude.theta + p_.attitude.phi,
                    "finite angles (rad)");
  const double sigma = turn_sign(p_.turn);
  omega_ = sigma * 2.0 * kPi / p_.period;
  const double psi0 = p_.start_phase + sigma * 0.5 * kPi;
  psi_offset_ = sigma * 0.5 * kPi + (wrap_to_pi(psi0) - psi0);
}

ReferenceSample HelixTrajectory::at(double t) const {
  const RampedTime r = ramped_time(t, p_.ramp);
  const double theta = p_.start_phase + omega_ * r.tau;
  const double theta_dot = omega_ * r.tau_dot;
  const double theta_ddot = omega_ * r.tau_ddot;
  const double c = std::cos(theta), s = std::sin(theta), R = p_.radius;

  ReferenceSample out;
  out.eta_d[kX] = p_.center.x() + R * c;
  out.eta_d[kY] = p_.center.y() + R * s;
  out.eta_d[kZ] = p_.center.z() + p_.vertical_speed * r.tau;
  out.eta_d_dot[kX] = -R * s * theta_dot;
  out.eta_d_dot[kY] = R * c * theta_dot;
  out.eta_d_dot[kZ] = p_.vertical_speed * r.tau_dot;
  out.eta_d_ddot[kX] = -R * (c * theta_dot * theta_dot + s * theta_ddot);
  out.eta_d_ddot[kY] = R * (-s * theta_dot * theta_dot + c * theta_ddot);
  out.eta_d_ddot[kZ] = p_.vertical_speed * r.tau_ddot;

  out.eta_d[kPhi] = p_.attitude.phi;
  out.eta_d[kTheta] = p_.attitude.theta;
  if (p_.attitude.tangent_heading) {
    out.eta_d[kPsi] = theta + psi_offset_;
    out.eta_d_dot[kPsi] = theta_dot;
    out.eta_d_ddot[kPsi] = theta_ddot;
  } else {
    out.eta_d[kPsi] = p_.attitude.psi;
  }
  return out;
}

std::string HelixTrajectory::describe() const {
  const bool circle = p_.vertical_speed == 0;
  const std::string dive =
      circle ? "" : fmt::format(", vertical speed {:g} m/s (down)", p_.vertical_speed);
  return fmt::format(
      "{}: centre [{:g}, {:g}, {:g}] m, radius {:g} m, period {:g} s, {}{}, start phase {:g} "
      "rad, ramp {:g} s, {}",
      circle ? "circle" : "helix", p_.center.x(), p_.center.y(), p_.center.z(), p_.radius,
      p_.period, p_.turn == Turn::kClockwise ? "clockwise" : "counterclockwise", dive,
      p_.start_phase, p_.ramp, describe_attitude(p_.attitude));
}

double HelixTrajectory::period_for_speed(double radius, double vertical_speed, double speed) {
  require_parameter(std::isfinite(radius) && radius > 0, "helix", "radius", radius, "> 0 m");
  require_parameter(std::isfinite(speed) && std::isfinite(vertical_speed) && speed > std::abs(vertical_speed),
                    "helix", "speed", speed, "a speed above |vertical_speed| (m/s)");
  const double horizontal = std::sqrt(speed * speed - vertical_speed * vertical_speed);
  return 2.0 * kPi * radius / horizontal;
}

}  // namespace uuvtrack
