#pragma once
/// Reading the real-plant sections of vehicle and scenario files (YAML): a vehicle's
/// `thrusters:`, a scenario's `environment: {current: ...}`, `sensors: {pose, velocity}` and
/// `actuator: {delay, tau_max}`. Validated as strictly as every other key: unknown keys are
/// refused, and every problem is an InputError naming the file, the line, the key, the value
/// and what was expected. The keys, units and defaults are documented in docs/plant.md.
///
/// The loaders of scenarios and vehicles call the node-level functions of src/io/plant_yaml.h;
/// the text-level ones here read one section from a whole document (other top-level keys are
/// ignored, the caller checks them), for tests, tools and the Python bindings.

#include <optional>
#include <string>
#include <vector>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/actuation/actuation.h"
#include "uuvtrack/environment/ocean_current.h"
#include "uuvtrack/sensing/sensors.h"
#include "uuvtrack/actuation/thrusters.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// The `thrusters:` list of a vehicle document (empty when the key is absent).
std::vector<Thruster> load_thrusters_text(const std::string& text, const std::string& origin);
/// The `environment:` section of a scenario document (no current when absent).
EnvironmentParams load_environment_text(const std::string& text, const std::string& origin);
/// The `sensors:` section of a scenario document; periods and delays are given in s and must
/// be whole multiples of `control_period_s` (s).
SensorParams load_sensors_text(const std::string& text, const std::string& origin,
                               double control_period_s);
/// The `actuator:` section of a scenario document; `tau_max` lists six limits, or one per DOF
/// of `dofs` in order, or names them ({X: 80, N: 10}).
ActuatorParams load_actuator_text(const std::string& text, const std::string& origin,
                                  double control_period_s, DofSet dofs = DofSet::all());

}  // namespace uuvtrack
