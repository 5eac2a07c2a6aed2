#pragma once
// Reading a vehicle (a file, or a map inside a scenario) into VehicleParameters, and the DOF
// set and per-DOF lists that follow from it. Private to the library.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "uuvtrack/model/vehicle_model.h"
#include "io/yaml_reading.h"

namespace uuvtrack {

/// The vehicle described by `root` (a map), from `origin`. Checks every key, that M is
/// symmetric positive definite and that the damping is dissipative on the DOF set.
/// Warnings (not errors) are appended to `warnings` when given: W far from m g without a
/// stated reason (`W_differs_from_mg:`).
VehicleParameters vehicle_from_node(const YAML::Node& root, const std::string& origin,
                                    std::vector<std::string>* warnings = nullptr);

/// The largest relative distance of W from m g that passes without a warning (5 %).
inline constexpr double kWeightTolerance = 0.05;

/// The DOF set of the vehicle described by `root` (a map): its `dofs:` list, else all six when
/// it mentions roll, else the paper's five. An InputError for a bad `dofs:` list.
DofSet vehicle_dof_set(const YAML::Node& root, const std::string& origin);
/// "x, y, z, theta, psi" for messages.
std::string dof_list(DofSet dofs, bool velocity = false);

/// A list of exactly dofs.size() numbers, one per DOF of the set, as a 6-vector (0 outside).
Vec6 dof_vector(const yaml_reading::Where& w, const YAML::Node& node, DofSet dofs,
                const yaml_reading::Check& ok = yaml_reading::kAny,
                const std::string& expected = "numbers", bool velocity = false);

}  // namespace uuvtrack
