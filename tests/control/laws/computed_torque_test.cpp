// Computed torque: with an exact model and no disturbance, each DOF's error follows the
// analytic response of eta_e'' + kd eta_e' + kp eta_e = 0 (the chosen poles); with a wrong
// model it does not.

#include <gtest/gtest.h>

#include <cmath>

#include "support/baseline_support.h"

namespace uuvtrack {
namespace {

/// The solution of e'' + kd e' + kp e = 0 from e(0) = e0, e'(0) = v0, underdamped
/// (kd^2 < 4 kp): poles -kd/2 +- j w, w = sqrt(kp - kd^2/4).
double second_order(double kp, double kd, double e0, double v0, double t) {
  const double sigma = kd / 2.0, w = std::sqrt(kp - sigma * sigma);
  return std::exp(-sigma * t) * (e0 * std::cos(w * t) + (v0 + sigma * e0) / w * std::sin(w * t));
}

/// Largest |eta_e - analytic| over the run and the DOF set, and the largest |eta_e(0)|.
std::pair<double, double> deviation(const std::string& model) {
  test::Regulation r;
  r.horizon = 8;
  r.delta = "[0, 0, 0, 0, 0]";
  r.controllers = "ct: {type: computed-torque, computed-torque: {kp: 4, kd: 2}" + model + "}";
  const Scenario s = test::regulation_scenario(r);
  const RunResult run = test::run_one(s);
  EXPECT_EQ(run.status, RunStatus::Ok);
  const LogRow& first = run.log.front();
  double worst = 0, scale = 0;
  for (int i : s.dofs()) {
    scale = std::max(scale, std::abs(first.eta_e[i]));
    for (const LogRow& row : run.log)
      worst = std::max(worst, std::abs(row.eta_e[i] - second_order(4, 2, first.eta_e[i],
                                                                   first.omega_e[i], row.t)));
  }
  return {worst, scale};
}

TEST(ComputedTorque, WithAnExactModelTheErrorFollowsTheChosenPoles) {
  const auto [worst, scale] = deviation("");
  EXPECT_GT(scale, 0.2);
  // The only departure is the zero-order hold of the 1 ms control period.
  EXPECT_LT(worst, 2e-3 * scale);
}

TEST(ComputedTorque, WithAWrongModelItDoesNot) {
  const auto [worst, scale] = deviation(", model: {scale: {mass: 0.6, added_mass: 0.6}}");
  EXPECT_GT(worst, 2e-2 * scale);
}

}  // namespace
}  // namespace uuvtrack
