#pragma once
// Reading a torpedo-shaped AUV's vehicle file (keys `hull`, `fins`, `propeller`; docs/auv.md)
// into VehicleParameters. Private to the library.

#include <yaml-cpp/yaml.h>

#include <string>

#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack {

/// True when `root` (a map) describes such a vehicle (it has a `hull:` key).
bool is_auv_vehicle(const YAML::Node& root);

/// The vehicle described by `root`, from `origin`: every key checked, the rigid body, added
/// mass and zero-speed damping derived from the hull (TorpedoHull::vehicle_parameters), and
/// `hull`, `fins`, `propeller` filled in. An InputError naming the file, key, value and what
/// was expected for anything wrong.
VehicleParameters auv_vehicle_from_node(const YAML::Node& root, const std::string& origin);

}  // namespace uuvtrack
