// Thruster dynamics: the lag's exact step response, the rate limit, the force limits.

#include "uuvtrack/actuation/thruster_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace uuvtrack {
namespace {

Thruster thruster(double f_min, double f_max) {
  Thruster t;
  t.direction = Vec3::UnitX();
  t.f_min = f_min;
  t.f_max = f_max;
  return t;
}

TEST(ThrusterDynamics, WithoutLagOrRateLimitTheForceIsTheClampedCommand) {
  ThrusterDynamics d({thruster(-3, 5)});
  const ThrustVector cmd = ThrustVector::Constant(1, 4.25);
  EXPECT_EQ(d.step(cmd, 1e-3)[0], 4.25);
  EXPECT_EQ(d.step(ThrustVector::Constant(1, 9.0), 1e-3)[0], 5.0);
  EXPECT_EQ(d.step(ThrustVector::Constant(1, -9.0), 1e-3)[0], -3.0);
}

TEST(ThrusterDynamics, LagStepResponseIsTheExactExponential) {
  Thruster t = thruster(-50, 50);
  t.time_constant = 0.2;  // s
  ThrusterDynamics d({t});
  const double h = 1e-3, f_cmd = 10.0;
  for (int k = 1; k <= 2000; ++k) {
    const double f = d.step(ThrustVector::Constant(1, f_cmd), h)[0];
    ASSERT_NEAR(f, f_cmd * (1 - std::exp(-k * h / 0.2)), 1e-12) << k;
  }
  // And the response does not depend on how the time is cut into steps.
  ThrusterDynamics coarse({t});
  for (int k = 0; k < 20; ++k) coarse.step(ThrustVector::Constant(1, f_cmd), 0.1);
  EXPECT_NEAR(coarse.force()[0], d.force()[0], 1e-12);
}

TEST(ThrusterDynamics, RateLimitIsRespected) {
  Thruster t = thruster(-50, 50);
  t.rate_limit = 50.0;  // N/s
  ThrusterDynamics d({t});
  const double h = 1e-3;
  // From 0 to 40 N at 50 N/s: a ramp of 0.05 N per step, reached after 800 steps.
  for (int k = 1; k <= 1000; ++k) {
    const double f = d.step(ThrustVector::Constant(1, 40.0), h)[0];
    ASSERT_NEAR(f, std::min(0.05 * k, 40.0), 1e-12) << k;
  }
}

TEST(ThrusterDynamics, LimitsAndRateHoldUnderRandomCommands) {
  std::vector<Thruster> ts;
  for (int i = 0; i < 8; ++i) {
    Thruster t = thruster(-40.2, 51.5);
    if (i % 2 == 0) t.time_constant = 0.05 + 0.02 * i;
    if (i % 3 == 0) t.rate_limit = 200.0 + 30 * i;
    ts.push_back(t);
  }
  ThrusterDynamics d(ts);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-200, 200);
  const double h = 2e-3;
  ThrustVector previous = d.force();
  for (int k = 0; k < 20000; ++k) {
    ThrustVector cmd(8);
    for (int i = 0; i < 8; ++i) cmd[i] = u(rng);
    const ThrustVector f = d.step(cmd, h);
    for (int i = 0; i < 8; ++i) {
      const Thruster& t = ts[static_cast<size_t>(i)];
      ASSERT_GE(f[i], t.f_min);
      ASSERT_LE(f[i], t.f_max);
      if (t.rate_limit) {
        ASSERT_LE(std::abs(f[i] - previous[i]), *t.rate_limit * h * (1 + 1e-12));
      }
    }
    previous = f;
  }
}

TEST(ThrusterDynamics, ResetClampsIntoTheLimits) {
  ThrusterDynamics d({thruster(1, 5), thruster(-5, -1)});
  EXPECT_EQ(d.force()[0], 1.0);  // zero is outside [1, 5]
  EXPECT_EQ(d.force()[1], -1.0);
  d.reset((ThrustVector(2) << 3, 7).finished());
  EXPECT_EQ(d.force()[0], 3.0);
  EXPECT_EQ(d.force()[1], -1.0);
  EXPECT_THROW(d.reset(ThrustVector::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
