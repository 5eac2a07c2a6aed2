// The torpedo AUV's closed loop (src/simulation/auv_loop.h) run from scenarios: the shipped
// depth-heading demo against the autopilot and plant stepped by hand, bit for bit; the CSV's
// actuator columns; what the loader refuses on a torpedo AUV.

#include <gtest/gtest.h>

#include <string>

#include "uuvtrack/control/depth_heading_autopilot.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/model/auv_plant.h"
#include "uuvtrack/simulation/simulation.h"
#include "support/test_support.h"

namespace uuvtrack {
namespace {

using test::kSource;

// scenarios/remus100/depth-heading.yaml runs the loop of depth_heading_autopilot_test's
// ClosedLoopReachesDepthAndHeading (PVS's demo): the same final state to the bit, and so
// its numbers (5 mm off 30 m, the heading 2e-9 rad off 50 deg).
TEST(AuvLoop, DepthHeadingScenarioIsTheHandLoop) {
  const Scenario s = load_scenario_file(kSource + "/scenarios/remus100/depth-heading.yaml");
  ASSERT_EQ(s.controllers.size(), 1u);
  const RunResult r = simulate(s, s.controllers[0]);
  ASSERT_EQ(r.status, RunStatus::Ok);

  const AuvPlant plant(s.vehicle);
  DepthHeadingAutopilot autopilot;
  AuvState x = plant.rest();
  const double h = 0.02, psi_ref = 50 * kPi / 180;
  for (int k = 0; k < 30000; ++k) {
    const Vec3 u = autopilot.update(x.eta, x.nu, 30, psi_ref, 1525, h);
    AuvActuators c(3);
    c << u[0], u[1], u[2];
    x = plant.rk4_step(x, c, Vec3::Zero(), h);
  }
  const LogRow& last = r.log.back();
  EXPECT_DOUBLE_EQ(last.t, 600);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(last.eta[i], x.eta[i]) << i;
    EXPECT_EQ(last.nu[i], x.nu[i]) << i;
  }
  ASSERT_EQ(r.auv_log.size(), r.log.size());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.auv_log.back().actuators[i], x.a[i]) << i;
  EXPECT_NEAR(last.eta[kZ], 30, 0.01);
  EXPECT_NEAR(last.eta[kPsi], psi_ref, 1e-8);
  // The untracked x and y carry no error; the depth's does.
  EXPECT_EQ(r.metrics.IAE[kX], 0);
  EXPECT_EQ(r.metrics.IAE[kY], 0);
  EXPECT_GT(r.metrics.IAE[kZ], 100);
  ASSERT_TRUE(r.auv.has_value());
  EXPECT_FALSE(r.auv->path.has_value());
}

TEST(AuvLoop, CsvHasTheActuatorsAndTheirCommands) {
  Scenario s = load_scenario_file(kSource + "/scenarios/remus100/depth-heading.yaml");
  s.simulation.horizon_s = 1;
  const RunResult r = simulate(s, s.controllers[0]);
  const std::string csv = log_csv(s, r);
  EXPECT_NE(csv.find(",delta_r,delta_s,n,delta_r_cmd,delta_s_cmd,n_cmd,psi_d,theta_d,u_d\n"),
            std::string::npos);
  // At t = 0: the actuators at rest, the propeller commanded to 1525 rpm.
  const LogColumns columns = log_columns(s, r);
  std::vector<double> v;
  log_row_values(r.log[0], columns, v, &r.auv_log[0]);
  ASSERT_EQ(v.size(), columns.names.size());
  const auto at = [&](const std::string& name) {
    for (size_t i = 0; i < columns.names.size(); ++i)
      if (columns.names[i] == name) return v[i];
    ADD_FAILURE() << name;
    return 0.0;
  };
  EXPECT_EQ(at("n"), 0);
  EXPECT_EQ(at("n_cmd"), 1525);
  EXPECT_NE(at("delta_s_cmd"), 0);
}

