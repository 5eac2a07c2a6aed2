// The saturated first-order actuator against its exact solution, its saturation, and PVS's
// Euler update of remus100.py inside the limits.

#include "uuvtrack/actuation/first_order_actuator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace uuvtrack {
namespace {

TEST(FirstOrderActuator, SaturatesBothWays) {
  const FirstOrderActuator a("fin", 0.25, 0.1);
  EXPECT_EQ(a.saturate(0.1), 0.1);
  EXPECT_EQ(a.saturate(0.3), 0.25);
  EXPECT_EQ(a.saturate(-7.0), -0.25);
}

TEST(FirstOrderActuator, RateIsTheLagTowardsTheSaturatedCommand) {
  const FirstOrderActuator a("fin", 0.25, 0.1);
  EXPECT_DOUBLE_EQ(a.rate(0.05, 0.15), (0.15 - 0.05) / 0.1);
  EXPECT_EQ(a.rate(0.1, 0.1), 0.0);
  // At the limit with a command beyond it the state stays: no run-away under integration.
  EXPECT_EQ(a.rate(0.25, 1.0), 0.0);
  EXPECT_EQ(a.rate(-0.25, -1.0), 0.0);
  // A state found beyond the limit acts as the limit.
  EXPECT_DOUBLE_EQ(a.rate(0.4, 0.0), -0.25 / 0.1);
}

TEST(FirstOrderActuator, StepMatchesTheClosedFormAndOneTimeConstant) {
  const double T = 0.7;
  const FirstOrderActuator a("propeller", 1525, T);
  // From rest to 1000 rpm: n(t) = 1000 (1 - exp(-t / T)); after one time constant 63.2 %.
  EXPECT_NEAR(a.step_exact(0, 1000, T), 1000 * (1 - std::exp(-1.0)), 1e-9);
  double n = 0;
  for (int k = 0; k < 50; ++k) n = a.step_exact(n, 1000, 0.02);
  EXPECT_NEAR(n, 1000 * (1 - std::exp(-1.0 / T)), 1e-9);
  // Beyond the limit the state settles at the limit, never past it.
  n = 0;
  for (int k = 0; k < 1000; ++k) {
    n = a.step_exact(n, 5000, 0.05);
    ASSERT_LE(n, 1525.0);
  }
  EXPECT_NEAR(n, 1525.0, 1e-9);
}

TEST(FirstOrderActuator, Rk4OfTheRateConvergesToTheExactStep) {
  const FirstOrderActuator a("fin", 0.26, 0.1);
  const auto rk4 = [&](double x, double c, double h) {
    const double k1 = a.rate(x, c), k2 = a.rate(x + h / 2 * k1, c);
    const double k3 = a.rate(x + h / 2 * k2, c), k4 = a.rate(x + h * k3, c);
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  };
  const auto error = [&](double h) {
    double x = -0.2;
    for (int k = 0; k < static_cast<int>(std::lround(0.3 / h)); ++k) x = rk4(x, 0.15, h);
    return std::abs(x - a.step_exact(-0.2, 0.15, 0.3));
  };
  // RK4 on this linear lag errs by (h/T)^5 / 120 of the distance to go per step: 4.7e-8 in all
  // at h = 0.01, and 16 times less at half the step (fourth order).
  const double coarse = error(0.01), fine = error(0.005);
  EXPECT_LT(coarse, 1e-7);
  EXPECT_GT(coarse, 1e-9);  // the exact step is not RK4's own result
  EXPECT_NEAR(coarse / fine, 16.0, 2.0);
}

TEST(FirstOrderActuator, EulerStepIsPvsUpdateInsideTheLimits) {
  // PVS remus100.dynamics(eta, nu, u_actual = [0.1, -0.1, 500], u_control = [0.2, 0.1, 1000],
  // sampleTime = 0.01) returns u_actual [0.11, -0.08, 505] (run on PVS c717e07): x + h rate.
  // (A fin limit of 0.2618 rad, PVS 15 deg; the values stay inside it.)
  const FirstOrderActuator fin("fin", 0.2618, 0.1), prop("propeller", 1525, 1.0);
  EXPECT_NEAR(0.1 + 0.01 * fin.rate(0.1, 0.2), 0.11, 1e-15);
  EXPECT_NEAR(-0.1 + 0.01 * fin.rate(-0.1, 0.1), -0.08, 1e-15);
  EXPECT_NEAR(500 + 0.01 * prop.rate(500, 1000), 505, 1e-12);
}

TEST(FirstOrderActuator, RejectsBadParametersByName) {
  try {
    FirstOrderActuator("fin 'rudder'", 0.2, 0.0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fin 'rudder': time_constant = 0"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(FirstOrderActuator("x", -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(FirstOrderActuator("x", NAN, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
