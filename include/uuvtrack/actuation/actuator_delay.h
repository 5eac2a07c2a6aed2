#pragma once
/// The actuator delay: a controller's command reaches the thrusters d control periods late.

#include "uuvtrack/core/delay_line.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// The actuator delay: the command (e.g. tau, N and N m) sent at control period k is applied
/// from period k + d on. Before the first command arrives (k < d) the applied command is zero:
/// the thrusters have received nothing yet. (Holding the first command instead would act
/// before the controller has; zero is the physical choice.) d = 0: the command itself.
class ActuatorDelay {
 public:
  explicit ActuatorDelay(int delay) : line_(delay, Vec6::Zero()) {}
  /// The command to apply now, given the one the controller sends now.
  Vec6 push(const Vec6& command) { return line_.push(command); }
  int delay() const { return line_.delay(); }

 private:
  DelayLine<Vec6> line_;
};

}  // namespace uuvtrack
