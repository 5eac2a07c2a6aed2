// The closed loop with the 0.2 pieces: the controller's own model, geometric references, 6 DOF,
// heading wrap, and a reference that is itself infeasible.

#include "uuvtrack/simulation/simulation.h"

#include <gtest/gtest.h>

#include "support/test_support.h"
#include "uuvtrack/io/scenario_loader.h"

namespace uuvtrack {
namespace {

/// The built-in condition 1 with `model_line` added to its fdo-ntsmc controller's body, read
/// as if it were scenarios/paper/condition1.yaml of the source tree.
Scenario condition1_fdo_ntsmc_with(const std::string& model_line) {
  std::string text(*builtin_file("scenarios/paper/condition1.yaml"));
  const std::string at = "    fdo: {beta1: 2.2, beta2: 2.6, beta3: 0.8, L: 30}\n";
  text.replace(text.find(at), at.size(), at + model_line);
  return load_scenario_text(text, "edited condition1.yaml",
                            std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/paper");
}

TEST(Simulation, AControllerWhoseModelDiffersFromThePlantGivesADifferentResult) {
  const Scenario exact = builtin_paper_scenario(1);
  const Scenario wrong =
      condition1_fdo_ntsmc_with("    model: {scale: {mass: 0.8, damping: 1.2}}\n");
  const ControllerConfig& c_exact = *exact.find_controller("fdo-ntsmc");
  const ControllerConfig& c_wrong = *wrong.find_controller("fdo-ntsmc");
  // the plant is the same, only the controller's model changed
  EXPECT_EQ(wrong.vehicle.m, exact.vehicle.m);
  EXPECT_DOUBLE_EQ(c_wrong.model.m, 0.8 * exact.vehicle.m);
  EXPECT_DOUBLE_EQ(c_wrong.model.D_L(0, 0), 1.2 * exact.vehicle.D_L(0, 0));
  EXPECT_NE(c_wrong.model_description.find("scaled"), std::string::npos);
  const RunResult a = simulate(exact, c_exact), b = simulate(wrong, c_wrong);
  ASSERT_EQ(a.status, RunStatus::Ok);
  ASSERT_EQ(b.status, RunStatus::Ok);
  for (int i : DofSet::paper())
    EXPECT_GT(std::abs(b.metrics.IAE[i] - a.metrics.IAE[i]), 1e-6 * a.metrics.IAE[i]) << i;
}

TEST(Simulation, AModelFromAnotherVehicleFileMustHaveThePlantsDofSet) {
  try {
    condition1_fdo_ntsmc_with("    model: {vehicle: ../../vehicles/bluerov2-heavy.yaml}\n");
    FAIL() << "a 6-DOF model for a 5-DOF plant was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("DOF set"), std::string::npos) << e.what();
  }
}

/// The built-in condition 1 with `vehicle_line` (indented under reference:) added to its
/// reference, read as if it were scenarios/paper/condition1.yaml of the source tree.
Scenario condition1_reference_with(const std::string& vehicle_line) {
  std::string text(*builtin_file("scenarios/paper/condition1.yaml"));
  const std::string at = "reference:\n";
  text.replace(text.find(at), at.size(), at + vehicle_line);
  return load_scenario_text(text, "edited condition1.yaml",
                            std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/paper");
}

TEST(Simulation, AnEq11ReferenceDrivesTheVehicleItNames) {
  const Scenario base = builtin_paper_scenario(1);
  const Scenario same = condition1_reference_with("  vehicle: ../../vehicles/paper-auv.yaml\n");
  EXPECT_NE(same.reference.model_file.find("paper-auv.yaml"), std::string::npos);
  // A heavier reference model: the plant and the controllers are the same, the desired
  // trajectory (tau_d through a heavier vehicle) is not.
  VehicleParameters heavier = base.vehicle;
  heavier.m *= 1.5;
  Scenario heavy = base;
  heavy.reference.model = heavier;
  const RunResult a = simulate(base, base.controllers[0]);
  const RunResult b = simulate(same, same.controllers[0]);
  const RunResult c = simulate(heavy, heavy.controllers[0]);
  EXPECT_EQ(a.metrics.IAE, b.metrics.IAE);  // naming the plant's own file changes nothing
  ASSERT_FALSE(a.log.empty());
  EXPECT_GT(std::abs(c.log.back().eta_d[kX] - a.log.back().eta_d[kX]), 0.1);
}

TEST(Simulation, AReferenceVehicleIsRefusedWithAGeometricReferenceOrAnotherDofSet) {
  try {
    condition1_reference_with("  vehicle: ../../vehicles/bluerov2-heavy.yaml\n");
    FAIL() << "a 6-DOF reference model for a 5-DOF plant was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("DOF set"), std::string::npos) << e.what();
  }
  std::string text =
      *read_text_file(std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/bluerov2/helix.yaml");
  const std::string at = "reference:\n";
  ASSERT_NE(text.find(at), std::string::npos);
  text.replace(text.find(at), at.size(), at + "  vehicle: ../../vehicles/bluerov2-heavy.yaml\n");
  try {
    load_scenario_text(text, "edited helix.yaml",
                       std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/bluerov2");
    FAIL() << "a vehicle with a geometric reference was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no vehicle with a geometric reference"),
              std::string::npos)
        << e.what();
  }
}

Scenario bluerov2(const std::string& name) {
  return load_scenario_file(std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/bluerov2/" + name);
}

TEST(Simulation, FdoNtsmcTracksTheBlueRov2HelixIn6DofWithinATenthOfAMetre) {
  const Scenario s = bluerov2("helix.yaml");
  ASSERT_EQ(s.dofs(), DofSet::all());
  const RunResult r = simulate(s, *s.find_controller("fdo-ntsmc"));
  ASSERT_EQ(r.status, RunStatus::Ok);
  ASSERT_TRUE(r.metrics.reached_settling_time);
  for (int i : {kX, kY, kZ}) EXPECT_LT(r.metrics.max_abs_error_after_settling[i], 0.1) << i;
  // and the roll the 5-DOF model cannot have is controlled too
  EXPECT_LT(r.metrics.max_abs_error_after_settling[kPhi], 0.05);
}

TEST(Simulation, HeadingIsCorrectedTheShortWayAcrossPlusMinusPi) {
  // Station keeping at psi_d = -3.13 rad from psi = +3.1 rad: 0.053 rad the short way round.
  std::string text =
      "vehicle: ../../vehicles/bluerov2-heavy.yaml\n"
      "simulation: {horizon: 10, log_decimation: 10}\n"
      "initial: {eta: [0, 0, 5, 0, 0, 3.1]}\n"
      "reference: {waypoints: {points: [{t: 0, pose: [0, 0, 5, 0, 0, -3.13]}, "
      "{t: 10, pose: [0, 0, 5, 0, 0, -3.13]}]}}\n"
      "controllers: {ntsmc: {ntsmc: {k: 1, kappa: 2}}, bsmc: {bsmc: {eps: 0.5, phi: 0.05}}}\n";
  const Scenario s = load_scenario_text(text, "wrap.yaml",
                                        std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/bluerov2");
  for (const ControllerConfig& c : s.controllers) {
    const RunResult r = simulate(s, c);
    ASSERT_EQ(r.status, RunStatus::Ok) << c.name;
    double lowest = 10, highest = -10;
    for (const LogRow& row : r.log) {
      // psi goes up through pi to -pi + ...: unwrap about pi
      const double psi = row.eta[kPsi] < 0 ? row.eta[kPsi] + 2 * kPi : row.eta[kPsi];
      lowest = std::min(lowest, psi);
      highest = std::max(highest, psi);
    }
    EXPECT_GT(lowest, 3.0) << c.name << ": turned the long way";
    EXPECT_LT(highest, 3.2) << c.name;
    EXPECT_LT(std::abs(r.log.back().eta_e[kPsi]), 0.01) << c.name;
    EXPECT_LT(r.metrics.max_abs_tau[kPsi], 5.0) << c.name << ": N m, a small turn needs little";
  }
}

TEST(Simulation, AReferenceThatReachesTheJSingularityIsTheReferencesFault) {
  std::string text =
      "vehicle: ../../vehicles/bluerov2-heavy.yaml\n"
      "simulation: {horizon: 10, log_decimation: 10}\n"
      "initial: {eta: [0, 0, 5, 0, 0, 0]}\n"
      "reference: {waypoints: {points: [{t: 0, pose: [0, 0, 5, 0, 0, 0]}, "
      "{t: 10, pose: [0, 0, 5, 0, 1.7, 0]}]}}\n"
      "controllers: {bsmc: {bsmc: {eps: 0.5, phi: 0.05}}}\n";
  const Scenario s = load_scenario_text(text, "pitch.yaml",
                                        std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/bluerov2");
  const RunResult r = simulate(s, s.controllers.front());
  ASSERT_EQ(r.status, RunStatus::Diverged);
  EXPECT_NE(r.divergence_cause.find("reference's fault"), std::string::npos) << r.divergence_cause;
  EXPECT_GT(r.diverged_at_s, 5.0);  // theta_d = 89 deg at about 6.4 s on the quintic
  EXPECT_LT(r.diverged_at_s, 8.0);
}

}  // namespace
}  // namespace uuvtrack
