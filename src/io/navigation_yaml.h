#pragma once
// Reading a scenario's navigation sensors (sensors.imu, dvl, depth, compass, usbl) and its
// `estimator:` (docs/navigation.md), with the messages the other loaders give. Private to the
// library.

#include <yaml-cpp/yaml.h>

#include <optional>

#include "io/yaml_reading.h"
#include "uuvtrack/simulation/scenario.h"

namespace uuvtrack::navigation_yaml {

/// The navigation sensors of the scenario's `sensors:` map (each present key enables one).
/// Rates must not exceed the control rate 1 / control_period_s; delays are at most the horizon.
NavigationSensorParams sensors(const yaml_reading::Where& w, const YAML::Node& node,
                               double control_period_s, double horizon_s);

/// `estimator:` absent or `none`: nullopt. `{eskf: {...}}`: the filter, its parameters
/// matching `sensors` unless given. Refuses an ESKF without an IMU, an ESKF beside the
/// pose/velocity channels, and navigation sensors without an estimator.
std::optional<EstimatorSpec> estimator(const yaml_reading::Where& w, const YAML::Node& root,
                                       const NavigationSensorParams& sensors);

}  // namespace uuvtrack::navigation_yaml
