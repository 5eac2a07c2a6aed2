// PID: the integral removes a constant disturbance's steady-state error (a PD keeps the
// analytic offset delta / kp); back-calculation limits the windup under actuator limits.

#include <gtest/gtest.h>

#include <cmath>

#include "support/baseline_support.h"

namespace uuvtrack {
namespace {

const Vec6 kDelta = (Vec6() << 0.5, -0.4, 0.3, 0.0, 0.2, -0.3).finished();

TEST(Pid, TheIntegralRemovesAConstantDisturbancesSteadyStateError) {
  test::Regulation r;
  r.horizon = 40;
  r.controllers =
      "pid: {pid: {kp: 3, ki: 1, kd: 3}}\n  pd: {type: pid, pid: {kp: 3, ki: 0, kd: 3}}";
  const Scenario s = test::regulation_scenario(r);
  const RunResult pid = test::run_one(s, "pid"), pd = test::run_one(s, "pd");
  ASSERT_EQ(pid.status, RunStatus::Ok);
  ASSERT_EQ(pd.status, RunStatus::Ok);
  const Vec6 e_pid = pid.log.back().eta_e, e_pd = pd.log.back().eta_e;
  for (int i : s.dofs()) {
    SCOPED_TRACE(kPoseNames[static_cast<size_t>(i)]);
    EXPECT_LT(std::abs(e_pid[i]), 1e-3);  // the initial error is 0.2-0.5
    if (i == kTheta) continue;            // pitch also carries the restoring moment
    // At rest 0 = -kp e + delta (no restoring force in x, y, z, psi): e = delta / kp.
    EXPECT_NEAR(e_pd[i], kDelta[i] / 3.0, 2e-3);
  }
}

TEST(Pid, BackCalculationLimitsTheOvershootOfASaturatedStep) {
  test::Regulation r;
  r.horizon = 30;
  r.delta = "[0, 0, 0, 0, 0]";
  r.nu = "[0, 0, 0, 0, 0]";
  r.eta = "[10, 7.0, 3.0, 0, 0.1]";  // 5.5 m behind in surge
  r.actuator = "{tau_max: [60, 250, 250, 50, 50]}";
  r.controllers = "aw: {type: pid, pid: {kb: 2}}\n  windup: {type: pid, pid: {kb: 0}}";
  const Scenario s = test::regulation_scenario(r);
  const auto overshoot = [&](const std::string& name) {
    const RunResult run = test::run_one(s, name);
    EXPECT_EQ(run.status, RunStatus::Ok);
    double most = 0;
    for (const LogRow& row : run.log) most = std::max(most, row.eta_e[kX]);  // past the target
    return most;
  };
  const double with = overshoot("aw"), without = overshoot("windup");
  EXPECT_GT(without, 0.5);  // the windup is real: the integral of 5.5 m over seconds
  EXPECT_LT(with, 0.5 * without);
}

}  // namespace
}  // namespace uuvtrack
