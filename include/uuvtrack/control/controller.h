#pragma once
/// The interface every tracking controller shares. A controller acts on the error system of
/// Eq. 15 only, built by the simulator from the measured state, the reference and the
/// controller's own nominal model (TrackingError::model): it never sees the plant.

#include <memory>
#include <span>
#include <string>

#include "uuvtrack/control/tracking_error.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

class Controller;

/// Several runs' controllers computed together: a study steps its runs in groups of up to
/// kMaxRuns (one per lane of a vector), and a law may compute the group's forces at once. Each
/// controller gets exactly the bits its own compute() and applied() give it. Slot i of every
/// span is the group's controller i; only the slots with active[i] are computed and written.
class ControllerBatch {
 public:
  static constexpr int kMaxRuns = 4;
  virtual ~ControllerBatch() = default;
  /// *tau_cmd[i] = controller i's compute(*errors[i]).
  virtual void compute(std::span<const TrackingError* const> errors, std::span<Vec6* const> tau_cmd,
                       std::span<const bool> active) = 0;
  /// controller i's applied(*errors[i], *tau[i], dt).
  virtual void applied(std::span<const TrackingError* const> errors,
                       std::span<const Vec6* const> tau, std::span<const bool> active,
                       double dt) = 0;
};

/// The batch that computes each of `group`'s controllers in turn, as a run alone does.
std::unique_ptr<ControllerBatch> one_by_one(std::span<Controller* const> group);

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

  /// A batch computing `group` together (at most ControllerBatch::kMaxRuns controllers, this
  /// one among them; `models[i]` is the model of group[i]'s tracking errors). A law with a
  /// batched form returns it for the groups it can take; the default, and any other group, is
  /// one_by_one(group).
  virtual std::unique_ptr<ControllerBatch> batch(std::span<Controller* const> group,
                                                 std::span<const VehicleModel* const> models) {
    (void)models;
    return one_by_one(group);
  }

 protected:
  Vec6 s_ = Vec6::Zero();
};

}  // namespace uuvtrack