std::string remus_scenario(const std::string& reference, const std::string& controllers) {
  return "name: remus\nvehicle: vehicles/remus100.yaml\nsimulation: {horizon: 1, plant_step: "
         "0.02, control_period: 0.02}\ninitial: {eta: [0, 0, 0, 0, 0, 0], nu: [0, 0, 0, 0, 0, "
         "0]}\nreference: " +
         reference + "\ncontrollers: " + controllers + "\n";
}

std::string auv_load_error(const std::string& text) {
  try {
    (void)load_scenario_text(text, "remus-scenario.yaml", kSource);
  } catch (const InputError& e) {
    return e.what();
  }
  return "loaded";
}

const char* kSetpoint = "{setpoint: {depth: 10, heading_deg: 0, rpm: 1000}}";

TEST(AuvLoop, AFullPoseControllerIsRefusedNamingTheUnreachableDofs) {
  const std::string m = auv_load_error(remus_scenario(kSetpoint, "{pid: {type: pid}}"));
  EXPECT_NE(m.find("remus-scenario.yaml:6: key 'controllers.pid'"), std::string::npos) << m;
  EXPECT_NE(m.find("full-pose controller 'pid' on the torpedo AUV 'remus100'"), std::string::npos)
      << m;
  EXPECT_NE(m.find("y, z and phi are unreachable"), std::string::npos) << m;
  EXPECT_NE(m.find("expected an autopilot: depth-heading"), std::string::npos) << m;
}

TEST(AuvLoop, ATrajectoryOrTauDReferenceIsRefused) {
  const std::string m = auv_load_error(remus_scenario("{tau_d: [0, 0, 0, 0, 0, 0]}",
                                                  "{ap: {type: depth-heading}}"));
  EXPECT_NE(m.find("tau_d"), std::string::npos) << m;
  EXPECT_NE(m.find("setpoint"), std::string::npos) << m;
}

TEST(AuvLoop, AnAutopilotOnAVehicleWithoutHullIsRefused) {
  const std::string text =
      "name: rov\nvehicle: vehicles/bluerov2-heavy.yaml\nsimulation: {horizon: 1}\n"
      "initial: {eta: [0, 0, 0, 0, 0, 0], nu: [0, 0, 0, 0, 0, 0], eta_d: [0, 0, 0, 0, 0, 0], "
      "nu_d: [0, 0, 0, 0, 0, 0]}\n"
      "reference: {tau_d: [0, 0, 0, 0, 0, 0]}\ncontrollers: {ap: {type: depth-heading}}\n";
  const std::string m = auv_load_error(text);
  EXPECT_NE(m.find("the autopilot 'depth-heading'"), std::string::npos) << m;
}

TEST(AuvLoop, AnAutopilotGainIsReadAndChecked) {
  const Scenario s = load_scenario_text(
      remus_scenario(kSetpoint, "{ap: {type: depth-heading, heading: {lambda: 0.2}}}"),
      "remus-scenario.yaml", kSource);
  EXPECT_EQ(s.controllers[0].gains.at("heading", "lambda")[0], 0.2);
  const std::string m = auv_load_error(
      remus_scenario(kSetpoint, "{ap: {type: depth-heading, depth: {Kp_z: -1}}}"));
  EXPECT_NE(m.find("controllers.ap.depth.Kp_z"), std::string::npos) << m;
}

}  // namespace
}  // namespace uuvtrack

