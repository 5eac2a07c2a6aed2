#pragma once
/// The interface every tracking controller shares. A controller acts on the error system of
/// Eq. 15 only, so it is independent of the vehicle model's details.

#include <memory>
#include <string>

#include "uuvtrack/tracking_error.h"
#include "uuvtrack/types.h"

namespace uuvtrack {

class Controller {
 public:
  virtual ~Controller() = default;

  /// Forgets all internal state (observer, first-call flags). Runs start from here.
  virtual void reset() = 0;

  /// The force and moment to command at a control instant, N and N m.
  virtual Vec5 compute(const TrackingError& error) = 0;

  /// Called after compute() with the force actually applied until the next control instant
  /// (after actuator limits) and the control period dt (s). Observers update here.
  virtual void applied(const TrackingError& error, const Vec5& tau, double dt) {
    (void)error, (void)tau, (void)dt;
  }

  /// The sliding (or backstepping) variable of the last compute(), for logs.
  const Vec5& s() const { return s_; }

  /// The disturbance estimate z1 used by the last compute(), or nullptr without an observer.
  virtual const Vec5* disturbance_estimate() const { return nullptr; }

 protected:
  Vec5 s_ = Vec5::Zero();
};

}  // namespace uuvtrack
