// Study files: validation, the grid's cartesian product, drawn values (relative and absolute),
// determinism per run index, and plant-only variation at the tree level.

#include "uuvtrack/study/study_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/key_path.h"

namespace uuvtrack {
namespace {

namespace fs = std::filesystem;
const fs::path kStudies = fs::path(UUVTRACK_SOURCE_DIR) / "studies";

Study study(const std::string& body, const StudyOverrides& o = {}) {
  return load_study_text("scenario: ../scenarios/paper/condition1.yaml\n" + body, "test.yaml",
                         kStudies, o);
}

std::string error_of(const std::string& body) {
  try {
    study(body);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << body;
  return "";
}

TEST(StudyFile, DefaultsAndOverrides) {
  const Study s = study("");
  EXPECT_EQ(s.runs, 1);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.controllers, (std::vector<std::string>{"fdo-ntsmc", "ntsmc", "bsmc"}));
  EXPECT_EQ(s.run_count(), 1);
  StudyOverrides o;
  o.runs = 7;
  o.has_seed = true;
  o.seed = 99;
  o.controllers = {"bsmc"};
  o.assignments = {"simulation.horizon=2"};
  const Study t = study("runs: 3\nseed: 4\ncontrollers: [ntsmc]\n", o);
  EXPECT_EQ(t.runs, 7);
  EXPECT_EQ(t.seed, 99u);
  EXPECT_EQ(t.controllers, std::vector<std::string>{"bsmc"});
  EXPECT_EQ(key_number(t.base_tree, "simulation.horizon", "t"), 2.0);
  const Scenario run = study_run_scenario(t, study_run(t, 0));
  ASSERT_EQ(run.controllers.size(), 1u);
  EXPECT_EQ(run.controllers[0].name, "bsmc");
  EXPECT_EQ(run.simulation.horizon_s, 2.0);
}

TEST(StudyFile, GridOfTwoAxesIsTheCartesianProduct) {
  const Study s = study(
      "runs: 2\n"
      "vary:\n"
      "  - {key: controllers.fdo-ntsmc.fdo.L, values: [10, 20, 30]}\n"
      "  - {key: \"disturbance.delta[0].cos.phi\", uniform: [-pi, pi]}\n"
      "  - {key: \"initial.eta[0]\", linspace: [14, 16, 3]}\n");
  ASSERT_EQ(s.grid_points(), 9);
  ASSERT_EQ(s.run_count(), 18);
  std::set<std::pair<double, double>> seen;
  for (long i = 0; i < s.run_count(); ++i) {
    const StudyRun r = study_run(s, i);
    EXPECT_EQ(r.grid_point, i / 2);
    EXPECT_EQ(r.draw, i % 2);
    // The last grid axis is fastest: grid point g = 3 (L index) + (eta index).
    EXPECT_EQ(r.values[0], 10.0 * static_cast<double>(r.grid_point / 3 + 1));
    EXPECT_EQ(r.values[2], 14.0 + static_cast<double>(r.grid_point % 3));
    EXPECT_GE(r.values[1], -M_PI);
    EXPECT_LE(r.values[1], M_PI);
    seen.insert({r.values[0], r.values[2]});
    // Both draws of a grid point share its grid values but not the drawn phase.
    if (r.draw == 1) {
      EXPECT_NE(study_run(s, i - 1).values[1], r.values[1]);
    }
  }
  std::set<std::pair<double, double>> product;
  for (double L : {10.0, 20.0, 30.0})
    for (double x : {14.0, 15.0, 16.0}) product.insert({L, x});
  EXPECT_EQ(seen, product);
}

TEST(StudyFile, RelativeAndAbsoluteValuesReachTheTree) {
  const Study s = study(
      "runs: 400\nseed: 3\n"
      "vary:\n"
      "  - {key: vehicle.m, uniform: [0.8, 1.2], relative: true}\n"
      "  - {key: \"disturbance.delta[2].cos.phi\", uniform: [-1, 1]}\n"
      "  - {key: \"controllers.ntsmc.ntsmc.kappa\", normal: [3.6, 0.1]}\n"
      "  - {key: \"controllers.bsmc.bsmc.c1\", truncated_normal: [1, 1, 0.5, 1.5]}\n"
      "  - {key: \"controllers.bsmc.bsmc.c2\", log_uniform: [0.1, 10]}\n"
      "  - {key: \"controllers.fdo-ntsmc.fdo.L[2]\", values: [0.5], relative: true}\n");
  double sum_kappa = 0, sum_log_c2 = 0;
  for (long i = 0; i < s.run_count(); ++i) {
    const StudyRun r = study_run(s, i);
    EXPECT_GE(r.values[0], 0.8 * 185);
    EXPECT_LE(r.values[0], 1.2 * 185);
    EXPECT_GE(r.values[1], -1.0);
    EXPECT_LE(r.values[1], 1.0);
    EXPECT_GE(r.values[3], 0.5);
    EXPECT_LE(r.values[3], 1.5);
    EXPECT_GE(r.values[4], 0.1);
    EXPECT_LE(r.values[4], 10.0);
    EXPECT_EQ(r.values[5], 15.0);  // 0.5 x the base L = 30
    sum_kappa += r.values[2];
    sum_log_c2 += std::log10(r.values[4]);
  }
  // Means within 4 standard errors: kappa ~ N(3.6, 0.1); log10 c2 ~ U(-1, 1), sd 1/sqrt(3).
  EXPECT_NEAR(sum_kappa / 400, 3.6, 4 * 0.1 / 20);
  EXPECT_NEAR(sum_log_c2 / 400, 0.0, 4 * (1 / std::sqrt(3.0)) / 20);

  const StudyRun r = study_run(s, 17);
  const YAML::Node tree = study_run_tree(s, r);
  EXPECT_EQ(key_number(tree, "vehicle.m", "t"), r.values[0]);  // round-trip exact
  EXPECT_EQ(key_number(tree, "disturbance.delta[2].cos.phi", "t"), r.values[1]);
  EXPECT_EQ(key_number(tree, "controllers.fdo-ntsmc.fdo.L[2]", "t"), 15.0);
  EXPECT_EQ(key_number(tree, "controllers.fdo-ntsmc.fdo.L[1]", "t"), 30.0);
  const Scenario scenario = study_run_scenario(s, r);
  EXPECT_EQ(scenario.vehicle.m, r.values[0]);
  EXPECT_EQ(scenario.find_controller("ntsmc")->gains.at("ntsmc", "kappa")[4], r.values[2]);
  EXPECT_EQ(scenario.find_controller("fdo-ntsmc")->gains.at("fdo", "L")[2], 15.0);
}

TEST(StudyFile, DrawsDependOnlyOnSeedAndIndex) {
  const std::string body =
      "runs: 50\nvary:\n  - {key: vehicle.m, normal: [185, 5]}\n"
      "  - {key: \"initial.eta[1]\", uniform: [7, 8]}\n";
  const Study s = study(body);
  const StudyRun late = study_run(s, 42);
  const StudyRun early = study_run(s, 3);
  EXPECT_EQ(study_run(s, 3).values, early.values);  // order of calls does not matter
  EXPECT_EQ(study_run(study(body), 42).values, late.values);
  StudyOverrides o;
  o.has_seed = true;
  o.seed = 2;
  EXPECT_NE(study_run(study(body, o), 42).values, late.values);
  EXPECT_NE(early.values, late.values);
}

TEST(StudyFile, PlantOnlyVariationKeepsTheControllersModel) {
  const Study s = study(
      "runs: 3\nvary:\n  - {key: vehicle.m, uniform: [0.8, 1.2], relative: true}\n"
      "  - {key: vehicle.Y_v, values: [1.5], relative: true}\n");
  ASSERT_TRUE(s.varies_plant());
  const StudyRun r = study_run(s, 1);
  const YAML::Node tree = study_run_tree(s, r);
  EXPECT_EQ(key_number(tree, "vehicle.m", "t"), r.values[0]);
  EXPECT_NE(r.values[0], 185.0);
  EXPECT_EQ(key_number(tree, "vehicle.Y_v", "t"), -150.0);
  for (const std::string& name : s.controllers) {
    const YAML::Node model = tree["controllers"][name]["model"]["vehicle"];
    ASSERT_TRUE(model.IsMap()) << name;
    // The controller's model is the base vehicle, key for key.
    for (const auto& item : s.base_tree["vehicle"])
      EXPECT_EQ(model[item.first.Scalar()].Scalar(), item.second.Scalar()) << name;
    EXPECT_EQ(model["m"].Scalar(), "185");
  }
  // Gains stay beside the model.
  EXPECT_EQ(key_number(tree, "controllers.fdo-ntsmc.fdo.L", "t"), 30.0);
  // The plant of the loaded run is the varied one.
  EXPECT_EQ(study_run_scenario(s, r).vehicle.m, r.values[0]);
  // Without vehicle keys, no model is added.
  const Study g = study("vary:\n  - {key: \"initial.eta[0]\", values: [14]}\n");
  EXPECT_FALSE(study_run_tree(g, study_run(g, 0))["controllers"]["ntsmc"]["model"]);
}

TEST(StudyFile, BadInputNamesFileLineAndKey) {
  EXPECT_NE(error_of("runs: 0\n").find("test.yaml:2: key 'runs'"), std::string::npos);
  EXPECT_NE(error_of("runz: 3\n").find("unknown key 'runz'"), std::string::npos);
  EXPECT_NE(error_of("controllers: [pid]\n").find("no controller 'pid'"), std::string::npos);
  EXPECT_NE(error_of("controllers: [bsmc, bsmc]\n").find("more than once"), std::string::npos);
  const std::string typo = error_of("vary:\n  - {key: vehicle.mass, uniform: [1, 2]}\n");
  EXPECT_NE(typo.find("test.yaml:3: vary[0].key"), std::string::npos) << typo;
  EXPECT_NE(typo.find("no key 'mass' in 'vehicle'"), std::string::npos) << typo;
  EXPECT_NE(error_of("vary:\n  - {key: vehicle.m, uniform: [2, 1]}\n").find("a < b"),
            std::string::npos);
  EXPECT_NE(error_of("vary:\n  - {key: vehicle.m, uniform: [1, 2], normal: [1, 2]}\n")
                .find("exactly one"),
            std::string::npos);
  EXPECT_NE(error_of("vary:\n  - {key: vehicle.m}\n").find("no variation"), std::string::npos);
  EXPECT_NE(error_of("vary:\n  - {key: vehicle.m, linspace: [1, 2, 2.5]}\n").find("whole number"),
            std::string::npos);
  EXPECT_NE(error_of("vary:\n  - {key: vehicle.m, truncated_normal: [0, 1, 40, 50]}\n")
                .find("probability"),
            std::string::npos);
  EXPECT_NE(error_of("vary:\n  - {key: vehicle.m, log_uniform: [0, 1]}\n").find("0 < a < b"),
            std::string::npos);
  EXPECT_NE(error_of("vary:\n  - {key: initial.eta, uniform: [0, 1], relative: true}\n")
                .find("not a number"),
            std::string::npos);
  EXPECT_NE(
      error_of("vary:\n  - {key: vehicle.m, values: [1]}\n  - {key: vehicle.m, values: [2]}\n")
          .find("varied already"),
      std::string::npos);
  // A value the scenario refuses shows when the first run is loaded.
  EXPECT_NE(error_of("vary:\n  - {key: vehicle.m, values: [-5]}\n").find("positive mass"),
            std::string::npos);
}

TEST(StudyFile, IsParsedAsAScenarioFileIs) {
  // A key twice was taken silently (the last won): a study of 3 runs where 2 were written.
  const std::string twice = error_of("runs: 2\nruns: 3\n");
  EXPECT_NE(twice.find("test.yaml:3: key 'runs' appears twice in one map (lines 2 and 3)"),
            std::string::npos)
      << twice;
  const std::string latin1 = error_of("name: caf\xe9\n");
  EXPECT_NE(latin1.find("test.yaml:2: value under 'name' is not valid UTF-8"), std::string::npos)
      << latin1;
  std::string deep = "vary: ";
  for (int i = 0; i < 40; ++i) deep += "[";
  for (int i = 0; i < 40; ++i) deep += "]";
  const std::string nested = error_of(deep + "\n");
  EXPECT_NE(nested.find("nested too deeply"), std::string::npos) << nested;
}

TEST(StudyFile, LinspaceEndsExactly) {
  const Study s = study("vary:\n  - {key: simulation.horizon, linspace: [0.1, 0.7, 4]}\n");
  ASSERT_EQ(s.grid_points(), 4);
  EXPECT_EQ(s.vary[0].values.front(), 0.1);
  EXPECT_EQ(s.vary[0].values.back(), 0.7);
  EXPECT_NEAR(s.vary[0].values[1], 0.3, 1e-15);
}

TEST(StudyFile, ShippedRobustnessStudy) {
  const Study s = load_study_file(kStudies / "paper-robustness.yaml");
  EXPECT_EQ(s.runs, 100);
  EXPECT_EQ(s.grid_points(), 1);
  EXPECT_EQ(s.vary.size(), 23u);  // 5 phases, m, 2 inertias, 5 added masses, 10 dampings
  EXPECT_TRUE(s.varies_plant());
  const StudyRun r = study_run(s, 0);
  for (size_t k = 0; k < 5; ++k) EXPECT_LE(std::abs(r.values[k]), M_PI);
  for (size_t k = 5; k < s.vary.size(); ++k) {
    EXPECT_TRUE(s.vary[k].relative);
    EXPECT_GE(r.values[k] / s.vary[k].base, 0.8) << s.vary[k].key;
    EXPECT_LE(r.values[k] / s.vary[k].base, 1.2) << s.vary[k].key;
  }
}

TEST(StudyFile, OneTreeReusedEqualsFreshTrees) {
  const Study s = study(
      "runs: 4\nvary:\n  - {key: vehicle.m, uniform: [0.8, 1.2], relative: true}\n"
      "  - {key: \"controllers.fdo-ntsmc.fdo.L[1]\", uniform: [20, 40]}\n"
      "  - {key: \"initial.eta[0]\", values: [14, 15]}\n");
  const auto dump = [](const YAML::Node& n) {
    YAML::Emitter e;
    e << n;
    return std::string(e.c_str());
  };
  YAML::Node reused = study_run_tree(s, study_run(s, 5));
  for (long i : {0L, 7L, 3L, 4L}) {
    set_run_values(s, study_run(s, i), reused);
    EXPECT_EQ(dump(reused), dump(study_run_tree(s, study_run(s, i)))) << i;
  }
}

TEST(StudyFile, APerDofVaryReachesEveryDofOfASixDofGain) {
  // The list length of a per-DOF gain is the vehicle's DOF count (6 for the BlueROV2 Heavy),
  // not the paper's 5: L[5] (yaw) and kappa[3] (roll) vary, the other DOFs keep the scenario's.
  const Study s = load_study_text(
      "scenario: ../scenarios/bluerov2/helix.yaml\ncontrollers: [fdo-ntsmc]\nvary:\n"
      "  - {key: \"controllers.fdo-ntsmc.fdo.L[5]\", values: [40]}\n"
      "  - {key: \"controllers.fdo-ntsmc.ntsmc.kappa[3]\", values: [1.5]}\n",
      "test.yaml", kStudies, {});
  const Scenario scenario = study_run_scenario(s, study_run(s, 0));
  const ControllerConfig* c = scenario.find_controller("fdo-ntsmc");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->gains.at("fdo", "L")[5], 40.0);
  EXPECT_EQ(c->gains.at("fdo", "L")[4], 30.0);
  EXPECT_EQ(c->gains.at("ntsmc", "kappa")[3], 1.5);
  EXPECT_EQ(c->gains.at("ntsmc", "kappa")[5], 2.0);
}

}  // namespace
}  // namespace uuvtrack
