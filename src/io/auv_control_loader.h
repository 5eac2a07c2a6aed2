#pragma once
/// A torpedo AUV's `control:` (docs/auv.md, "Force controllers"): `control: {dofs: [x, theta,
/// psi], min_fin_speed, heading_filter, depth_gain, depth_integral_time, depth_filter}`, the
/// DOFs its force controllers close and the outer loops that give their references.

#include <string>
#include <yaml-cpp/yaml.h>

#include "io/yaml_reading.h"
#include "uuvtrack/model/vehicle_model.h"
#include "uuvtrack/reference/auv_reference.h"
#include "uuvtrack/simulation/scenario.h"

namespace uuvtrack {

/// What the actuators of vehicle `v` reach by a force: x with a propeller, theta with a fin
/// whose lift turns about y (a stern plane), psi with one turning about z (a rudder).
DofSet auv_reachable_dofs(const VehicleParameters& v);
/// "x (the propeller), theta (the stern planes) and psi (the rudder)" for the DOFs of `dofs`.
std::string auv_reach_text(DofSet dofs);

/// Throws InputError naming the key, the value and what was expected: DOFs the actuators cannot
/// reach are named, with what reaches what; a setpoint without `speed` when x is closed.
AuvControlSpec auv_control(const yaml_reading::Where& w, const YAML::Node& node,
                           const VehicleParameters& v, const AuvReferenceSpec* reference);

}  // namespace uuvtrack
