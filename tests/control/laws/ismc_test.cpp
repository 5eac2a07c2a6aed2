// ISMC: the integral sliding variable starts at 0 and stays there (within the discrete-time
// band of the 1 ms control period) while the disturbance, bounded by rho, acts; without the
// switching term it leaves 0; with the tanh layer it stays inside phi atanh(|delta| / rho).

#include <gtest/gtest.h>

#include <cmath>

#include "support/baseline_support.h"

namespace uuvtrack {
namespace {

/// The largest |sigma| over the logged instants and the DOF set.
double largest_sigma(const std::string& gains) {
  const Scenario s = test::condition1_with("ismc: {ismc: " + gains + "}", 20, 1);
  const RunResult run = test::run_one(s);
  EXPECT_EQ(run.status, RunStatus::Ok);
  double most = 0;
  for (const LogRow& row : run.log)
    for (int i : s.dofs()) most = std::max(most, std::abs(row.s[i]));
  return most;
}

TEST(Ismc, TheSlidingVariableIsZeroFromTheStartAndStaysThere) {
  // condition 1: |delta| <= 0.6 < rho = 1, from the paper's initial error (0.4 m, 0.07 rad).
  // sign: sigma moves by at most (rho + |delta|) dt = 1.6e-3 per step across 0.
  EXPECT_LT(largest_sigma("{rho: 1, phi: 0}"), 4e-3);
}

TEST(Ismc, WithoutTheSwitchingTermTheDisturbanceDrivesItAway) {
  EXPECT_GT(largest_sigma("{rho: 0, phi: 0}"), 0.1);
}

TEST(Ismc, TheTanhLayerKeepsItInsideItsBand) {
  // sigma' = delta - rho tanh(sigma / phi) = 0 at |sigma| = phi atanh(|delta| / rho).
  const double band = 0.05 * std::atanh(0.6 / 1.0);
  const double most = largest_sigma("{rho: 1, phi: 0.05}");
  EXPECT_LT(most, band + 2e-3);
  EXPECT_GT(most, 0.5 * band);  // and the layer is used
}

TEST(Ismc, OnTheSurfaceTheErrorFollowsTheNominalPd) {
  const Scenario s = test::condition1_with("ismc: {ismc: {rho: 1, phi: 0}}", 20);
  const RunResult run = test::run_one(s);
  for (int i : s.dofs()) EXPECT_LT(std::abs(run.log.back().eta_e[i]), 1e-3) << i;
}

}  // namespace
}  // namespace uuvtrack
