#include "uuvtrack/control/controller.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace uuvtrack {

namespace {

/// Each controller computes alone, in turn.
class OneByOne final : public ControllerBatch {
 public:
  explicit OneByOne(std::span<Controller* const> group) : group_(group.begin(), group.end()) {
    if (group_.size() > static_cast<size_t>(kMaxRuns))
      throw std::invalid_argument("ControllerBatch: more controllers than kMaxRuns");
  }

  void compute(std::span<const TrackingError* const> errors, std::span<Vec6* const> tau_cmd,
               std::span<const bool> active) override {
    for (size_t i = 0; i < slots(active); ++i)
      if (active[i]) *tau_cmd[i] = group_[i]->compute(*errors[i]);
  }

  void applied(std::span<const TrackingError* const> errors, std::span<const Vec6* const> tau,
               std::span<const bool> active, double dt) override {
    for (size_t i = 0; i < slots(active); ++i)
      if (active[i]) group_[i]->applied(*errors[i], *tau[i], dt);
  }

 private:
  size_t slots(std::span<const bool> active) const { return std::min(active.size(), group_.size()); }
  std::vector<Controller*> group_;
};

}  // namespace

std::unique_ptr<ControllerBatch> one_by_one(std::span<Controller* const> group) {
  return std::make_unique<OneByOne>(group);
}

}  // namespace uuvtrack
