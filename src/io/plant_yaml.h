#pragma once
// The real-plant sections, node by node, for the scenario and vehicle loaders (private to the
// library, like yaml_reading.h). Each takes the node of its section (undefined or null when
// the key is absent: the defaults) and the Where of that node. See docs/plant.md.

#include <yaml-cpp/yaml.h>

#include <vector>

#include "uuvtrack/io/plant_loader.h"
#include "io/yaml_reading.h"

namespace uuvtrack::plant_yaml {

/// A vehicle's `thrusters:` list (undefined: none).
std::vector<Thruster> thrusters(const yaml_reading::Where& w, const YAML::Node& node);
/// A scenario's `environment:` map.
EnvironmentParams environment(const yaml_reading::Where& w, const YAML::Node& node);
/// A scenario's `sensors:` map; `control_period_s` (s) turns periods into whole periods.
/// `navigation_keys`: also allow (and leave to navigation_yaml.h) imu, dvl, depth, compass, usbl.
SensorParams sensors(const yaml_reading::Where& w, const YAML::Node& node, double control_period_s,
                     bool navigation_keys = false);
/// A scenario's `actuator:` map.
ActuatorParams actuator(const yaml_reading::Where& w, const YAML::Node& node,
                        double control_period_s, DofSet dofs);

/// The most control periods a delay or sample time may span (each is a sample held in memory).
inline constexpr double kMaxDelayPeriods = 1e7;

/// A time in s that is a whole multiple n >= `min_periods` of the control period, at most
/// kMaxDelayPeriods of them: n.
int whole_periods(const yaml_reading::Where& w, const YAML::Node& node, double control_period_s,
                  int min_periods);

}  // namespace uuvtrack::plant_yaml
