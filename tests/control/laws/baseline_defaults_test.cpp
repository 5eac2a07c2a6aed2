// Every registered controller type at its registry defaults tracks the paper's condition 1 on
// paper-auv (5 DOF) and a tau_d reference on the BlueROV2 Heavy (6 DOF, with its thrust limits
// and a constant disturbance): no divergence, and the error at the end is a small fraction of
// the initial one on every DOF.

#include <gtest/gtest.h>

#include <cmath>

#include "support/baseline_support.h"
#include "uuvtrack/control/controller_registry.h"

namespace uuvtrack {
namespace {

std::string all_types_at_defaults() {
  std::string map;
  for (const ControllerType& t : controller_registry())
    map += (map.empty() ? "" : "\n  ") + t.name + ": {}";
  return map;
}

Scenario bluerov2(double horizon) {
  const std::string text =
      "name: bluerov2-defaults\nvehicle: bluerov2-heavy.yaml\n"
      "simulation: {horizon: " +
      std::to_string(horizon) +
      ", plant_step: 0.001, control_period: 0.001, settling_time: 10}\n"
      "initial:\n  eta: [0, 0, 1, 0, 0, 0]\n  eta_d: [0.3, -0.2, 1.2, 0.05, -0.05, 0.2]\n"
      "reference:\n  tau_d: [8, {cos: {a: 3, w: 0.2*pi}}, -0.982, 0, 0, {cos: {a: 0.3, w: "
      "0.1*pi}}]\n"
      "disturbance: {delta: [0.1, -0.1, 0.05, 0.1, -0.1, 0.05]}\n"
      "actuator: {tau_max: [85, 85, 120, 26, 14, 22]}\n"
      "controllers:\n  " +
      all_types_at_defaults() + "\n";
  // The vehicle file's thruster section (tau_max, thrusters) is not read by this version's
  // loader: the reader hands over the file without it (the limits are the scenario's).
  const FileReader reader = [](const std::filesystem::path& path) -> std::optional<std::string> {
    std::optional<std::string> t = read_text_file(path);
    if (t && t->find("\ntau_max:") != std::string::npos) t->resize(t->find("\ntau_max:") + 1);
    return t;
  };
  return load_scenario_text(text, "bluerov2-defaults", UUVTRACK_SOURCE_DIR "/vehicles", reader);
}

void expect_all_track(const Scenario& s, double fraction) {
  ASSERT_EQ(s.controllers.size(), controller_registry().size());
  for (const ControllerConfig& c : s.controllers) {
    SCOPED_TRACE(c.name);
    const RunResult r = simulate(s, c);
    ASSERT_EQ(r.status, RunStatus::Ok) << r.divergence_cause;
    double initial = 0, last = 0;
    for (int i : s.dofs()) {
      initial = std::max(initial, std::abs(r.log.front().eta_e[i]));
      last = std::max(last, std::abs(r.log.back().eta_e[i]));
    }
    EXPECT_LT(last, fraction * initial);
    EXPECT_TRUE(r.metrics.IAE.allFinite());
  }
}

TEST(BaselineDefaults, TrackConditionOneOnThePaperVehicle) {
  // PID's and computed torque's PD (poles near -1.5) leave about 0.06 m of delta(t)'s 0.6 m/s^2
  expect_all_track(test::condition1_with(all_types_at_defaults(), 30), 0.2);
}

TEST(BaselineDefaults, TrackOnTheBlueRov2HeavyInSixDof) {
  const Scenario s = bluerov2(30);
  ASSERT_EQ(s.dofs().size(), 6);
  // PID compensates neither Coriolis nor damping: while the reference turns it keeps about
  // half of the initial sway and yaw error (0.17 m, 0.14 rad); the model-based ones do better.
  expect_all_track(s, 0.6);
}

}  // namespace
}  // namespace uuvtrack
