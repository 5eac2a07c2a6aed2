// A run with the estimator: the shipped navigation scenarios run, the ESKF is consistent on
// them (mean NEES within [d/2, 2d], d = 15), its estimate is what the controller sees, and the
// fixes' gate rejects the injected outliers. The runs without an estimator are checked bit for
// bit by the other simulation tests and the paper regression.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/simulation/simulation.h"
#include "support/test_support.h"

namespace uuvtrack {
namespace {

using test::kSource;

using Kind = AidingMeasurement::Kind;

void expect_consistent(const std::string& file, const std::string& controller) {
  const Scenario s = load_scenario_file(kSource + "/scenarios/bluerov2/" + file);
  ASSERT_TRUE(s.estimator);
  const RunResult r = simulate(s, *s.find_controller(controller));
  ASSERT_EQ(r.status, RunStatus::Ok) << r.divergence_cause;
  ASSERT_TRUE(r.estimation);
  const EstimationMetrics& e = *r.estimation;
  const double d = e.nees_dimension;
  EXPECT_EQ(d, 15);
  EXPECT_GT(e.mean_nees, 0.5 * d) << file << " " << controller;
  EXPECT_LT(e.mean_nees, 2.0 * d) << file << " " << controller;
  // Navigation-grade: centimetres and a small fraction of a degree.
  for (int i = 0; i < 3; ++i) EXPECT_LT(e.rms_eta[i], 0.3) << i;
  for (int i = 3; i < 6; ++i) EXPECT_LT(e.rms_eta[i], 0.02) << i;
  const AidingStatistics& usbl = e.sensors[static_cast<size_t>(Kind::Usbl)];
  EXPECT_GT(usbl.received, 100);
  EXPECT_GT(usbl.rejected, 0);  // 3 % of the fixes are 20 m outliers
  EXPECT_LT(usbl.rejected, usbl.received / 10);
  std::printf("%s %s: mean NEES %.2f, RMS x %.3f y %.3f z %.3f psi %.4f, USBL rejected %ld/%ld\n",
              file.c_str(), controller.c_str(), e.mean_nees, e.rms_eta[0], e.rms_eta[1],
              e.rms_eta[2], e.rms_eta[5], usbl.rejected, usbl.received);
}

TEST(NavigationRun, TheEskfIsConsistentOnTheHelix) {
  expect_consistent("helix-nav.yaml", "fdo-ntsmc");
}

TEST(NavigationRun, TheEskfIsConsistentInStationKeeping) {
  expect_consistent("station-keeping-nav.yaml", "fdo-ntsmc");
  expect_consistent("station-keeping-nav.yaml", "pid");
}

// In waves the IMU must feel the waves' force: fed the plant's acceleration without it, this
// run diverged (FDO-NTSMC at 25.2 s, |theta| at 89 deg).
TEST(NavigationRun, TheEskfIsConsistentInWaves) {
  expect_consistent("station-keeping-nav-waves.yaml", "fdo-ntsmc");
}

TEST(NavigationRun, TheControllerSeesTheEstimateNotTheTruth) {
  const Scenario s = load_scenario_file(kSource + "/scenarios/bluerov2/helix-nav.yaml");
  const RunResult r = simulate(s, *s.find_controller("pid"));
  ASSERT_GT(r.log.size(), 100u);
  double differs = 0;
  for (const LogRow& row : r.log) {
    differs = std::max(differs, (row.eta_m - row.eta).head<3>().norm());
    EXPECT_TRUE(std::isfinite(row.estimation.nees));
  }
  EXPECT_GT(differs, 0.01);  // the estimate is not the truth...
  EXPECT_LT(differs, 1.0);   // ...but near it (the initial error is 0.73 m)
}

TEST(NavigationRun, SameSeedSameRunBitForBit) {
  const Scenario s = load_scenario_file(kSource + "/scenarios/bluerov2/station-keeping-nav.yaml");
  const RunResult a = simulate(s, *s.find_controller("ismc"));
  const RunResult b = simulate(s, *s.find_controller("ismc"));
  ASSERT_EQ(a.log.size(), b.log.size());
  for (size_t i = 0; i < a.log.size(); ++i) ASSERT_EQ(a.log[i].eta_m, b.log[i].eta_m) << i;
}

}  // namespace
}  // namespace uuvtrack
