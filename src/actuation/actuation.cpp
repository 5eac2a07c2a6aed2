#include "uuvtrack/actuation/actuation.h"

namespace uuvtrack {

Actuation::Actuation(const std::vector<Thruster>& thrusters, const std::optional<Vec6>& tau_max,
                     int delay, DofSet dofs)
    : tau_max_(tau_max), delay_(delay), mask_(dofs.mask()), n_(static_cast<int>(thrusters.size())) {
  if (n_ == 0) return;
  allocator_.emplace(thrusters, dofs);
  dynamics_.emplace(thrusters);
  B_ = allocator_->B();
  allocation_.f = ThrustVector::Zero(n_);
  for (const Thruster& t : thrusters)
    if (t.time_constant || t.rate_limit) instantaneous_ = false;
}

const Vec6& Actuation::command(const Vec6& tau_cmd) {
  const Vec6 delayed = delay_.push(tau_cmd);
  // The same operations as version 0.1's box, so that a run without thrusters keeps its bits.
  requested_ = tau_max_ ? Vec6(delayed.cwiseMax(-*tau_max_).cwiseMin(*tau_max_)) : delayed;
  if (allocator_) allocation_ = allocator_->allocate(requested_);
  commanded_ = true;
  return requested_;
}

const Vec6& Actuation::step(double h) {
  if (!allocator_) {
    applied_ = requested_;
    return applied_;
  }
  // Thrusters that follow at once reach clamp(f_cmd) = f_cmd in the first step of a period
  // and stay there: the later steps of the period would give the same bits.
  if (instantaneous_ && !commanded_) return applied_;
  commanded_ = false;
  const ThrustVector& f = dynamics_->step(allocation_.f, h);
  applied_ = mask_.cwiseProduct(B_ * f);
  return applied_;
}

}  // namespace uuvtrack
