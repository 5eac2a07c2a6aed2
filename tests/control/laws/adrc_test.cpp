// ADRC: the extended state observer's estimate z3 converges to a constant disturbance (exact
// model), in regulation and while tracking condition 1's reference; then the error goes to 0.

#include <gtest/gtest.h>

#include <cmath>

#include "support/baseline_support.h"

namespace uuvtrack {
namespace {

const Vec6 kDelta = (Vec6() << 0.5, -0.4, 0.3, 0.0, 0.2, -0.3).finished();

void expect_estimate_converges(const Scenario& s, double after_s) {
  const RunResult run = test::run_one(s);
  ASSERT_EQ(run.status, RunStatus::Ok);
  EXPECT_GT(std::abs(run.log.front().z1[kX] - kDelta[kX]), 0.4);  // starts knowing nothing
  for (const LogRow& row : run.log) {
    if (row.t < after_s) continue;
    for (int i : s.dofs()) ASSERT_NEAR(row.z1[i], kDelta[i], 1e-3) << "t " << row.t << " " << i;
  }
  for (int i : s.dofs()) EXPECT_LT(std::abs(run.log.back().eta_e[i]), 1e-3) << i;
}

TEST(Adrc, TheObserverEstimateConvergesToAConstantDisturbance) {
  test::Regulation r;
  r.controllers = "adrc: {}";
  expect_estimate_converges(test::regulation_scenario(r), 3.0);
}

TEST(Adrc, AlsoWhileTrackingAMovingReference) {
  std::string text(*builtin_file("scenarios/paper/condition1.yaml"));
  // condition 1 with delta replaced by the constant kDelta
  const size_t from = text.find("disturbance:");
  text = text.substr(0, from) + "disturbance: {delta: [0.5, -0.4, 0.3, 0.2, -0.3]}\n" +
         "controllers:\n  adrc: {}\n";
  text.replace(text.find("horizon: 60"), 11, "horizon: 20");
  expect_estimate_converges(load_scenario_text(text, "condition1 constant delta", "scenarios/paper",
                                               builtin_file_reader()),
                            3.0);
}

}  // namespace
}  // namespace uuvtrack
