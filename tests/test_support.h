#pragma once
// Small helpers shared by the tests.

#include <string>

#include "uuvtrack/builtin.h"
#include "uuvtrack/scenario_loader.h"

namespace uuvtrack::test {

/// The paper's vehicle (vehicles/paper-auv.yaml, built in).
inline VehicleParameters paper_vehicle() {
  return load_vehicle_text(std::string(*builtin_file("vehicles/paper-auv.yaml")), "paper-auv.yaml");
}

/// A built-in paper scenario with one line of its text replaced (the text must occur).
inline Scenario paper_scenario_with(int condition, const std::string& from, const std::string& to) {
  const std::string path = "scenarios/paper/condition" + std::to_string(condition) + ".yaml";
  std::string text(*builtin_file(path));
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test edit not found: " + from);
  text.replace(at, from.size(), to);
  return load_scenario_text(text, "edited " + path, "scenarios/paper", builtin_file_reader());
}

}  // namespace uuvtrack::test
