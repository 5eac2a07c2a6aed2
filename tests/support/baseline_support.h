#pragma once
// Scenarios for the baselines' property tests, built from text on the paper's vehicle (or the
// BlueROV2 Heavy): regulation to a fixed pose under a constant disturbance, and condition 1.

#include <fmt/format.h>

#include <string>

#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack::test {

/// Options of a regulation scenario on the paper's vehicle.
struct Regulation {
  double horizon = 20;                                ///< s
  int log_decimation = 10;                            ///< CSV rows every n control periods
  std::string eta = "[15, 7.2, 2.7, 0.05, 0]";        ///< initial pose (x y z theta psi)
  std::string nu = "[0.1, 0, -0.05, 0, 0.05]";        ///< initial velocity
  std::string eta_d = "[15.5, 7.0, 3.0, 0, 0.1]";     ///< the pose to hold (theta 0: at rest)
  std::string delta = "[0.5, -0.4, 0.3, 0.2, -0.3]";  ///< constant delta, m/s^2 and rad/s^2
  std::string actuator;                               ///< e.g. "{tau_max: [...]}"
  std::string controllers = "pid: {}";                ///< the controllers map's body
};

/// The paper's vehicle holding eta_d (tau_d = 0 from rest keeps the Eq. 11 reference at eta_d:
/// the vehicle is neutral and theta_d = 0) under a constant disturbance.
inline Scenario regulation_scenario(const Regulation& r) {
  std::string text = fmt::format(
      "name: regulation\nvehicle: ../../vehicles/paper-auv.yaml\n"
      "simulation: {{horizon: {}, plant_step: 0.001, control_period: 0.001, log_decimation: {}, "
      "settling_time: 1}}\n"
      "initial: {{eta: {}, nu: {}, eta_d: {}}}\n"
      "reference: {{tau_d: [0, 0, 0, 0, 0]}}\n"
      "disturbance: {{delta: {}}}\n",
      r.horizon, r.log_decimation, r.eta, r.nu, r.eta_d, r.delta);
  if (!r.actuator.empty()) text += "actuator: " + r.actuator + "\n";
  text += "controllers:\n  " + r.controllers + "\n";
  return load_scenario_text(text, "regulation", "scenarios/paper", builtin_file_reader());
}

/// Condition 1 (the paper's tau_d reference and delta(t)) with another horizon, log decimation
/// and controllers map.
inline Scenario condition1_with(const std::string& controllers, double horizon = 60,
                                int log_decimation = 10) {
  std::string text(*builtin_file("scenarios/paper/condition1.yaml"));
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    if (at == std::string::npos) throw std::logic_error("edit not found: " + from);
    text.replace(at, from.size(), to);
  };
  replace("horizon: 60", fmt::format("horizon: {}", horizon));
  replace("log_decimation: 10", fmt::format("log_decimation: {}", log_decimation));
  text = text.substr(0, text.find("controllers:")) + "controllers:\n  " + controllers + "\n";
  return load_scenario_text(text, "condition1 edited", "scenarios/paper", builtin_file_reader());
}

/// Runs the scenario's only (or named) controller.
inline RunResult run_one(const Scenario& s, const std::string& name = "") {
  const ControllerConfig* c = name.empty() ? &s.controllers.front() : s.find_controller(name);
  if (!c) throw std::logic_error("no controller " + name);
  return simulate(s, *c);
}

}  // namespace uuvtrack::test
