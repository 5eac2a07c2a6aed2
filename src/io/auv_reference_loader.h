#pragma once
/// A torpedo AUV's `reference:` (docs/auv.md): `setpoint: {depth, heading_deg | heading,
/// rpm | speed}` or `path: {waypoints, speed, guidance: {kind, lookahead, gain},
/// acceptance_radius, switching, settling_distance}`.

#include <yaml-cpp/yaml.h>

#include "io/yaml_reading.h"
#include "uuvtrack/reference/auv_reference.h"

namespace uuvtrack {

/// Throws InputError naming the key, the value and what was expected.
AuvReferenceSpec auv_reference(const yaml_reading::Where& w, const YAML::Node& node);

}  // namespace uuvtrack
