#include "uuvtrack/controller_factory.h"

#include <stdexcept>

namespace uuvtrack {

const std::vector<std::string>& controller_types() {
  static const std::vector<std::string> types{"fdo-ntsmc", "ntsmc", "bsmc"};
  return types;
}

bool is_controller_type(const std::string& type) {
  for (const std::string& known : controller_types())
    if (known == type) return true;
  return false;
}

std::unique_ptr<Controller> make_controller(const ControllerConfig& config) {
  std::unique_ptr<Controller> controller;
  if (config.type == "fdo-ntsmc")
    controller = std::make_unique<NtsmcController>(config.ntsmc, config.fdo);
  else if (config.type == "ntsmc")
    controller = std::make_unique<NtsmcController>(config.ntsmc, std::nullopt);
  else if (config.type == "bsmc")
    controller = std::make_unique<BsmcController>(config.bsmc);
  else
    throw std::invalid_argument("unknown controller type '" + config.type + "'");
  controller->reset();
  return controller;
}

}  // namespace uuvtrack
