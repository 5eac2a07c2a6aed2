// Metrics on analytic error and control histories.

#include "uuvtrack/simulation/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uuvtrack {
namespace {

TEST(Metrics, IntegralsOfALinearErrorAreExact) {
  // e(t) = 2 t on [0, 3] sampled at 1 ms: trapezoids are exact for IAE, ITAE has O(h^2) error.
  MetricsAccumulator acc(1.0, std::nullopt, false);
  const double h = 1e-3;
  for (int k = 0; k <= 3000; ++k) acc.add_error(k * h, Vec6::Constant(2.0 * k * h));
  const Metrics m = acc.finish();
  EXPECT_NEAR(m.IAE[0], 9.0, 1e-9);    // int 2t = t^2
  EXPECT_NEAR(m.ITAE[0], 18.0, 1e-5);  // int 2t^2 = 2t^3/3
  EXPECT_NEAR(m.ISE[0], 36.0, 1e-4);   // int 4t^2 = 4t^3/3
  EXPECT_NEAR(m.RMS_error[0], std::sqrt(12.0), 1e-5);
  EXPECT_NEAR(m.max_abs_error_after_settling[0], 6.0, 1e-12);
  EXPECT_NEAR(m.duration_s, 3.0, 1e-12);
  EXPECT_FALSE(m.fdo_rms_error.has_value());
}

TEST(Metrics, ErrorNormsIntegrateThePositionAndAttitudeErrorsLengths) {
  // Position error (3 t, 4 t, 0): its norm is 5 t; attitude error (0, t, -t): sqrt(2) t. On
  // [0, 2] the trapezoids are exact: int 5 t = 10, int sqrt(2) t = 2 sqrt(2).
  MetricsAccumulator acc(1.0, std::nullopt, false);
  const double h = 1e-3;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * h;
    Vec6 e;
    e << 3 * t, 4 * t, 0, 0, t, -t;
    acc.add_error(t, e);
  }
  const Metrics m = acc.finish();
  EXPECT_NEAR(m.IAE_position_norm, 10.0, 1e-9);
  EXPECT_NEAR(m.IAE_attitude_norm, 2 * std::sqrt(2.0), 1e-9);
  // Not the sums of the per-DOF IAEs (7 and 4): a norm, not a sum.
  EXPECT_GT(m.IAE[0] + m.IAE[1], m.IAE_position_norm + 3.0);
}

TEST(Metrics, ControlEffortVariationAndLimits) {
  const Vec6 limit = Vec6::Constant(10.0);
  MetricsAccumulator acc(0.0, limit, true);
  // tau alternates +12 (commanded, clipped to 10) and -4, 0.5 s each, four times.
  for (int k = 0; k < 4; ++k) {
    const bool high = k % 2 == 0;
    acc.add_control(Vec6::Constant(high ? 12.0 : -4.0), Vec6::Constant(high ? 10.0 : -4.0), 0.5);
    acc.add_observer_error(Vec6::Constant(high ? 0.3 : -0.3));
  }
  const Metrics m = acc.finish();
  EXPECT_DOUBLE_EQ(m.control_effort[2], 2 * 0.5 * 10 + 2 * 0.5 * 4);
  EXPECT_DOUBLE_EQ(m.tau_total_variation[2], 3 * 14.0);
  EXPECT_DOUBLE_EQ(m.max_abs_tau[2], 10.0);
  EXPECT_DOUBLE_EQ(m.fraction_at_limit[2], 0.5);
  ASSERT_TRUE(m.fdo_rms_error.has_value());
  EXPECT_NEAR((*m.fdo_rms_error)[1], 0.3, 1e-15);
}

}  // namespace
}  // namespace uuvtrack
