// Key paths into scenario trees (--set and study keys), and self-contained scenario trees.

#include "uuvtrack/io/key_path.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/scenario_tree.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {
namespace {

namespace fs = std::filesystem;
const fs::path kCondition1 = fs::path(UUVTRACK_SOURCE_DIR) / "scenarios/paper/condition1.yaml";

YAML::Node condition1() { return scenario_tree_file(kCondition1); }

/// The InputError message of `f`, or a test failure.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(KeyPath, ParsesKeysAndIndices) {
  const std::vector<KeyStep> s = parse_key_path("disturbance.delta[0].cos.phi", "t");
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].key, "disturbance");
  EXPECT_EQ(s[1].key, "delta");
  EXPECT_EQ(s[2].index, 0);
  EXPECT_EQ(s[3].key, "cos");
  EXPECT_EQ(s[4].key, "phi");
  EXPECT_EQ(parse_key_path("initial.eta[12]", "t")[2].index, 12);
  for (const char* bad : {"", "a..b", "a.", ".a", "a[x]", "a[1", "a[-1]", "a b", "a]"})
    EXPECT_THROW(parse_key_path(bad, "t"), InputError) << bad;
}

TEST(KeyPath, ReadsNumbersWrittenAsNumbersOrExpressions) {
  const YAML::Node t = condition1();
  EXPECT_EQ(key_number(t, "vehicle.m", "t"), 185.0);  // inlined from vehicles/paper-auv.yaml
  EXPECT_EQ(key_number(t, "simulation.horizon", "t"), 60.0);
  EXPECT_EQ(key_number(t, "initial.eta[2]", "t"), 2.7);
  EXPECT_NEAR(key_number(t, "disturbance.delta[0].cos.phi", "t"), -M_PI / 3, 1e-15);
  EXPECT_EQ(key_number(t, "controllers.fdo-ntsmc.fdo.L", "t"), 30.0);
  // A one-number gain read through an index is that number.
  EXPECT_EQ(key_number(t, "controllers.fdo-ntsmc.fdo.L[3]", "t"), 30.0);
  EXPECT_TRUE(has_key_number(t, "vehicle.I_y"));
  EXPECT_FALSE(has_key_number(t, "initial.eta"));  // a list
  EXPECT_FALSE(has_key_number(t, "vehicle.mass"));
}

TEST(KeyPath, SetsExistingValuesAndLists) {
  YAML::Node t = condition1();
  set_key(t, "vehicle.m", YAML::Load("200"), "t");
  set_key(t, "initial.eta[2]", YAML::Load("3.5"), "t");
  set_key(t, "disturbance.delta[1].cos.phi", YAML::Load("pi/7"), "t");
  EXPECT_EQ(key_number(t, "vehicle.m", "t"), 200.0);
  EXPECT_EQ(key_number(t, "initial.eta[2]", "t"), 3.5);
  EXPECT_EQ(key_number(t, "initial.eta[1]", "t"), 7.2);  // neighbours untouched
  EXPECT_NEAR(key_number(t, "disturbance.delta[1].cos.phi", "t"), M_PI / 7, 1e-15);
  apply_assignments(t, {"initial.eta=[1,2,3,0,0]", "simulation.horizon=2"});
  EXPECT_EQ(key_number(t, "initial.eta[0]", "t"), 1.0);
  EXPECT_EQ(key_number(t, "initial.eta[4]", "t"), 0.0);
  const Scenario s = scenario_from_tree(t, "edited");
  EXPECT_EQ(s.vehicle.m, 200.0);
  EXPECT_EQ(s.initial.eta[2], 3.0);
  EXPECT_EQ(s.simulation.horizon_s, 2.0);
  EXPECT_NEAR(s.disturbance.delta(0.0)[1], 0.4 * std::cos(M_PI / 7), 1e-15);
}

