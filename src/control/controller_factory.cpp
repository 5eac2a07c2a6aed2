#include "uuvtrack/control/controller_factory.h"

#include <stdexcept>

namespace uuvtrack {

const std::vector<std::string>& controller_types() {
  // Rebuilt when a type was registered since the last call.
  static std::vector<std::string> types;
  const auto& registry = controller_registry();
  if (types.size() != registry.size()) {
    types.clear();
    for (const ControllerType& t : registry) types.push_back(t.name);
  }
  return types;
}

bool is_controller_type(const std::string& type) { return find_controller_type(type) != nullptr; }

ControllerConfig default_controller_config(const std::string& type,
                                           const VehicleParameters& plant) {
  const ControllerType* t = find_controller_type(type);
  if (!t) throw std::invalid_argument("unknown controller type '" + type + "'");
  ControllerConfig c;
  c.name = type;
  c.type = type;
  c.model = plant;
  c.gains = t->defaults();
  return c;
}

std::unique_ptr<Controller> make_controller(const ControllerConfig& config) {
  const ControllerType* type = find_controller_type(config.type);
  if (!type) throw std::invalid_argument("unknown controller type '" + config.type + "'");
  // Gains the config does not hold (a config built by hand) keep their defaults.
  GainValues gains = type->defaults();
  for (const GainValues::Entry& e : config.gains.entries()) gains.set(e.section, e.key, e.value);
  std::unique_ptr<Controller> controller = type->make(gains);
  controller->reset();
  return controller;
}

}  // namespace uuvtrack
