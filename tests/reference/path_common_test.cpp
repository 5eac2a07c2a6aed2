// The ramped path time: a C2 blend from rest to the full path speed.

#include "uuvtrack/reference/path_common.h"

#include <gtest/gtest.h>

namespace uuvtrack {
namespace {

TEST(RampedTime, WithoutARampIsTheTime) {
  for (double t : {0.0, 0.3, 17.0}) {
    const RampedTime r = ramped_time(t, 0.0);
    EXPECT_EQ(r.tau, t);
    EXPECT_EQ(r.tau_dot, 1.0);
    EXPECT_EQ(r.tau_ddot, 0.0);
  }
}

TEST(RampedTime, StartsAtRestAndEndsHalfARampBehind) {
  const double ramp = 8.0;
  const RampedTime start = ramped_time(0.0, ramp);
  EXPECT_EQ(start.tau, 0.0);
  EXPECT_EQ(start.tau_dot, 0.0);
  EXPECT_EQ(start.tau_ddot, 0.0);
  // Halfway the smoothstep speed is 1/2 and the path time is T_r (1/8 - 1/32) = 3 T_r / 32.
  const RampedTime half = ramped_time(4.0, ramp);
  EXPECT_DOUBLE_EQ(half.tau_dot, 0.5);
  EXPECT_DOUBLE_EQ(half.tau, 3.0 * ramp / 32.0);
  EXPECT_DOUBLE_EQ(half.tau_ddot, 1.5 / ramp);  // 6 s (1 - s) / T_r, s = 1/2
  const RampedTime after = ramped_time(20.0, ramp);
  EXPECT_DOUBLE_EQ(after.tau, 20.0 - ramp / 2);
  EXPECT_EQ(after.tau_dot, 1.0);
  EXPECT_EQ(after.tau_ddot, 0.0);
}

TEST(RampedTime, IsC2AcrossTheRampEnd) {
  const double ramp = 5.0, e = 1e-9;
  const RampedTime before = ramped_time(ramp - e, ramp), after = ramped_time(ramp + e, ramp);
  EXPECT_NEAR(before.tau, after.tau, 1e-8);
  EXPECT_NEAR(before.tau_dot, after.tau_dot, 1e-8);
  EXPECT_NEAR(before.tau_ddot, after.tau_ddot, 1e-8);
}

TEST(RampedTime, RatesAreFiniteDifferences) {
  const double ramp = 3.0, h = 1e-6;
  for (double t = 0.05; t < 4.0; t += 0.173) {
    const RampedTime r = ramped_time(t, ramp);
    const RampedTime p = ramped_time(t + h, ramp), m = ramped_time(t - h, ramp);
    EXPECT_NEAR(r.tau_dot, (p.tau - m.tau) / (2 * h), 1e-8) << t;
    EXPECT_NEAR(r.tau_ddot, (p.tau_dot - m.tau_dot) / (2 * h), 1e-7) << t;
  }
}

TEST(PathParameters, BadValuesAreNamed) {
  try {
    require_parameter(false, "helix", "radius", -2, "> 0 m");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "helix: radius = -2: expected > 0 m");
  }
  EXPECT_NO_THROW(require_parameter(true, "helix", "radius", 2, "> 0 m"));
}

}  // namespace
}  // namespace uuvtrack
