// Super-twisting: with an exact model the surface s reaches 0 in finite time and stays there
// under condition 1's delta(t) (|delta'| <= 1.13 < L = 1.8), v tends to -delta, and the control
// is continuous: its per-step change is a small fraction of a switching controller's jumps.

#include <gtest/gtest.h>

#include <cmath>

#include "support/baseline_support.h"

namespace uuvtrack {
namespace {

TEST(SuperTwisting, TheSurfaceReachesZeroInFiniteTimeAndStays) {
  const Scenario s = test::condition1_with("super-twisting: {}", 20, 1);
  const RunResult run = test::run_one(s);
  ASSERT_EQ(run.status, RunStatus::Ok);
  // The last instant with |s| above 1e-3 on some DOF: the reaching time.
  double reached = 0, initial = 0;
  for (int i : s.dofs()) initial = std::max(initial, std::abs(run.log.front().s[i]));
  for (const LogRow& row : run.log)
    for (int i : s.dofs())
      if (std::abs(row.s[i]) > 1e-3) reached = row.t;
  EXPECT_GT(initial, 0.3);
  EXPECT_LT(reached, 6.0);
  // After it, eta_e decays as exp(-c t) with c = 1: below 1e-3 m by t = 20 s.
  for (int i : s.dofs()) EXPECT_LT(std::abs(run.log.back().eta_e[i]), 2e-3) << i;
}

/// The largest change of tau_i between consecutive control instants after 0.5 s, over the
/// DOFs, with the control period (and plant step) `period`.
double largest_step(const std::string& controller, const std::string& period) {
  std::string body = controller + ": {}";
  Scenario s = test::condition1_with(body, 4, 1);
  std::string text = s.source_text;
  for (const char* key : {"plant_step: 0.001", "control_period: 0.001"}) {
    const std::string k(key);
    text.replace(text.find(k), k.size(), k.substr(0, k.find(':') + 2) + period);
  }
  s = load_scenario_text(text, "condition1 edited", "scenarios/paper", builtin_file_reader());
  const RunResult run = test::run_one(s);
  EXPECT_EQ(run.status, RunStatus::Ok);
  double most = 0;
  for (size_t k = 1; k < run.log.size(); ++k)
    if (run.log[k].t > 0.5)
      for (int i : run.dofs)
        most = std::max(most, std::abs(run.log[k].tau[i] - run.log[k - 1].tau[i]));
  return most;
}

TEST(SuperTwisting, TheControlIsContinuous) {
  // A continuous control changes less per step as the step shrinks; a switching one does not.
  const double sta = largest_step("super-twisting", "0.001");
  const double sta_fine = largest_step("super-twisting", "0.00025");
  const double bsmc = largest_step("bsmc", "0.001");
  const double bsmc_fine = largest_step("bsmc", "0.00025");
  // BSMC's sign(z2) switches: jumps of 2 eps M = 2 x 215 N at any step.
  EXPECT_GT(bsmc, 200.0);
  EXPECT_GT(bsmc_fine, 200.0);
  // STA: |d tau| <= M (k1 sqrt(2 |ds|) + k2 dt + smooth terms' change), at least Hoelder 1/2.
  EXPECT_LT(sta, 0.05 * bsmc);
  EXPECT_LT(sta_fine, 0.5 * sta);
}

}  // namespace
}  // namespace uuvtrack
