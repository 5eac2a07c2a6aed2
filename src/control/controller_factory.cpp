#include "uuvtrack/control/controller_factory.h"

#include <stdexcept>

namespace uuvtrack {

std::vector<std::string> controller_types() {
  // Built at each call: a list kept between calls and rebuilt on a registration was written
  // by whichever thread called first (a loader's error path in a study's workers: a race).
  std::vector<std::string> types;
  for (const ControllerType& t : controller_registry()) types.push_back(t.name);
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
