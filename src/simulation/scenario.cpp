#include "uuvtrack/simulation/scenario.h"

#include <cmath>

namespace uuvtrack {

int SimulationOptions::substeps() const {
  return static_cast<int>(std::lround(control_period_s / plant_step_s));
}

long SimulationOptions::control_steps() const {
  // A horizon that is not a whole number of periods is rounded up to the next period.
  return static_cast<long>(std::ceil(horizon_s / control_period_s - 1e-9));
}

const ControllerConfig* Scenario::find_controller(const std::string& controller_name) const {
  for (const ControllerConfig& c : controllers)
    if (c.name == controller_name) return &c;
  return nullptr;
}

}  // namespace uuvtrack
