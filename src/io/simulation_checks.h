#pragma once
// The checks of a scenario's `simulation:` section (run_limits.h): step sizes, their ratio and
// the counts in exact integer arithmetic, and the work and memory a run needs. Private to the
// library (not installed).

#include <yaml-cpp/yaml.h>

#include <cstddef>

#include "uuvtrack/simulation/scenario.h"
#include "io/yaml_reading.h"

namespace uuvtrack::yaml_reading {

/// log_decimation: a whole number from 1 to kMaxLogDecimation.
int log_decimation(const Where& w, const YAML::Node& node);

/// plant_step >= kMinPlantStepS; control_period a whole multiple of it, at most kMaxSubsteps
/// of them; horizon at least one period and at most kMaxPlantSteps plant steps. `node` is
/// the `simulation:` map (may be undefined: the defaults), `w` its place.
void check_steps(const Where& w, const YAML::Node& node, const SimulationOptions& o);

/// The logs of `controllers` runs fit in kMaxLogBytes; `row_bytes` is one sample in memory.
void check_log_memory(const Where& w, const YAML::Node& node, const SimulationOptions& o,
                      std::size_t controllers, std::size_t row_bytes);

}  // namespace uuvtrack::yaml_reading
