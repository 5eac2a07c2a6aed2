#include "uuvtrack/reference/lemniscate_trajectory.h"

#include <fmt/format.h>

#include <cmath>

namespace uuvtrack {

namespace {

/// The curve in its own axes and its derivatives with respect to theta, up to the third.
struct LocalCurve {
  double x[4];
  double y[4];
};

LocalCurve local_curve(double a, double sigma, double theta) {
  const double s1 = std::sin(theta), c1 = std::cos(theta);
  const double s2 = std::sin(2.0 * theta), c2 = std::cos(2.0 * theta);
  return {{a * s1, a * c1, -a * s1, -a * c1},
          {-sigma * 0.5 * a * s2, -sigma * a * c2, sigma * 2.0 * a * s2, sigma * 4.0 * a * c2}};
}

}  // namespace

LemniscateTrajectory::LemniscateTrajectory(const LemniscateParameters& parameters)
    : p_(parameters) {
  const char* what = "lemniscate";
  require_parameter(p_.center.allFinite(), what, "center (one coordinate)", p_.center.sum(),
                    "finite numbers (m)");
  require_parameter(std::isfinite(p_.size) && p_.size > 0, what, "size", p_.size, "> 0 m");
  require_parameter(std::isfinite(p_.period) && p_.period > 0, what, "period", p_.period, "> 0 s");
  require_parameter(std::isfinite(p_.orientation), what, "orientation", p_.orientation,
                    "a finite angle (rad)");
  require_parameter(std::isfinite(p_.start_phase), what, "start_phase", p_.start_phase,
                    "a finite angle (rad)");
  require_parameter(std::isfinite(p_.ramp) && p_.ramp >= 0, what, "ramp", p_.ramp, ">= 0 s");
  require_parameter(std::isfinite(p_.attitude.psi) && std::isfinite(p_.attitude.theta) && std::isfinite(p_.attitude.phi),
                    what, "attitude angle", p_.attitude.psi + p_.attitude.theta + p_.attitude.phi,
                    "finite angles (rad)");
  omega_ = 2.0 * kPi / p_.period;
  // The branch of atan2 is centred on the direction the tangent never takes plus pi, i.e. on
  // pi - sigma pi / 2 in the lemniscate's axes; at(0) then decides the whole turns.
  psi_offset_ = 0.0;
  if (p_.attitude.tangent_heading) {
    const double psi0 = at(0.0).eta_d[kPsi];
    psi_offset_ = wrap_to_pi(psi0) - psi0;
  }
}

ReferenceSample LemniscateTrajectory::at(double t) const {
  const RampedTime r = ramped_time(t, p_.ramp);
  const double theta = p_.start_phase + omega_ * r.tau;
  const double theta_dot = omega_ * r.tau_dot;
  const double theta_ddot = omega_ * r.tau_ddot;
  const double sigma = turn_sign(p_.turn);
  const LocalCurve l = local_curve(p_.size, sigma, theta);
  const double cb = std::cos(p_.orientation), sb = std::sin(p_.orientation);

  ReferenceSample out;
  // d/dt f(theta) = f' theta_dot;  d2/dt2 f(theta) = f'' theta_dot^2 + f' theta_ddot.
  const double xl[3] = {l.x[0], l.x[1] * theta_dot,
                        l.x[2] * theta_dot * theta_dot + l.x[1] * theta_ddot};
  const double yl[3] = {l.y[0], l.y[1] * theta_dot,
                        l.y[2] * theta_dot * theta_dot + l.y[1] * theta_ddot};
  Vec6* rows[3] = {&out.eta_d, &out.eta_d_dot, &out.eta_d_ddot};
  for (int k = 0; k < 3; ++k) {
    (*rows[k])[kX] = cb * xl[k] - sb * yl[k];
    (*rows[k])[kY] = sb * xl[k] + cb * yl[k];
  }
  out.eta_d[kX] += p_.center.x();
  out.eta_d[kY] += p_.center.y();
  out.eta_d[kZ] = p_.center.z();

  out.eta_d[kPhi] = p_.attitude.phi;
  out.eta_d[kTheta] = p_.attitude.theta;
  if (!p_.attitude.tangent_heading) {
    out.eta_d[kPsi] = p_.attitude.psi;
    return out;
  }
  const double c = kPi - sigma * 0.5 * kPi;  // centre of the atan2 branch, lemniscate axes
  const double dx = l.x[1], dy = l.y[1];
  const double along = dx * std::cos(c) + dy * std::sin(c);
  const double across = -dx * std::sin(c) + dy * std::cos(c);
  const double n = l.x[1] * l.y[2] - l.y[1] * l.x[2];  // x' y'' - y' x''
  const double d = dx * dx + dy * dy;                  // never 0 on this curve
  const double n1 = l.x[1] * l.y[3] - l.y[1] * l.x[3];
  const double d1 = 2.0 * (l.x[1] * l.x[2] + l.y[1] * l.y[2]);
  const double psi_theta = n / d;
  const double psi_theta2 = (n1 * d - n * d1) / (d * d);
  out.eta_d[kPsi] = p_.orientation + c + std::atan2(across, along) + psi_offset_;
  out.eta_d_dot[kPsi] = psi_theta * theta_dot;
  out.eta_d_ddot[kPsi] = psi_theta2 * theta_dot * theta_dot + psi_theta * theta_ddot;
  return out;
}

std::string LemniscateTrajectory::describe() const {
  return fmt::format(
      "lemniscate of Gerono: centre [{:g}, {:g}, {:g}] m, size {:g} m, period {:g} s, "
      "orientation {:g} rad, first lobe {}, start phase {:g} rad, ramp {:g} s, {}",
      p_.center.x(), p_.center.y(), p_.center.z(), p_.size, p_.period, p_.orientation,
      p_.turn == Turn::kClockwise ? "clockwise" : "counterclockwise", p_.start_phase, p_.ramp,
      describe_attitude(p_.attitude));
}

double LemniscateTrajectory::length(double size) {
  require_parameter(std::isfinite(size) && size > 0, "lemniscate", "size", size, "> 0 m");
  constexpr int n = 1024;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double theta = 2.0 * kPi * i / n;
    const double c1 = std::cos(theta), c2 = std::cos(2.0 * theta);
    sum += std::sqrt(c1 * c1 + c2 * c2);
  }
  return size * sum * 2.0 * kPi / n;
}

}  // namespace uuvtrack
