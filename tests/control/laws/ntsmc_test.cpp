// NTSMC (Eqs. 19-23) on the nominal model without disturbance reaches s = 0 and zero tracking
// error in finite time: below 1e-6 well before the horizon, not as a slow exponential tail.

#include "uuvtrack/control/laws/ntsmc.h"

#include <gtest/gtest.h>

#include "support/test_support.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {
namespace {

/// The first logged time after which max|x| stays below `level`, or -1.
template <typename Get>
double time_below_for_good(const std::vector<LogRow>& log, double level, Get get) {
  double since = -1;
  for (const LogRow& row : log) {
    if (get(row).cwiseAbs().maxCoeff() < level) {
      if (since < 0) since = row.t;
    } else {
      since = -1;
    }
  }
  return since;
}

TEST(Ntsmc, ReachesZeroErrorInFiniteTimeWithoutDisturbance) {
  Scenario s = test::paper_scenario_with(1, "log_decimation: 10", "log_decimation: 1");
  s.disturbance = Disturbance{};  // nominal: delta = 0
  const RunResult r = simulate(s, *s.find_controller("ntsmc"));
  ASSERT_EQ(r.status, RunStatus::Ok);
  const auto s_of = [](const LogRow& row) { return row.s; };
  const auto e_of = [](const LogRow& row) { return row.eta_e; };
  const double t_s = time_below_for_good(r.log, 1e-6, s_of);
  const double t_e = time_below_for_good(r.log, 1e-6, e_of);
  const double t_e_milli = time_below_for_good(r.log, 1e-3, e_of);
  // Observed on the paper's vehicle (1 ms control period): |s| < 1e-6 from t = 0.46 s (the
  // surface is reached), then |eta_e| < 1e-3 from 3.80 s and < 1e-6 from 4.49 s: the last three
  // decades take 0.7 s.
  RecordProperty("reaching_time_s", std::to_string(t_s));
  EXPECT_GT(t_s, 0.0);
  EXPECT_GT(t_e, 0.0);
  EXPECT_LT(t_s, 20.0) << "horizon 60 s";
  EXPECT_LT(t_e, 20.0);
  // An exponential tail with the same 1e-3 crossing would need ~ln(1000) time constants more;
  // finite-time convergence covers 1e-3 -> 1e-6 in a short time.
  EXPECT_LT(t_e - t_e_milli, 3.0) << "1e-3 at " << t_e_milli << " s, 1e-6 at " << t_e << " s";
  // And once reached, it stays: over the last 10 s the error is at the sampling floor
  // (observed 2.8e-8, from holding tau over the 1 ms control period).
  double tail = 0;
  for (const LogRow& row : r.log)
    if (row.t > 50) tail = std::max(tail, row.eta_e.cwiseAbs().maxCoeff());
  EXPECT_LT(tail, 1e-7);
  std::cout << "NTSMC reaching: |s| < 1e-6 from t = " << t_s
            << " s, |eta_e| < 1e-6 from t = " << t_e << " s (|eta_e| < 1e-3 from " << t_e_milli
            << " s)\n";
}

TEST(Ntsmc, SlidingVariableFollowsEq19) {
  NtsmcController c(NtsmcGains{}, std::nullopt);
  const VehicleModel model(test::full_vehicle());
  TrackingError e;
  e.model = &model;
  e.eta_e = (Vec6() << 0.1, -0.2, 0.0, 0.7, 0.3, -0.4).finished();
  e.omega_e = (Vec6() << -0.5, 0.25, 0.0, 0.3, -1.0, 2.0).finished();
  c.compute(e);
  for (int i = 0; i < kMaxDofs; ++i)
    EXPECT_NEAR(c.s()[i], e.eta_e[i] + 2.0 * sig(e.omega_e[i], 7.0 / 5.0), 1e-15);
}

}  // namespace
}  // namespace uuvtrack