TEST(KeyPath, ScalarGainExpandsToAList) {
  YAML::Node t = condition1();
  set_key(t, "controllers.fdo-ntsmc.fdo.L[1]", YAML::Load("12"), "t");
  const YAML::Node L = t["controllers"]["fdo-ntsmc"]["fdo"]["L"];
  ASSERT_TRUE(L.IsSequence());
  ASSERT_EQ(L.size(), 5u);  // one per DOF of the paper's vehicle
  const Scenario s = scenario_from_tree(t, "edited");
  const ControllerConfig* c = s.find_controller("fdo-ntsmc");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->gains.at("fdo", "L")[0], 30.0);
  EXPECT_EQ(c->gains.at("fdo", "L")[1], 12.0);
  EXPECT_EQ(c->gains.at("fdo", "L")[4], 30.0);
  EXPECT_THROW(set_key(t, "controllers.ntsmc.ntsmc.k[9]", YAML::Load("1"), "t"), InputError);
}

TEST(KeyPath, ScalarGainOfASixDofVehicleExpandsToSix) {
  // A per-DOF gain of a 6-DOF vehicle has six elements: L[5] (yaw) was refused as outside "a
  // list of 5" while the list length was the paper's, fixed.
  YAML::Node t = scenario_tree_file(fs::path(UUVTRACK_SOURCE_DIR) / "scenarios/bluerov2/helix.yaml");
  set_key(t, "controllers.fdo-ntsmc.fdo.L[5]", YAML::Load("40"), "t");
  const YAML::Node L = t["controllers"]["fdo-ntsmc"]["fdo"]["L"];
  ASSERT_TRUE(L.IsSequence());
  ASSERT_EQ(L.size(), 6u);
  const Scenario s = scenario_from_tree(t, "edited");
  const ControllerConfig* c = s.find_controller("fdo-ntsmc");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->gains.at("fdo", "L")[5], 40.0);
  EXPECT_EQ(c->gains.at("fdo", "L")[0], 30.0);
  const std::string message =
      error_of([&] { set_key(t, "controllers.ntsmc.ntsmc.k[6]", YAML::Load("1"), "t"); });
  EXPECT_NE(message.find("a list of 6"), std::string::npos) << message;
}

TEST(KeyPath, CreatesOnlyLeavesTheLoaderAccepts) {
  YAML::Node t = condition1();
  // bsmc's body has no 'type' key and its section lacks nothing; ntsmc's lacks nothing either:
  // remove a key first, then create it again.
  t["simulation"].remove("settling_time");
  set_key(t, "simulation.settling_time", YAML::Load("5"), "t");
  EXPECT_EQ(scenario_from_tree(t, "edited").simulation.settling_time_s, 5.0);
  set_key(t, "controllers.bsmc.type", YAML::Load("bsmc"), "t");
  set_key(t, "actuator", YAML::Load("{tau_max: [100, 100, 100, 50, 50]}"), "t");
  EXPECT_TRUE(scenario_from_tree(t, "edited").tau_max.has_value());

  const std::string typo = error_of(
      [&] { set_key(t, "simulation.horzion", YAML::Load("5"), "--set 'simulation.horzion=5'"); });
  EXPECT_NE(typo.find("--set 'simulation.horzion=5'"), std::string::npos) << typo;
  EXPECT_NE(typo.find("key 'simulation.horzion'"), std::string::npos) << typo;
  EXPECT_NE(typo.find("'simulation'"), std::string::npos) << typo;
  EXPECT_NE(typo.find("horizon"), std::string::npos) << typo;  // what is accepted
  // A gain the controller's section does not take.
  EXPECT_THROW(set_key(t, "controllers.ntsmc.ntsmc.L", YAML::Load("5"), "t"), InputError);
  // Deeper than one missing key.
  const std::string deep = error_of([&] { set_key(t, "nothere.x", YAML::Load("1"), "t"); });
  EXPECT_NE(deep.find("the top level"), std::string::npos) << deep;
  // Into a scalar, out of a list.
  EXPECT_THROW(set_key(t, "vehicle.m.x", YAML::Load("1"), "t"), InputError);
  const std::string range = error_of([&] { key_number(t, "initial.eta[5]", "t"); });
  EXPECT_NE(range.find("a list of 5"), std::string::npos) << range;
  EXPECT_THROW(key_number(t, "vehicle.mm", "t"), InputError);
  // The vehicle's keys are all required: none is created.
  EXPECT_THROW(set_key(t, "vehicle.I_x", YAML::Load("1"), "t"), InputError);
}

