#pragma once
/// A reference through timed poses (waypoints, or the rows of a planner's CSV), joined so that
/// the pose, its rate and its acceleration are continuous (C2). Three joins:
///
/// - quintic: each segment is the minimum-jerk quintic between consecutive poses, with zero
///   velocity and acceleration at both ends (a "stop at every waypoint" path, e.g. a
///   lawnmower survey). Per DOF, with s = (t - t_i) / h_i:
///     eta = eta_i + (eta_{i+1} - eta_i) (10 s^3 - 15 s^4 + 6 s^5).
/// - clamped-cubic: the cubic spline through every pose with zero velocity at the first and
///   last (de Boor, "A Practical Guide to Splines", ch. IV; Burden & Faires, "Numerical
///   Analysis", section 3.5): C2 everywhere inside, passing through without stopping.
/// - natural-cubic: the cubic spline with zero acceleration at both ends.
///
/// Before the first time the first pose is held, after the last time the last pose, both with
/// zero rates. At the last time the quintic join is C2 with that hold; the clamped spline is
/// C1 (its end acceleration is not zero), the natural spline C0 (its end velocity is not).
///
/// Angles are interpolated as the numbers given: the user writes continuous headings
/// (e.g. 3.0 then 3.5 rad, not 3.0 then -2.78 rad), so no wrapping happens here.
///
/// Lookup is a binary search on the times: at() costs O(log n) and does not allocate.

#include <string>
#include <string_view>
#include <vector>

#include "uuvtrack/reference/trajectory.h"

namespace uuvtrack {

enum class Interpolation { kQuintic, kClampedCubic, kNaturalCubic };

/// "quintic", "clamped-cubic", "natural-cubic": the names in scenario files.
std::string_view interpolation_name(Interpolation kind);

class WaypointTrajectory final : public Trajectory {
 public:
  /// `times` (s) strictly increasing and finite, at least two; `poses` (m, rad) finite, one per
  /// time. `what` names the source in describe(), e.g. "waypoints" or a CSV file's name.
  /// Throws std::invalid_argument otherwise.
  WaypointTrajectory(std::vector<double> times, std::vector<Vec6> poses, Interpolation kind,
                     std::string what = "waypoints");

  ReferenceSample at(double t) const override;
  std::string describe() const override;

  const std::vector<double>& times() const { return times_; }
  const std::vector<Vec6>& poses() const { return poses_; }
  Interpolation interpolation() const { return kind_; }

 private:
  std::vector<double> times_;
  std::vector<Vec6> poses_;
  std::vector<Vec6> second_derivatives_;  // the splines' accelerations at the times
  Interpolation kind_;
  std::string what_;
};

}  // namespace uuvtrack
