// Fuzz target: the vehicle loader on arbitrary text; a VehicleParameters or an InputError is
// the only acceptable outcome.

#include <cstddef>
#include <cstdint>
#include <string>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/model/vehicle_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const uuvtrack::VehicleParameters p = uuvtrack::load_vehicle_text(text, "<fuzz>");
    const uuvtrack::VehicleModel model(p);  // an accepted vehicle makes a model
    (void)model;
  } catch (const uuvtrack::InputError&) {
  }
  return 0;
}
