// The paper's claims (Section 3) as properties of our runs of its three conditions.

#include <gtest/gtest.h>

#include <map>

#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {
namespace {

/// Each condition's three runs, computed once for all tests of this file.
const std::map<std::string, RunResult>& runs(int condition) {
  static std::map<int, std::map<std::string, RunResult>> cache;
  auto& entry = cache[condition];
  if (entry.empty()) {
    const Scenario s = builtin_paper_scenario(condition);
    for (const ControllerConfig& c : s.controllers) entry.emplace(c.name, simulate(s, c));
  }
  return entry;
}

/// max |eta_e| over all DOF for t in [from, to), from the log.
double max_pose_error(const RunResult& r, double from, double to) {
  double worst = 0;
  for (const LogRow& row : r.log)
    if (row.t >= from && row.t < to) worst = std::max(worst, row.eta_e.cwiseAbs().maxCoeff());
  return worst;
}

TEST(PaperClaims, Condition1FdoNtsmcHasTheLowestItaeInEveryDof) {
  const auto& r = runs(1);
  for (const char* name : {"fdo-ntsmc", "ntsmc", "bsmc"})
    ASSERT_EQ(r.at(name).status, RunStatus::Ok) << name;
  const Vec6& fdo = r.at("fdo-ntsmc").metrics.ITAE;
  for (int i : DofSet::paper()) {
    EXPECT_LT(fdo[i], r.at("ntsmc").metrics.ITAE[i]) << kPoseNames[static_cast<size_t>(i)];
    EXPECT_LT(fdo[i], r.at("bsmc").metrics.ITAE[i]) << kPoseNames[static_cast<size_t>(i)];
  }
}

TEST(PaperClaims, Condition2FdoNtsmcHasTheLowestItaeInEveryDof) {
  const auto& r = runs(2);
  const RunResult& fdo = r.at("fdo-ntsmc");
  ASSERT_EQ(fdo.status, RunStatus::Ok);
  for (const char* name : {"ntsmc", "bsmc"}) {
    const RunResult& other = r.at(name);
    // A diverged baseline is worse than any finite ITAE; its partial ITAE is compared anyway.
    for (int i : DofSet::paper())
      EXPECT_TRUE(other.status == RunStatus::Diverged ||
                  fdo.metrics.ITAE[i] < other.metrics.ITAE[i])
          << name << " " << kPoseNames[static_cast<size_t>(i)];
  }
}

TEST(PaperClaims, UnderTheStepOnlyFdoNtsmcKeepsTracking) {
  const auto& r = runs(2);
  // Observed: FDO-NTSMC 0.064; NTSMC 1.58 (it then diverges in pitch at 33.7 s); BSMC 1.44.
  EXPECT_LT(max_pose_error(r.at("fdo-ntsmc"), 30.0, 40.0), 0.1);
  EXPECT_GT(max_pose_error(r.at("ntsmc"), 30.0, 40.0), 1.0);
  EXPECT_GT(max_pose_error(r.at("bsmc"), 30.0, 40.0), 1.0);
}

TEST(PaperClaims, TheObserverFollowsTheStepShortlyAfterItStartsAndEnds) {
  const RunResult& fdo = runs(2).at("fdo-ntsmc");
  for (const LogRow& row : fdo.log) {
    const bool settled = (row.t > 32.0 && row.t < 40.0) || row.t > 42.0;
    if (settled) {
      ASSERT_LT((row.z1 - row.delta).cwiseAbs().maxCoeff(), 0.01) << "t = " << row.t;
    }
  }
}

TEST(PaperClaims, Condition3NeverExceedsTheLimitsAndBsmcChattersMore) {
  const Scenario s = builtin_paper_scenario(3);
  ASSERT_TRUE(s.tau_max.has_value());
  const auto& r = runs(3);
  for (const auto& [name, run] : r) {
    ASSERT_EQ(run.status, RunStatus::Ok) << name;
    for (int i : DofSet::paper()) EXPECT_LE(run.metrics.max_abs_tau[i], (*s.tau_max)[i]) << name;
    for (const LogRow& row : run.log)
      ASSERT_TRUE(((row.tau.cwiseAbs() - *s.tau_max).array() <= 0.0).all())
          << name << " t = " << row.t;
  }
  // The limits bite: the initial transient asks for more than the limit.
  EXPECT_GT(r.at("fdo-ntsmc").metrics.fraction_at_limit.maxCoeff(), 0.0);
  for (int i : DofSet::paper())
    EXPECT_GT(r.at("bsmc").metrics.tau_total_variation[i],
              r.at("fdo-ntsmc").metrics.tau_total_variation[i])
        << kPoseNames[static_cast<size_t>(i)];
}

}  // namespace
}  // namespace uuvtrack