TEST(KeyPath, CreatesANewControllerEntry) {
  // --set "controllers.pid={}": a controller the scenario does not list, at its type's defaults
  // and in the scenario's DOF set; a named one with its own type and a gain.
  YAML::Node t = condition1();
  apply_assignments(t, {"controllers.pid={}", "controllers.slow={type: pid, pid: {kp: 1}}"});
  const Scenario s = scenario_from_tree(t, "edited");
  const ControllerConfig* pid = s.find_controller("pid");
  ASSERT_NE(pid, nullptr);
  EXPECT_EQ(pid->type, "pid");
  EXPECT_EQ(pid->gains, find_controller_type("pid")->defaults());
  const ControllerConfig* slow = s.find_controller("slow");
  ASSERT_NE(slow, nullptr);
  EXPECT_EQ(slow->gains.at("pid", "kp")[0], 1.0);
  // Only a name the loader takes, and not deeper than the new entry itself.
  EXPECT_THROW(apply_assignments(t, {"controllers.bad name={}"}), InputError);
  const std::string deep =
      error_of([&] { apply_assignments(t, {"controllers.ismc.ismc.kp=2"}); });
  EXPECT_NE(deep.find("set 'controllers.ismc' as a whole first"), std::string::npos) << deep;
}

TEST(KeyPath, AssignmentsNeedKeyEqualsValue) {
  YAML::Node t = condition1();
  for (const char* bad : {"simulation.horizon", "=3", "simulation.horizon=", "x=[1,"})
    EXPECT_THROW(apply_assignments(t, {bad}), InputError) << bad;
  const auto [key, value] = parse_assignment("initial.eta=[1, 2, 3, 0, 0]", "--set");
  EXPECT_EQ(key, "initial.eta");
  EXPECT_TRUE(value.IsSequence());
}

TEST(ScenarioTree, SelfContainedTreeRunsLikeTheFile) {
  // The tree inlines the vehicle and keeps the name; loaded, it gives the same run bit for bit.
  YAML::Node t = condition1();
  EXPECT_TRUE(t["vehicle"].IsMap());
  EXPECT_EQ(t["vehicle"]["name"].Scalar(), "paper-auv");
  EXPECT_EQ(t["name"].Scalar(), "condition1");
  apply_assignments(t, {"simulation.horizon=1"});
  const Scenario from_tree = scenario_from_tree(t, "tree");
  const Scenario from_file = load_scenario_file_with(kCondition1, {"simulation.horizon=1"});
  EXPECT_EQ(from_tree.name, "condition1");
  EXPECT_EQ(from_tree.vehicle.name, "paper-auv");
  const RunResult a = simulate(from_tree, from_tree.controllers[0]);
  const RunResult b = simulate(from_file, from_file.controllers[0]);
  Scenario plain = load_scenario_file(kCondition1);
  plain.simulation.horizon_s = 1;
  const RunResult c = simulate(plain, plain.controllers[0]);
  for (int i = 0; i < kDofs; ++i) {
    EXPECT_EQ(a.metrics.IAE[i], b.metrics.IAE[i]);
    EXPECT_EQ(a.metrics.IAE[i], c.metrics.IAE[i]);
    EXPECT_EQ(a.metrics.control_effort[i], c.metrics.control_effort[i]);
  }
}

TEST(ScenarioTree, CopiedTreeNoLongerNeedsTheVehiclePath) {
  // A copy of the scenario text in another folder breaks its relative vehicle path, its
  // self-contained tree does not.
  const fs::path dir = fs::temp_directory_path() / "uuvtrack-key-path-test";
  fs::create_directories(dir);
  const YAML::Node t = condition1();
  YAML::Emitter out;
  out << t;
  std::ofstream(dir / "copy.yaml") << out.c_str();
  EXPECT_EQ(load_scenario_file(dir / "copy.yaml").vehicle.m, 185.0);
  fs::remove_all(dir);
  const std::string missing =
      error_of([] { self_contained_scenario_tree("vehicle: nowhere.yaml\n", "s.yaml", "/tmp"); });
  EXPECT_NE(missing.find("nowhere.yaml"), std::string::npos) << missing;
  EXPECT_NE(missing.find("no such file"), std::string::npos) << missing;
}

}  // namespace
}  // namespace uuvtrack
