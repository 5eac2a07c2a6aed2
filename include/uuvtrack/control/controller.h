#pragma once
/// The interface every tracking controller shares. A controller acts on the error system of
/// Eq. 15 only, built by the simulator from the measured state, the reference and the
/// controller's own nominal model (TrackingError::model): it never sees the plant.

#include <memory>
#include <string>

#include "uuvtrack/control/tracking_error.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

class Controller {
 public:
  virtual ~Controller() = default;

  /// Forgets all internal state (observer, first-call flags). Runs start from here.
  virtual void reset() = 0;

  /// The force and moment to command at a control instant, N and N m.
  virtual Vec6 compute(const TrackingError& error) = 0;

  /// Called after compute() with the force actually applied until the next control instant
  /// (after actuator limits) and the control period dt (s). Observers update here.
  virtual void applied(const TrackingError& error, const Vec6& tau, double dt) {
    (void)error, (void)tau, (void)dt;
  }

  /// The sliding (or backstepping) variable of the last compute(), for logs.
  const Vec6& s() const { return s_; }

  /// The disturbance estimate z1 used by the last compute(), or nullptr without an observer.
  virtual const Vec6* disturbance_estimate() const { return nullptr; }

 protected:
  Vec6 s_ = Vec6::Zero();
};

}  // namespace uuvtrack
