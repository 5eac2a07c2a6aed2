#include "uuvtrack/reference/waypoint_trajectory.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uuvtrack {

namespace {

/// The accelerations M_i of the cubic spline through (t_i, y_i) at its knots: the tridiagonal
/// system h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (slope_i - slope_{i-1})
/// with, at the ends, M = 0 (natural) or the zero end velocity (clamped):
///   2 h_0 M_0 + h_0 M_1 = 6 slope_0,   h_{n-1} M_{n-1} + 2 h_{n-1} M_n = -6 slope_{n-1}.
/// Solved by the Thomas algorithm (the matrix is diagonally dominant), all six DOF at once.
std::vector<Vec6> spline_accelerations(const std::vector<double>& t, const std::vector<Vec6>& y,
                                       bool clamped) {
  const size_t n = t.size() - 1;  // segments
  std::vector<double> sub(n + 1, 0.0), diag(n + 1, 1.0), super(n + 1, 0.0);
  std::vector<Vec6> rhs(n + 1, Vec6::Zero());
  const auto h = [&](size_t i) { return t[i + 1] - t[i]; };
  const auto slope = [&](size_t i) -> Vec6 { return (y[i + 1] - y[i]) / h(i); };
  for (size_t i = 1; i < n; ++i) {
    sub[i] = h(i - 1);
    diag[i] = 2.0 * (h(i - 1) + h(i));
    super[i] = h(i);
    rhs[i] = 6.0 * (slope(i) - slope(i - 1));
  }
  if (clamped) {
    diag[0] = 2.0 * h(0);
    super[0] = h(0);
    rhs[0] = 6.0 * slope(0);
    sub[n] = h(n - 1);
    diag[n] = 2.0 * h(n - 1);
    rhs[n] = -6.0 * slope(n - 1);
  }
  for (size_t i = 1; i <= n; ++i) {  // forward elimination
    const double m = sub[i] / diag[i - 1];
    diag[i] -= m * super[i - 1];
    rhs[i] -= m * rhs[i - 1];
  }
  std::vector<Vec6> M(n + 1);
  M[n] = rhs[n] / diag[n];
  for (size_t i = n; i-- > 0;) M[i] = (rhs[i] - super[i] * M[i + 1]) / diag[i];
  return M;
}

}  // namespace

std::string_view interpolation_name(Interpolation kind) {
  switch (kind) {
    case Interpolation::kQuintic:
      return "quintic";
    case Interpolation::kClampedCubic:
      return "clamped-cubic";
    case Interpolation::kNaturalCubic:
      return "natural-cubic";
  }
  return "?";
}

WaypointTrajectory::WaypointTrajectory(std::vector<double> times, std::vector<Vec6> poses,
                                       Interpolation kind, std::string what)
    : times_(std::move(times)), poses_(std::move(poses)), kind_(kind), what_(std::move(what)) {
  if (times_.size() < 2 || poses_.size() != times_.size())
    throw std::invalid_argument(
        fmt::format("{}: {} times and {} poses: expected at least two of each, as many poses as "
                    "times",
                    what_, times_.size(), poses_.size()));
  for (size_t i = 0; i < times_.size(); ++i) {
    if (!std::isfinite(times_[i]) || !poses_[i].allFinite())
      throw std::invalid_argument(fmt::format("{}: point {}: expected finite numbers", what_, i));
    if (i > 0 && !(times_[i] > times_[i - 1]))
      throw std::invalid_argument(
          fmt::format("{}: point {}: time {:g} s: expected a time after the previous {:g} s", what_,
                      i, times_[i], times_[i - 1]));
  }
  if (kind_ != Interpolation::kQuintic)
    second_derivatives_ =
        spline_accelerations(times_, poses_, kind_ == Interpolation::kClampedCubic);
}

ReferenceSample WaypointTrajectory::at(double t) const {
  ReferenceSample out;
  if (!(t > times_.front())) {  // also NaN: the first pose
    out.eta_d = poses_.front();
    return out;
  }
  if (t >= times_.back()) {
    out.eta_d = poses_.back();
    return out;
  }
  // The segment [t_i, t_{i+1}) holding t.
  const size_t i =
      static_cast<size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
  const double h = times_[i + 1] - times_[i];
  const Vec6& y0 = poses_[i];
  const Vec6& y1 = poses_[i + 1];
  if (kind_ == Interpolation::kQuintic) {
    const double s = (t - times_[i]) / h;
    const double s2 = s * s, s3 = s2 * s;
    const double p = s3 * (10.0 + s * (-15.0 + 6.0 * s));
    const double dp = 30.0 * s2 * (1.0 + s * (-2.0 + s));  // 30 s^2 (1 - s)^2
    const double ddp = 60.0 * s * (1.0 + s * (-3.0 + 2.0 * s));
    const Vec6 delta = y1 - y0;
    out.eta_d = y0 + p * delta;
    out.eta_d_dot = (dp / h) * delta;
    out.eta_d_ddot = (ddp / (h * h)) * delta;
    return out;
  }
  // S(t) = M_i a^3/(6h) + M_{i+1} b^3/(6h) + (y_i/h - M_i h/6) a + (y_{i+1}/h - M_{i+1} h/6) b,
  // a = t_{i+1} - t, b = t - t_i.
  const Vec6& M0 = second_derivatives_[i];
  const Vec6& M1 = second_derivatives_[i + 1];
  const double a = times_[i + 1] - t, b = t - times_[i];
  out.eta_d = (M0 * (a * a * a) + M1 * (b * b * b)) / (6.0 * h) + (y0 / h - M0 * (h / 6.0)) * a +
              (y1 / h - M1 * (h / 6.0)) * b;
  out.eta_d_dot = (M1 * (b * b) - M0 * (a * a)) / (2.0 * h) + (y1 - y0) / h - (M1 - M0) * (h / 6.0);
  out.eta_d_ddot = (M0 * a + M1 * b) / h;
  return out;
}

std::string WaypointTrajectory::describe() const {
  return fmt::format("{}: {} poses over {:g} to {:g} s, {}{}", what_, times_.size(), times_.front(),
                     times_.back(), interpolation_name(kind_),
                     kind_ == Interpolation::kQuintic ? " (stop at every pose)" : " spline");
}

}  // namespace uuvtrack
