#pragma once
/// Python arguments that name a vehicle, a DOF set or a configuration, as more than one block
/// file takes them; each is checked here, with an error that names the argument.

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "uuvtrack/core/types.h"
#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack::python {

namespace py = pybind11;

/// The paper's vehicle, from the built-in vehicles/paper-auv.yaml (model.cpp).
VehicleParameters paper_vehicle_parameters();

/// Map keys of a dict (recursively) must be strings: json.dumps would turn 1 into "1" (then
/// "unknown key 'simulation.1'") and fail on a tuple with a raw TypeError. InputError naming
/// `origin` and the key's path otherwise (core.cpp).
void check_string_keys(py::handle value, const std::string& origin, const std::string& path);

/// A DOF set given as None (the paper's five), a VehicleModel (its set) or a list of pose
/// names in Fossen's order, e.g. ['x', 'y', 'z', 'phi', 'theta', 'psi'] (model.cpp).
DofSet dofs_arg(py::handle obj, const std::string& name);

/// A controller's own model: a VehicleModel, or None for the paper's vehicle (model.cpp).
std::shared_ptr<const VehicleModel> model_arg(py::object model);

}  // namespace uuvtrack::python
