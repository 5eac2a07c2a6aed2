#include "uuvtrack/reference/path_follower.h"

#include <algorithm>
#include <cmath>

namespace uuvtrack {

PathFollower::PathFollower(const PathReference& path)
    : path_(path), los_(path.waypoints, path.guidance) {
  if (path_.vertical) vertical_.emplace(*path_.vertical);
  leg_start_.assign(path_.waypoints.size(), 0.0);
  for (size_t k = 1; k < path_.waypoints.size(); ++k)
    leg_start_[k] = leg_start_[k - 1] +
                    (path_.waypoints[k] - path_.waypoints[k - 1]).head<2>().norm();
}

void PathFollower::reset() {
  los_.reset();
  if (vertical_) vertical_->reset();
  first_ = true;
  psi_d_ = 0;
}

PathFollowerOutput PathFollower::update(const Vec3& p, double psi, double h) {
  PathFollowerOutput out;
  out.los = los_.update(p[0], p[1], h);
  const int k = out.los.leg;  // past the last waypoint: the last (LOS extends the last leg)
  const Vec3& a = path_.waypoints[static_cast<size_t>(k)];
  const double along = out.los.along_track;
  // The leg's far end; past the last waypoint, level at its depth (the extension).
  const Vec3& b = out.los.finished ? a : path_.waypoints[static_cast<size_t>(k + 1)];
  if (out.los.finished) {
    out.depth = a[2];
  } else {
    const double length = (b - a).head<2>().norm();
    out.depth = a[2] + std::clamp(along / length, 0.0, 1.0) * (b[2] - a[2]);
  }
  if (vertical_) out.pitch = vertical_->update(a, b, p, along, h);
  out.vertical_track = p[2] - out.depth;
  out.along_path = leg_start_[static_cast<size_t>(k)] + along;
  const double c = std::cos(out.los.path_angle), s = std::sin(out.los.path_angle);
  out.closest = Vec3(a[0] + along * c, a[1] + along * s, out.depth);
  // Continuous heading: the first from the vehicle's own heading, then by wrapped increments.
  const double base = first_ ? psi : psi_d_;
  psi_d_ = base + wrap_to_pi(out.los.psi_ref - base);
  first_ = false;
  out.psi_d = psi_d_;
  return out;
}

}  // namespace uuvtrack
