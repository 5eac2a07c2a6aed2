// The observer's truth delta_true (src/simulation/observer_truth.h): the scenario's delta in the
// paper's conditions, what the controller's model misses otherwise, and what fdo_rms_error
// measures on the real-plant helix.

#include "simulation/observer_truth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {
namespace {

TEST(ObserverTruth, InThePapersConditionsItIsTheScenariosDeltaTo1e9) {
  for (int condition : {1, 2, 3}) {
    Scenario s = builtin_paper_scenario(condition);
    s.simulation.horizon_s = condition == 2 ? 36.0 : 12.0;  // condition 2: into its step
    const ControllerConfig& c = *s.find_controller("fdo-ntsmc");
    const RunResult r = simulate(s, c);
    ASSERT_EQ(r.status, RunStatus::Ok);
    EXPECT_FALSE(r.delta_true_computed) << condition;
    const VehicleModel plant(s.vehicle), model(c.model);
    double worst = 0;
    for (const LogRow& row : r.log) {
      // The general formula on the logged state, force and delta...
      const Attitude a(row.eta);
      const Vec6 nu_dot = plant.nu_dot(a, row.nu, row.tau, row.delta);
      const Vec6 general = detail::observer_truth(model, a, row.nu, row.tau, nu_dot);
      worst = std::max(worst, (general - row.delta).cwiseAbs().maxCoeff());
      // ...and the loop's (which then takes delta itself: the same bits).
      ASSERT_EQ(row.delta_true, row.delta) << condition << " t = " << row.t;
    }
    EXPECT_LT(worst, 1e-9) << condition;
    EXPECT_GT(r.log.back().delta.cwiseAbs().maxCoeff(), 0.1) << "a delta to compare with";
  }
}

TEST(ObserverTruth, WithAWrongModelItIsTheMotionLessTheModelsPrediction) {
  // Condition 1 with the controller's model 20 % light and 20 % too damped: delta_true is then
  // not delta. Measured here from the motion itself, by a forward difference of the inertial
  // velocity J(eta) nu over a control period, less J M^-1 tau + Theta of the controller's model.
  std::string text(*builtin_file("scenarios/paper/condition1.yaml"));
  const std::string at = "    fdo: {beta1: 2.2, beta2: 2.6, beta3: 0.8, L: 30}\n";
  text.replace(text.find(at), at.size(), at + "    model: {scale: {mass: 0.8, damping: 1.2}}\n");
  Scenario s = load_scenario_text(text, "edited condition1.yaml",
                                  std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/paper");
  s.simulation.horizon_s = 5.0;
  s.simulation.log_decimation = 1;
  const ControllerConfig& c = *s.find_controller("fdo-ntsmc");
  const RunResult r = simulate(s, c);
  ASSERT_EQ(r.status, RunStatus::Ok);
  EXPECT_TRUE(r.delta_true_computed);
  const VehicleModel model(c.model);
  const double T = s.simulation.control_period_s;
  double worst = 0, differs = 0;
  for (size_t k = 0; k + 2 < r.log.size(); ++k) {
    const LogRow &now = r.log[k], &next = r.log[k + 1];
    const Attitude a(now.eta), a_next(next.eta);
    const Vec6 measured =
        (model.J_times(a_next, next.nu) - model.J_times(a, now.nu)) / T -
        model.J_times(a, model.M_inv_times(now.tau)) - model.Theta(a, now.nu);
    worst = std::max(worst, (measured - now.delta_true).cwiseAbs().maxCoeff());
    differs = std::max(differs, (now.delta_true - now.delta).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 5e-3);  // the forward difference's O(T) error
  EXPECT_GT(differs, 0.1);  // and the scenario's delta would not pass
}

TEST(ObserverTruth, OnTheRealPlantHelixFdoRmsErrorMeasuresZ1AgainstIt) {
  // The current is all the disturbance there: the scenario's delta is zero, delta_true is the
  // current's drag as the controller's model misses it, and z1 follows it in x and y.
  Scenario s = load_scenario_file(std::string(UUVTRACK_SOURCE_DIR) +
                                  "/scenarios/bluerov2/helix-real-plant.yaml");
  s.simulation.horizon_s = 40.0;
  const RunResult r = simulate(s, *s.find_controller("fdo-ntsmc"));
  ASSERT_EQ(r.status, RunStatus::Ok);
  ASSERT_TRUE(r.delta_true_computed);
  ASSERT_TRUE(r.metrics.fdo_rms_error.has_value());
  Vec6 z1_sq = Vec6::Zero(), error_sq = Vec6::Zero();
  for (const LogRow& row : r.log) {
    EXPECT_EQ(row.delta, Vec6::Zero());
    z1_sq += row.z1.cwiseAbs2();
    error_sq += (row.z1 - row.delta_true).cwiseAbs2();
  }
  const double n = static_cast<double>(r.log.size());
  for (int i : {kX, kY}) {
    const double rms_z1 = std::sqrt(z1_sq[i] / n), rms_error = std::sqrt(error_sq[i] / n);
    EXPECT_LT(rms_error, 0.5 * rms_z1) << i;  // z1 follows delta_true, not the zero delta
    EXPECT_NEAR((*r.metrics.fdo_rms_error)[i], rms_error, 0.2 * rms_error) << i;
  }
}

}  // namespace
}  // namespace uuvtrack
