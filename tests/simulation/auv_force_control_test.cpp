// Force controllers on a torpedo AUV's actuated DOFs (src/simulation/auv_force_control.h):
// scenarios/remus100/survey-fdo-ntsmc.yaml's FDO-NTSMC on [x, theta, psi] follows the survey
// as well as the autopilot does; every registered force law runs on it; the allocation's
// metrics and columns; what the loader refuses.

#include <gtest/gtest.h>

#include <string>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/simulation/simulation.h"
#include "support/test_support.h"

namespace uuvtrack {
namespace {

using test::kSource;

Scenario survey() {
  return load_scenario_file(kSource + "/scenarios/remus100/survey-fdo-ntsmc.yaml");
}

// The FDO-NTSMC on [x, theta, psi]: under the current, ALOS guidance, it keeps the
// cross-track RMS after the first leg below 1 m, the depth within 0.1 m RMS, the surge at
// 1.5 m/s, and rarely saturates (measured: 0.458 m, 0.0024 m, fins saturated 28 s of 1500).
TEST(AuvForceControl, FdoNtsmcFlysTheSurvey) {
  const Scenario s = survey();
  const ControllerConfig* c = s.find_controller("fdo-ntsmc");
  ASSERT_NE(c, nullptr);
  const RunResult r = simulate(s, *c);
  ASSERT_EQ(r.status, RunStatus::Ok);
  ASSERT_TRUE(r.auv && r.auv->path && r.auv->allocation);
  EXPECT_TRUE(r.auv->path->completed);
  EXPECT_LT(r.auv->path->cross_track_RMS, 1.0);
  EXPECT_LT(r.auv->path->vertical_track_RMS, 0.1);
  EXPECT_LT(r.auv->allocation->fin_saturation_time_s, 0.1 * s.simulation.horizon_s);
  EXPECT_EQ(r.auv->allocation->fins_ineffective_time_s, 0);
  EXPECT_NEAR(r.log.back().nu[0], 1.5, 0.1);
  EXPECT_DOUBLE_EQ(r.auv->allocation->min_fin_speed, 0.3);
}

// Every registered force law closes [x, theta, psi] with the hull's reduced model (200 s of
// the survey, the first leg): none diverges, each heads north along the leg.
TEST(AuvForceControl, EveryForceLawRunsOnTheActuatedDofs) {
  Scenario s = survey();
  s.simulation.horizon_s = 200;
  for (const std::string& type : controller_types()) {
    const ControllerConfig c = default_controller_config(type, s.vehicle);
    const RunResult r = simulate(s, c);
    EXPECT_EQ(r.status, RunStatus::Ok) << type;
    EXPECT_GT(r.log.back().eta[kX], 200) << type;
    EXPECT_LT(std::abs(r.log.back().eta[kZ] - 20), 1.0) << type;
  }
}

TEST(AuvForceControl, CsvHasTheAllocationColumnsOnlyForAForceController) {
  Scenario s = survey();
  s.simulation.horizon_s = 1;
  for (const ControllerConfig& c : s.controllers) {
    const RunResult r = simulate(s, c);
    const std::string csv = log_csv(s, r);
    const bool force = c.type == "fdo-ntsmc";
    EXPECT_EQ(csv.find(",fin_saturated,fins_effective\n") != std::string::npos, force) << c.name;
    const std::string json = metrics_json(s, {r});
    EXPECT_EQ(json.find("fin_saturation_time_s") != std::string::npos, force) << c.name;
  }
}

// Below the fins' speed (from rest, toward 1 m/s) the fins are held at zero, counted in the
// metrics and the log.
TEST(AuvForceControl, BelowTheMinimumSpeedTheFinsDoNotAct) {
  Scenario s = load_scenario_text(
      "name: remus\nvehicle: vehicles/remus100.yaml\nsimulation: {horizon: 20, plant_step: "
      "0.02, control_period: 0.02}\ninitial: {eta: [0, 0, 5, 0, 0, 0], nu: [0, 0, 0, 0, 0, 0]}\n"
      "reference: {setpoint: {depth: 5, heading_deg: 30, speed: 1}}\ncontrol: {dofs: [x, theta, "
      "psi], min_fin_speed: 0.5}\ncontrollers: {fdo-ntsmc: {type: fdo-ntsmc}}\n",
      "remus.yaml", kSource);
  const RunResult r = simulate(s, s.controllers[0]);
  ASSERT_EQ(r.status, RunStatus::Ok);
  ASSERT_TRUE(r.auv && r.auv->allocation);
  EXPECT_GT(r.auv->allocation->fins_ineffective_time_s, 0.1);
  EXPECT_LT(r.auv->allocation->fins_ineffective_time_s, 10);
  EXPECT_FALSE(r.auv_log.front().fins_effective);
  EXPECT_EQ(r.auv_log.front().commands[0], 0);
  EXPECT_TRUE(r.auv_log.back().fins_effective);
  EXPECT_GT(r.log.back().nu[0], 0.9);
}

std::string load_error(const std::string& control, const std::string& reference =
                                                       "{setpoint: {depth: 10, heading_deg: 0, speed: 1}}",
                       const std::string& controllers = "{pid: {type: pid}}") {
  const std::string text =
      "name: remus\nvehicle: vehicles/remus100.yaml\nsimulation: {horizon: 1, plant_step: 0.02, "
      "control_period: 0.02}\ninitial: {eta: [0, 0, 0, 0, 0, 0], nu: [0, 0, 0, 0, 0, 0]}\n"
      "reference: " + reference + "\ncontrol: " + control + "\ncontrollers: " + controllers + "\n";
  try {
    (void)load_scenario_text(text, "remus.yaml", kSource);
  } catch (const InputError& e) {
    return e.what();
  }
  return "loaded";
}

TEST(AuvForceControl, TheLoaderRefusesWhatTheActuatorsCannotDo) {
  EXPECT_EQ(load_error("{dofs: [x, theta, psi]}"), "loaded");
  EXPECT_EQ(load_error("{dofs: [psi]}"), "loaded");
  std::string m = load_error("{dofs: [x, y, z, psi]}");
  EXPECT_NE(m.find("remus.yaml:6: key 'control.dofs'"), std::string::npos) << m;
  EXPECT_NE(m.find("y, z are unreachable"), std::string::npos) << m;
  EXPECT_NE(m.find("x (the propeller), theta (the stern planes) and psi (the rudder)"),
            std::string::npos) << m;
  m = load_error("{dofs: [x, phi]}");
  EXPECT_NE(m.find("phi is unreachable"), std::string::npos) << m;
  m = load_error("{dofs: [x, psi]}", "{setpoint: {depth: 10, heading_deg: 0, rpm: 1000}}");
  EXPECT_NE(m.find("setpoint with `speed`"), std::string::npos) << m;
  m = load_error("{dofs: [x, psi], min_fin_speed: -1}");
  EXPECT_NE(m.find("key 'control.min_fin_speed'"), std::string::npos) << m;
  m = load_error("{dofs: [x, psi], bogus: 1}");
  EXPECT_NE(m.find("bogus"), std::string::npos) << m;
  m = load_error("{dofs: [x, psi]}", "{setpoint: {depth: 10, heading_deg: 0, speed: 1}}",
                 "{pid: {type: pid, model: {scale: {mass: 2}}}}");
  EXPECT_NE(m.find("no `model:` for a force controller on a torpedo AUV"), std::string::npos) << m;
}

TEST(AuvForceControl, ControlIsRefusedOnAThrusterVehicle) {
  const std::string text =
      "name: rov\nvehicle: vehicles/bluerov2-heavy.yaml\nsimulation: {horizon: 1}\n"
      "reference: {tau_d: [0, 0, 0, 0, 0, 0]}\ncontrol: {dofs: [x]}\ncontrollers: {pid: {}}\n";
  std::string m = "loaded";
  try {
    (void)load_scenario_text(text, "rov.yaml", kSource);
  } catch (const InputError& e) {
    m = e.what();
  }
  EXPECT_NE(m.find("key 'control'"), std::string::npos) << m;
  EXPECT_NE(m.find("without a hull"), std::string::npos) << m;
}

}  // namespace
}  // namespace uuvtrack
