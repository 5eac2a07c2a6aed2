#pragma once
/// What a torpedo AUV's autopilot is asked to do (docs/auv.md): a scenario's
/// `reference: {setpoint: {...}}` (hold a depth, a heading and an rpm or a speed: PVS's depth
/// and heading demo) or `reference: {path: {...}}` (follow straight legs between waypoints by
/// line-of-sight guidance, path_follower.h).

#include <optional>
#include <vector>

#include "uuvtrack/core/types.h"
#include "uuvtrack/reference/los_guidance.h"
#include "uuvtrack/reference/vertical_alos.h"

namespace uuvtrack {

struct DepthHeadingSetpoint {
  double depth = 0;     ///< m (NED, down)
  double heading = 0;   ///< rad
  double rpm = 0;       ///< propeller speed held, rpm (when speed is not set)
  std::optional<double> speed;  ///< surge speed held, m/s (instead of rpm)
};

struct PathReference {
  std::vector<Vec3> waypoints;  ///< NED, m: at least two; z is the depth along the legs
  double speed = 1.5;           ///< surge speed held, m/s
  LosParams guidance;           ///< kind, lookahead, gain, acceptance radius
  /// alos3d: the pitch by 3-D ALOS (vertical_alos.h; guidance is then ALOS with its
  /// max_estimate); unset: the depth z_path goes to the depth loop.
  std::optional<VerticalAlosParams> vertical;
  /// The cross-track metrics count from this distance along the path (m, >= 0).
  double settling_distance = 0;
  /// And on each leg, from this distance after its start on (m, >= 0): the turn onto a leg is
  /// left out (0: every leg counts whole).
  double leg_settling_distance = 0;
};

struct AuvReferenceSpec {
  std::optional<DepthHeadingSetpoint> setpoint;  ///< one of the two is set
  std::optional<PathReference> path;
};

}  // namespace uuvtrack
