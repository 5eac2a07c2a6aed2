#pragma once
/// The interface of an autopilot for a torpedo-shaped AUV (issue 21): unlike a tracking
/// controller (controller.h), which outputs a generalized force, an autopilot outputs the
/// actuators' commands directly, from the measured pose and velocity and a depth, heading and
/// speed (or rpm) reference. The AUV loop (src/simulation/auv_loop.h) steps it.

#include <cmath>
#include <memory>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// What an autopilot is asked for at a control instant.
struct AutopilotReference {
  double depth = 0;    ///< z_ref, m (NED, down)
  double heading = 0;  ///< psi_ref, rad, continuous (unwrapped by the caller)
  /// u_d, m/s, or NaN: then the propeller holds `rpm`.
  double speed = std::nan("");
  double rpm = 0;  ///< n_ref, rpm, when speed is NaN
  /// theta_ref, rad, from 3-D guidance (alos3d), or NaN: the depth loop's, from `depth`.
  double pitch = std::nan("");
};

/// Its output: the commands, and the inner references it computed (for logs).
struct AutopilotCommand {
  double rudder = 0;       ///< delta_r command, rad
  double stern_plane = 0;  ///< delta_s command, rad
  double rpm = 0;          ///< n command, rpm
  double theta_d = 0;      ///< the depth loop's pitch reference, rad
  double psi_d = 0;        ///< the heading reference model's psi_d, rad
  double r_d = 0;          ///< its r_d, rad/s
};

class AuvAutopilot {
 public:
  virtual ~AuvAutopilot() = default;
  /// Back to the initial internal states.
  virtual void reset() = 0;
  /// One control period h (s) at the measured eta, nu (NED pose, body velocity).
  virtual AutopilotCommand update(const Vec6& eta, const Vec6& nu,
                                  const AutopilotReference& reference, double h) = 0;
};

}  // namespace uuvtrack