namespace uuvtrack {
namespace {

PathMetrics survey_with(const std::string& kind, double gain) {
  Scenario s = load_scenario_file(kSource + "/scenarios/remus100/survey.yaml");
  s.reference.auv->path->guidance.law = kind == "los" ? LosLaw::kLos : LosLaw::kAlos;
  s.reference.auv->path->guidance.gain = gain;
  const RunResult r = simulate(s, s.controllers[0]);
  EXPECT_EQ(r.status, RunStatus::Ok);
  EXPECT_TRUE(r.auv && r.auv->path);
  return *r.auv->path;
}

// The done-when: the survey completes and, under the 0.3 m/s current at 45 deg,
// ALOS keeps the cross-track RMS after the first leg below 1 m; plain LOS, which settles at
// y_e = Delta tan(beta) off the path, does worse.
TEST(AuvLoop, SurveyAlosBeatsLosUnderTheCurrent) {
  const Scenario s = load_scenario_file(kSource + "/scenarios/remus100/survey.yaml");
  const double gain = s.reference.auv->path->guidance.gain;
  const PathMetrics alos = survey_with("alos", gain);
  const PathMetrics los = survey_with("los", 0);
  EXPECT_TRUE(alos.completed);
  EXPECT_LT(alos.cross_track_RMS, 1.0);
  EXPECT_GT(los.cross_track_RMS, 1.5 * alos.cross_track_RMS);
  EXPECT_LT(alos.vertical_track_RMS, 0.1);  // m: the depth held on the legs
}

// alos3d (reference/vertical_alos.h) in the closed loop: on legs that descend 40 m over 600 m
// and climb back, the autopilot's pitch loop follows 3-D ALOS's theta_ref and holds the legs
// (vertical-track RMS 0.056 m after the first leg); the depth loop chasing z_path (alos) lags
// the ramp by about 5 m (4.6 m RMS).
PathMetrics sloped_survey(const std::string& guidance) {
  std::string text =
      "name: sloped\nvehicle: vehicles/remus100.yaml\n"
      "simulation: {horizon: 1000, plant_step: 0.02, control_period: 0.02}\n"
      "initial: {eta: [0, 0, 20, 0, 0, 0], nu: [1.5, 0, 0, 0, 0, 0]}\n"
      "environment: {current: {speed: 0.3, direction: pi/4}}\n"
      "reference: {path: {waypoints: [[0, 0, 20], [600, 0, 60], [600, 100, 60], [0, 100, 20]],"
      " speed: 1.5, acceptance_radius: 30, settling_distance: 500, leg_settling_distance: 100,"
      " guidance: " + guidance + "}}\n"
      "controllers: {ismc-pid: {type: depth-heading, heading: {wn_d: 0.3, r_max: 0.15}}}\n";
  const Scenario s = load_scenario_text(text, "sloped.yaml", kSource);
  const RunResult r = simulate(s, s.controllers[0]);
  EXPECT_EQ(r.status, RunStatus::Ok);
  EXPECT_TRUE(r.auv && r.auv->path);
  return *r.auv->path;
}

TEST(AuvLoop, Alos3dHoldsSlopedLegsWhereTheDepthLoopLags) {
  const PathMetrics alos3d =
      sloped_survey("{kind: alos3d, lookahead: 20, gain: 0.001, vertical_gain: 0.001}");
  const PathMetrics alos = sloped_survey("{kind: alos, lookahead: 20, gain: 0.001}");
  EXPECT_TRUE(alos3d.completed);
  EXPECT_LT(alos3d.vertical_track_RMS, 0.2);
  EXPECT_GT(alos.vertical_track_RMS, 2.0);
  EXPECT_LT(alos3d.cross_track_RMS, 1.0);
}

TEST(AuvLoop, Alos3dKeysAreCheckedByName) {
  const auto with = [](const std::string& guidance) {
    return auv_load_error(remus_scenario(
        "{path: {waypoints: [[0, 0, 20], [500, 0, 40]], speed: 1.5, guidance: " + guidance + "}}",
        "{ap: {type: depth-heading}}"));
  };
  EXPECT_EQ(with("{kind: alos3d, gain: 0.001, vertical_gain: 0.001}"), "loaded");
  std::string m = with("{kind: alos, gain: 0.001, vertical_gain: 0.001}");
  EXPECT_NE(m.find("vertical_gain"), std::string::npos) << m;
  EXPECT_NE(m.find("only with kind: alos3d"), std::string::npos) << m;
  m = with("{kind: alos3d, gain: 0.001}");
  EXPECT_NE(m.find("vertical_gain"), std::string::npos) << m;
  m = with("{kind: alos3d, gain: 0.001, vertical_gain: 0.001, max_estimate: -1}");
  EXPECT_NE(m.find("max_estimate"), std::string::npos) << m;
  m = with("{kind: alos4d, gain: 0.001}");
  EXPECT_NE(m.find("los, ilos, alos or alos3d"), std::string::npos) << m;
}

}  // namespace
}  // namespace uuvtrack
