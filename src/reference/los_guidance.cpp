#include "uuvtrack/reference/los_guidance.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "uuvtrack/model/gnc.h"

namespace uuvtrack {

namespace {

void require(bool ok, const char* name, double value, const char* expected) {
  if (!ok)
    throw std::invalid_argument(
        fmt::format("LOS guidance: {} = {}: expected {}", name, value, expected));
}

double horizontal_distance(const Vec3& a, const Vec3& b) {
  return std::hypot(b[0] - a[0], b[1] - a[1]);
}

}  // namespace

LosGuidance::LosGuidance(std::vector<Vec3> waypoints, const LosParams& params)
    : waypoints_(std::move(waypoints)), params_(params) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  require(waypoints_.size() >= 2, "waypoints", static_cast<double>(waypoints_.size()),
          "at least 2 waypoints");
  require(positive(params_.lookahead), "lookahead", params_.lookahead, "> 0 (m)");
  require(std::isfinite(params_.gain) && params_.gain >= 0.0, "gain", params_.gain, ">= 0");
  require(positive(params_.acceptance_radius), "acceptance_radius", params_.acceptance_radius,
          "> 0 (m)");
  require(params_.max_estimate > 0.0, "max_estimate", params_.max_estimate, "> 0 (rad)");
  for (size_t i = 0; i < waypoints_.size(); ++i)
    if (!waypoints_[i].allFinite())
      throw std::invalid_argument(
          fmt::format("LOS guidance: waypoint {} = [{}, {}, {}]: expected finite (m)", i,
                      waypoints_[i][0], waypoints_[i][1], waypoints_[i][2]));
  for (size_t i = 0; i + 1 < waypoints_.size(); ++i) {
    const double length = horizontal_distance(waypoints_[i], waypoints_[i + 1]);
    if (!(length > params_.acceptance_radius))
      throw std::invalid_argument(fmt::format(
          "LOS guidance: leg {} (waypoints {} to {}) is {} m long horizontally: expected longer "
          "than the acceptance_radius {} m",
          i, i, i + 1, length, params_.acceptance_radius));
  }
}

void LosGuidance::reset() {
  leg_ = 0;
  integral_ = 0;
}

LosGuidance::LegErrors LosGuidance::errors_on_leg(int leg, double x, double y) const {
  const int last = static_cast<int>(waypoints_.size()) - 1;
  // Past the last waypoint: its leg's bearing, from the last waypoint, without end.
  const Vec3& from = waypoints_[static_cast<size_t>(leg < last ? leg : last - 1)];
  const Vec3& to = waypoints_[static_cast<size_t>(leg < last ? leg + 1 : last)];
  const Vec3& start = waypoints_[static_cast<size_t>(leg)];
  LegErrors e;
  e.path_angle = std::atan2(to[1] - from[1], to[0] - from[0]);
  const double c = std::cos(e.path_angle), s = std::sin(e.path_angle);
  e.along = (x - start[0]) * c + (y - start[1]) * s;
  e.cross = -(x - start[0]) * s + (y - start[1]) * c;
  e.length = leg < last ? horizontal_distance(from, to) : std::numeric_limits<double>::infinity();
  return e;
}

bool LosGuidance::should_switch(const LegErrors& e, double x, double y) const {
  if (leg_ + 1 >= static_cast<int>(waypoints_.size())) return false;
  const double R = params_.acceptance_radius;
  if (params_.switching == WaypointSwitching::kAlongTrack) return e.length - e.along < R;
  const Vec3& next = waypoints_[static_cast<size_t>(leg_ + 1)];
  return std::hypot(x - next[0], y - next[1]) < R || e.along >= e.length;
}

LosOutput LosGuidance::update(double x, double y, double h) {
  LegErrors e = errors_on_leg(leg_, x, y);
  if (should_switch(e, x, y)) {
    ++leg_;
    e = errors_on_leg(leg_, x, y);
  }
  const double Delta = params_.lookahead;
  LosOutput out;
  out.cross_track = e.cross;
  out.along_track = e.along;
  out.path_angle = e.path_angle;
  out.leg = leg_;
  out.finished = leg_ == static_cast<int>(waypoints_.size()) - 1;
  double psi_ref = 0;
  switch (params_.law) {
    case LosLaw::kLos:
      psi_ref = e.path_angle - std::atan(e.cross / Delta);
      break;
    case LosLaw::kIlos: {
      const double shifted = e.cross + params_.gain * integral_;  // m
      psi_ref = e.path_angle - std::atan(shifted / Delta);
      out.crab_angle = std::atan(params_.gain * integral_ / Delta);
      integral_ += h * Delta * e.cross / (Delta * Delta + shifted * shifted);
      break;
    }
    case LosLaw::kAlos:
      psi_ref = e.path_angle - integral_ - std::atan(e.cross / Delta);
      out.crab_angle = integral_;
      if (!alos_update_stops(integral_, e.cross, params_.max_estimate))
        integral_ += h * params_.gain * Delta * e.cross / std::hypot(Delta, e.cross);
      break;
  }
  out.psi_ref = gnc::ssa(psi_ref);
  return out;
}

}  // namespace uuvtrack
