#pragma once
/// Path following for a torpedo AUV: at each control instant, from the measured position,
/// the heading, depth and speed its autopilot is asked for (unlike a trajectory, the reference
/// depends on where the vehicle is, not on the time).
///  - Heading: psi_d by LOS, ILOS or ALOS on the active leg (los_guidance.h), made continuous
///    (unwrapped: each psi_d is the previous one plus the wrapped change) so that an autopilot's
///    reference model never sees the jump at +-pi.
///  - Depth: the leg's depth at the vehicle's along-track position,
///        z_path = z_k + clamp(x_e / L_k, 0, 1) (z_{k+1} - z_k)     (L_k the leg's horizontal length),
///    handed to the autopilot's depth loop (the outer loop theta_d from the depth error,
///    depth_heading_autopilot.h); the vertical-track error is z - z_path (m, > 0: below).
///    With alos3d (path.vertical set), the pitch instead: theta_ref by 3-D ALOS on the leg
///    (vertical_alos.h), for the autopilot's pitch loop (its depth loop unused).
///  - Surge: the path's speed u_d.
/// Along the path: s = (sum of the completed legs' lengths) + x_e, m.

#include <cmath>
#include <optional>
#include <vector>

#include "uuvtrack/reference/auv_reference.h"
#include "uuvtrack/reference/los_guidance.h"

namespace uuvtrack {

struct PathFollowerOutput {
  LosOutput los;               ///< psi_ref (wrapped), cross-track, leg, crab angle, finished
  double psi_d = 0;            ///< continuous heading reference, rad
  double depth = 0;            ///< z_path, m
  double vertical_track = 0;   ///< z - z_path, m
  double along_path = 0;       ///< s, m
  Vec3 closest = Vec3::Zero(); ///< the point of the active leg (or its extension) nearest the vehicle, NED m
  /// alos3d: theta_ref (rad), z_e, pi_v and alpha_hat (vertical_alos.h); NaN theta_ref without.
  VerticalAlosOutput pitch{std::nan(""), 0, 0, 0};
};

class PathFollower {
 public:
  /// Throws std::invalid_argument as LosGuidance does.
  explicit PathFollower(const PathReference& path);

  /// One step at the measured position p (NED, m) with heading psi (rad, for the first
  /// unwrapping); h (s) advances the guidance's integral state.
  PathFollowerOutput update(const Vec3& p, double psi, double h);
  void reset();

  const PathReference& path() const { return path_; }

 private:
  PathReference path_;
  LosGuidance los_;
  std::optional<VerticalAlos> vertical_;
  std::vector<double> leg_start_;  // s at each waypoint, m
  bool first_ = true;
  double psi_d_ = 0;
};

}  // namespace uuvtrack
