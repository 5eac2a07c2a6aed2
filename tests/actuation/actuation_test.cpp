// The actuator chain (actuation.h): delay, tau_max box, allocation, thruster dynamics, B f.

#include "uuvtrack/actuation/actuation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/plant_test_support.h"

namespace uuvtrack {
namespace {

Vec6 v6(double a, double b, double c, double d, double e, double f) {
  return (Vec6() << a, b, c, d, e, f).finished();
}

TEST(Actuation, WithoutThrustersTheDelayedBoxedCommandItself) {
  const Vec6 tau_max = v6(10, 10, 10, 1, 1, 1);
  const Vec6 c0 = v6(20, -3, 0.5, -2, 0.25, 1), c1 = v6(1, 2, 3, 0.1, 0.2, 0.3),
             c2 = v6(-30, 0, 0, 0, 0, 5);
  // Commands 0 and 1 were applied at periods 2 and 3; periods 0 and 1 got zero.
  Actuation b({}, tau_max, 2, DofSet::all());
  EXPECT_FALSE(b.has_thrusters());
  EXPECT_EQ(b.force().size(), 0);
  const Vec6 expected[] = {Vec6::Zero(), Vec6::Zero(), v6(10, -3, 0.5, -1, 0.25, 1),
                           v6(1, 2, 3, 0.1, 0.2, 0.3)};
  const Vec6 commands[] = {c0, c1, c2, c2};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(b.command(commands[k]), expected[k]) << "k = " << k;
    for (int j = 0; j < 3; ++j) EXPECT_EQ(b.step(0.001), expected[k]) << "k = " << k;
  }
}

TEST(Actuation, NoDelayNoBoxIsTheCommandBitForBit) {
  Actuation a({}, std::nullopt, 0, DofSet::paper());
  const Vec6 c = v6(1.0 / 3.0, -2e-300, 1e300, 0, std::nextafter(1.0, 2.0), -0.0);
  a.command(c);
  const Vec6 out = a.step(0.01);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(std::signbit(out[i]), std::signbit(c[i]));
  EXPECT_EQ(out, c);
}

TEST(Actuation, AFeasibleWrenchIsMadeByTheThrusters) {
  const std::vector<Thruster> thrusters = test::bluerov2_heavy_thrusters();
  Actuation a(thrusters, std::nullopt, 0, DofSet::all());
  ASSERT_EQ(a.thrusters(), 8);
  const Vec6 tau = v6(20, -10, 15, 1, -0.5, 2);
  a.command(tau);
  EXPECT_TRUE(a.allocation().feasible);
  const Vec6 applied = a.step(0.001);
  EXPECT_LT((applied - tau).norm(), 1e-12);
  const ThrustMatrix B = thrust_configuration_matrix(thrusters);
  EXPECT_LT((B * a.force() - applied).norm(), 1e-12);
  EXPECT_LT((a.force() - a.allocation().f).norm(), 1e-15);
}

TEST(Actuation, BfActsOnTheDofSetOnly) {
  // The paper's five DOFs: the roll moment the forces make is not applied (nor asked for).
  const std::vector<Thruster> thrusters = test::bluerov2_heavy_thrusters();
  Actuation a(thrusters, std::nullopt, 0, DofSet::paper());
  a.command(v6(0, 30, 0, 0, 0, 0));  // sway: the horizontal thrusters sit 8.5 cm below the CO
  const Vec6 applied = a.step(0.001);
  EXPECT_EQ(applied[kPhi], 0.0);
  const ThrustMatrix B = thrust_configuration_matrix(thrusters);
  EXPECT_GT(std::abs((B * a.force())[kPhi]), 1.0);  // they do make a roll moment
  EXPECT_NEAR(applied[kY], 30.0, 1e-12);
}

TEST(Actuation, SaturatedThrustersStayWithinTheirLimits) {
  const std::vector<Thruster> thrusters = test::bluerov2_heavy_thrusters();
  Actuation a(thrusters, std::nullopt, 0, DofSet::all());
  a.command(v6(400, 0, 0, 0, 0, 30));
  EXPECT_FALSE(a.allocation().feasible);
  a.step(0.001);
  for (Eigen::Index i = 0; i < 8; ++i) {
    EXPECT_LE(a.force()[i], thrusters[static_cast<size_t>(i)].f_max);
    EXPECT_GE(a.force()[i], thrusters[static_cast<size_t>(i)].f_min);
  }
  EXPECT_GT(a.allocation().residual.norm(), 100.0);
}

}  // namespace
}  // namespace uuvtrack
