// Circle and helix: radius, period, climb, sense of travel, tangent heading, and rates that
// are the finite differences of the poses.

#include "uuvtrack/reference/helix_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/trajectory_checks.h"

namespace uuvtrack {
namespace {

HelixParameters circle() {
  HelixParameters p;
  p.center = Vec3(3.0, -2.0, 5.0);
  p.radius = 4.0;
  p.period = 40.0;
  p.start_phase = 0.7;
  return p;
}

double horizontal_distance(const Vec6& eta, const Vec3& c) {
  return std::hypot(eta[kX] - c.x(), eta[kY] - c.y());
}

TEST(Helix, CircleKeepsItsRadiusDepthAndPeriod) {
  const HelixParameters p = circle();
  const HelixTrajectory r(p);
  for (double t = 0; t < 100; t += 1.37) {
    const ReferenceSample s = r.at(t);
    EXPECT_NEAR(horizontal_distance(s.eta_d, p.center), p.radius, 1e-12) << t;
    EXPECT_DOUBLE_EQ(s.eta_d[kZ], p.center.z());
    // Speed R * 2 pi / T, and a centripetal acceleration R (2 pi / T)^2 pointing at the centre.
    const double w = 2 * kPi / p.period;
    EXPECT_NEAR(s.eta_d_dot.head<2>().norm(), p.radius * w, 1e-12);
    const Eigen::Vector2d to_centre = p.center.head<2>() - s.eta_d.head<2>();
    EXPECT_NEAR(s.eta_d_ddot.head<2>().dot(to_centre.normalized()), p.radius * w * w, 1e-12);
    // One period later: the same place; half a period: the opposite side.
    const Vec6 next = r.at(t + p.period).eta_d, half = r.at(t + p.period / 2).eta_d;
    EXPECT_NEAR((next.head<3>() - s.eta_d.head<3>()).norm(), 0.0, 1e-9);
    EXPECT_NEAR((half.head<2>() - s.eta_d.head<2>()).norm(), 2 * p.radius, 1e-9);
  }
}

TEST(Helix, StartsAtTheStartPhaseBearing) {
  const HelixParameters p = circle();
  const Vec6 start = HelixTrajectory(p).at(0).eta_d;
  EXPECT_NEAR(start[kX], p.center.x() + p.radius * std::cos(p.start_phase), 1e-12);
  EXPECT_NEAR(start[kY], p.center.y() + p.radius * std::sin(p.start_phase), 1e-12);
}

/// Twice the signed area swept around the centre over one turn: positive when the bearing
/// increases (north towards east: clockwise seen from above).
double swept_area(const Trajectory& r, const Vec3& c, double period) {
  double area = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const Vec6 a = r.at(period * k / n).eta_d, b = r.at(period * (k + 1) / n).eta_d;
    area += (a[kX] - c.x()) * (b[kY] - c.y()) - (b[kX] - c.x()) * (a[kY] - c.y());
  }
  return area;
}

TEST(Helix, ClockwiseSeenFromAboveTurnsNorthTowardsEast) {
  HelixParameters p = circle();
  p.start_phase = 0;  // due north of the centre: clockwise goes east
  EXPECT_GT(HelixTrajectory(p).at(0).eta_d_dot[kY], 0);
  EXPECT_NEAR(swept_area(HelixTrajectory(p), p.center, p.period), 2 * kPi * 16, 1e-3);
  p.turn = Turn::kCounterclockwise;
  EXPECT_LT(HelixTrajectory(p).at(0).eta_d_dot[kY], 0);
  EXPECT_NEAR(swept_area(HelixTrajectory(p), p.center, p.period), -2 * kPi * 16, 1e-3);
}

TEST(Helix, DivesAtItsVerticalSpeed) {
  HelixParameters p = circle();
  p.vertical_speed = 0.05;  // m/s down
  p.ramp = 6;
  const HelixTrajectory r(p);
  for (double t = 6; t < 90; t += 7.1) {
    EXPECT_NEAR(r.at(t + 10).eta_d[kZ] - r.at(t).eta_d[kZ], 0.5, 1e-12) << t;
    EXPECT_DOUBLE_EQ(r.at(t).eta_d_dot[kZ], 0.05);
    EXPECT_NEAR(horizontal_distance(r.at(t).eta_d, p.center), p.radius, 1e-12);
  }
  // The ramp costs half its length: z(t) = z_c + w_z (t - T_r / 2) after it.
  EXPECT_NEAR(r.at(50).eta_d[kZ], 5.0 + 0.05 * 47, 1e-12);
}

TEST(Helix, RampStartsAtRestAndReachesFullSpeed) {
  HelixParameters p = circle();
  p.vertical_speed = -0.1;
  p.ramp = 10;
  const HelixTrajectory r(p);
  EXPECT_EQ(r.at(0).eta_d_dot.norm(), 0.0);
  EXPECT_EQ(r.at(0).eta_d_ddot.norm(), 0.0);
  const double full = std::hypot(p.radius * 2 * kPi / p.period, p.vertical_speed);
  EXPECT_NEAR(r.at(10).eta_d_dot.head<3>().norm(), full, 1e-12);
  EXPECT_LT(r.at(5).eta_d_dot.head<3>().norm(), full);
}

TEST(Helix, PeriodForSpeedGivesThatSpeedAlongThePath) {
  HelixParameters p = circle();
  p.vertical_speed = 0.3;
  p.period = HelixTrajectory::period_for_speed(p.radius, p.vertical_speed, 0.5);
  const HelixTrajectory r(p);
  EXPECT_NEAR(r.at(13).eta_d_dot.head<3>().norm(), 0.5, 1e-12);
  EXPECT_NEAR(p.period, 2 * kPi * 4 / 0.4, 1e-12);  // horizontal speed sqrt(0.25 - 0.09)
  EXPECT_THROW(HelixTrajectory::period_for_speed(4, 0.3, 0.3), std::invalid_argument);
  EXPECT_THROW(HelixTrajectory::period_for_speed(0, 0.0, 1.0), std::invalid_argument);
}

TEST(Helix, TangentHeadingIsTheBearingOfTheVelocityAndContinuous) {
  for (Turn turn : {Turn::kClockwise, Turn::kCounterclockwise}) {
    for (double phase : {0.0, 2.0, -3.0, 9.0}) {
      HelixParameters p = circle();
      p.turn = turn;
      p.start_phase = phase;
      p.vertical_speed = 0.02;
      const HelixTrajectory r(p);
      const double psi0 = r.at(0).eta_d[kPsi];
      EXPECT_GT(psi0, -kPi);
      EXPECT_LE(psi0, kPi);
      double previous = psi0;
      for (double t = 0.05; t < 130; t += 0.05) {  // over three turns
        const ReferenceSample s = r.at(t);
        const double bearing = std::atan2(s.eta_d_dot[kY], s.eta_d_dot[kX]);
        EXPECT_NEAR(wrap_to_pi(s.eta_d[kPsi] - bearing), 0.0, 1e-12) << t;
        EXPECT_LT(std::abs(s.eta_d[kPsi] - previous), 0.02) << "jump at " << t;
        previous = s.eta_d[kPsi];
      }
      // Three and a quarter turns: the heading has wound 3.25 times 2 pi, in the turn's sense.
      EXPECT_NEAR(r.at(130).eta_d[kPsi] - psi0, turn_sign(turn) * 3.25 * 2 * kPi, 1e-9);
    }
  }
}

TEST(Helix, FixedAttitudeIsHeld) {
  HelixParameters p = circle();
  p.attitude = {false, 1.2, 0.1, -0.05};
  const ReferenceSample s = HelixTrajectory(p).at(17);
  EXPECT_EQ(s.eta_d[kPsi], 1.2);
  EXPECT_EQ(s.eta_d[kTheta], 0.1);
  EXPECT_EQ(s.eta_d[kPhi], -0.05);
  EXPECT_EQ(s.eta_d_dot.tail<3>().norm(), 0.0);
  EXPECT_EQ(s.eta_d_ddot.tail<3>().norm(), 0.0);
}

TEST(Helix, RatesAreFiniteDifferences) {
  for (double ramp : {0.0, 7.0}) {
    for (Turn turn : {Turn::kClockwise, Turn::kCounterclockwise}) {
      HelixParameters p = circle();
      p.turn = turn;
      p.ramp = ramp;
      p.vertical_speed = 0.04;
      const HelixTrajectory r(p);
      for (double t = 0.01; t < 60; t += 0.37) test::expect_rates_are_finite_differences(r, t);
      for (double t : {6.999, 7.0, 7.001}) test::expect_rates_are_finite_differences(r, t);
    }
  }
}

TEST(Helix, BadParametersThrow) {
  HelixParameters p = circle();
  p.radius = 0;
  EXPECT_THROW(HelixTrajectory{p}, std::invalid_argument);
  p = circle();
  p.period = -1;
  EXPECT_THROW(HelixTrajectory{p}, std::invalid_argument);
  p = circle();
  p.ramp = -1;
  EXPECT_THROW(HelixTrajectory{p}, std::invalid_argument);
  p = circle();
  p.center.z() = std::nan("");
  EXPECT_THROW(HelixTrajectory{p}, std::invalid_argument);
}

TEST(Helix, DescribesItself) {
  HelixParameters p = circle();
  EXPECT_EQ(HelixTrajectory(p).describe().substr(0, 7), "circle:");
  p.vertical_speed = 0.02;
  const std::string d = HelixTrajectory(p).describe();
  EXPECT_NE(d.find("helix: centre [3, -2, 5] m, radius 4 m, period 40 s, clockwise"),
            std::string::npos)
      << d;
  EXPECT_NE(d.find("vertical speed 0.02 m/s"), std::string::npos) << d;
}

}  // namespace
}  // namespace uuvtrack
