#pragma once
/// Builds controllers by type name, from the controller registry (controller_registry.h):
/// adding a controller is one header/source pair and one registration line there; the loader,
/// the CLI, the writers and the tuner pick it up from the registry.

#include <memory>
#include <string>
#include <vector>

#include "uuvtrack/control/controller.h"
#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack {

/// One controller of a scenario: its name in the outputs, its type, its own nominal model
/// of the vehicle, and its gains.
struct ControllerConfig {
  std::string name;  ///< output name, e.g. "fdo-ntsmc" (also the CSV file name)
  std::string type;  ///< one of controller_types()
  /// The model the controller computes with (J, M, Theta). The loader sets it: by default the
  /// plant's vehicle as written; `model: {vehicle: FILE}` or `model: {scale: {...}}` change it.
  VehicleParameters model;
  std::string model_description = "the plant's vehicle";  ///< for reports
  /// Every gain of the type's sections (the registry's defaults, changed by the scenario),
  /// e.g. gains.at("ntsmc", "kappa").
  GainValues gains;
};

/// The registered type names, in the registry's order: "fdo-ntsmc", "ntsmc", "bsmc", ...
/// A new list at each call: safe to call from any thread that may read the registry.
std::vector<std::string> controller_types();
bool is_controller_type(const std::string& type);

/// A config of `type` named `type`, with the registry's default gains, computing with the
/// plant's own parameters. Throws std::invalid_argument for an unknown type.
ControllerConfig default_controller_config(const std::string& type, const VehicleParameters& plant);

/// A controller in its reset state. Throws std::invalid_argument for an unknown type.
std::unique_ptr<Controller> make_controller(const ControllerConfig& config);

}  // namespace uuvtrack
