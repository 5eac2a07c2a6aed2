#pragma once
/// Desired trajectories that are known functions of time (geometric references): what a
/// planner gives. Each yields the desired pose and its first two time derivatives, in the
/// inertial frame, as 6-vectors [x, y, z, phi, theta, psi] (m, rad) and their rates.
/// The paper's Eq. 11 reference (a model driven by tau_d) is integrated in the loop instead
/// (see simulation.h); both feed the error system through ReferenceSample.

#include <string>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// The reference at one instant.
struct ReferenceSample {
  Vec6 eta_d = Vec6::Zero();       ///< desired pose, m and rad
  Vec6 eta_d_dot = Vec6::Zero();   ///< its rate, m/s and rad/s
  Vec6 eta_d_ddot = Vec6::Zero();  ///< its acceleration, m/s^2 and rad/s^2
};

/// An immutable trajectory: at(t) is a pure function, safe to share between threads and runs.
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  /// The sample at time t (s), t >= 0. Components outside the vehicle's DOF set are ignored.
  virtual ReferenceSample at(double t) const = 0;
  /// One line for reports, e.g. "helix: radius 2 m, ...".
  virtual std::string describe() const = 0;
};

}  // namespace uuvtrack
