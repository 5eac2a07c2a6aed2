// The lemniscate of Gerono: its implicit equation, extent, period and sense, the tangent
// heading, and rates that are the finite differences of the poses.

#include "uuvtrack/reference/lemniscate_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/trajectory_checks.h"

namespace uuvtrack {
namespace {

LemniscateParameters eight() {
  LemniscateParameters p;
  p.center = Vec3(10.0, 20.0, 4.0);
  p.size = 6.0;
  p.period = 80.0;
  p.orientation = 0.6;
  return p;
}

/// The point in the lemniscate's own axes (x_l along the long axis).
Eigen::Vector2d local(const LemniscateParameters& p, const Vec6& eta) {
  const double dx = eta[kX] - p.center.x(), dy = eta[kY] - p.center.y();
  const double c = std::cos(p.orientation), s = std::sin(p.orientation);
  return {c * dx + s * dy, -s * dx + c * dy};
}

TEST(Lemniscate, PointsSatisfyGeronosEquation) {
  for (Turn turn : {Turn::kClockwise, Turn::kCounterclockwise}) {
    LemniscateParameters p = eight();
    p.turn = turn;
    p.start_phase = 0.4;
    p.ramp = 5;
    const LemniscateTrajectory r(p);
    double max_x = 0, max_y = 0;
    for (double t = 0; t < 200; t += 0.11) {
      const Vec6 eta = r.at(t).eta_d;
      const Eigen::Vector2d q = local(p, eta);
      const double a2 = p.size * p.size, x2 = q.x() * q.x(), y2 = q.y() * q.y();
      EXPECT_NEAR(x2 * x2, a2 * (x2 - y2), 1e-9 * a2 * a2) << t;
      EXPECT_DOUBLE_EQ(eta[kZ], p.center.z());
      max_x = std::max(max_x, std::abs(q.x()));
      max_y = std::max(max_y, std::abs(q.y()));
    }
    EXPECT_NEAR(max_x, p.size, 1e-3);
    EXPECT_NEAR(max_y, p.size / 2, 1e-3);  // |sin 2 theta| / 2 at most
  }
}

TEST(Lemniscate, StartsAtTheCrossingAndRepeatsEveryPeriod) {
  const LemniscateParameters p = eight();
  const LemniscateTrajectory r(p);
  EXPECT_NEAR((r.at(0).eta_d.head<3>() - p.center).norm(), 0.0, 1e-12);
  // Through the crossing again at half a period, at the first lobe's tip at a quarter.
  EXPECT_NEAR((r.at(40).eta_d.head<3>() - p.center).norm(), 0.0, 1e-9);
  const Eigen::Vector2d tip = local(p, r.at(20).eta_d);
  EXPECT_NEAR(tip.x(), p.size, 1e-9);
  EXPECT_NEAR(tip.y(), 0.0, 1e-9);
  for (double t = 0.3; t < 100; t += 3.3)
    EXPECT_NEAR((r.at(t + 80).eta_d - r.at(t).eta_d).norm(), 0.0, 1e-9) << t;
}

/// Twice the signed area of a lobe about the crossing point (positive: clockwise seen from
/// above, i.e. bearing increasing).
double lobe_area(const Trajectory& r, const Vec3& c, double t0, double t1) {
  double area = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const Vec6 a = r.at(t0 + (t1 - t0) * k / n).eta_d;
    const Vec6 b = r.at(t0 + (t1 - t0) * (k + 1) / n).eta_d;
    area += (a[kX] - c.x()) * (b[kY] - c.y()) - (b[kX] - c.x()) * (a[kY] - c.y());
  }
  return area;
}

TEST(Lemniscate, FirstLobeGoesTheChosenWayAndTheSecondTheOther) {
  for (Turn turn : {Turn::kClockwise, Turn::kCounterclockwise}) {
    LemniscateParameters p = eight();
    p.turn = turn;
    const LemniscateTrajectory r(p);
    // Each lobe encloses 2 a^2 / 3 = 24 m^2 for a = 6: x_l y_l' - y_l x_l' = -+a^2 sin^3 theta,
    // whose integral over a lobe (theta from 0 to pi) is 4 a^2 / 3 = 48, twice the area.
    const double first = lobe_area(r, p.center, 0, 40), second = lobe_area(r, p.center, 40, 80);
    EXPECT_NEAR(first, turn_sign(turn) * 48.0, 1e-3);
    EXPECT_NEAR(second, -turn_sign(turn) * 48.0, 1e-3);
    // The first lobe lies along the orientation.
    EXPECT_GT(local(p, r.at(20).eta_d).x(), 0);
  }
}

TEST(Lemniscate, LengthMatchesAPolylineOfItsPoints) {
  const LemniscateParameters p = eight();
  const LemniscateTrajectory r(p);
  double polyline = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k)
    polyline +=
        (r.at(p.period * (k + 1) / n).eta_d - r.at(p.period * k / n).eta_d).head<3>().norm();
  EXPECT_NEAR(LemniscateTrajectory::length(p.size), polyline, 1e-5);
  EXPECT_NEAR(LemniscateTrajectory::length(1.0), 6.0972, 1e-4);
}

TEST(Lemniscate, TangentHeadingIsTheBearingOfTheVelocityAndContinuous) {
  for (Turn turn : {Turn::kClockwise, Turn::kCounterclockwise}) {
    for (double orientation : {0.0, 0.6, -2.5, 3.1}) {
      for (double phase : {0.0, 1.0, 2.5, -2.0}) {
        LemniscateParameters p = eight();
        p.turn = turn;
        p.orientation = orientation;
        p.start_phase = phase;
        const LemniscateTrajectory r(p);
        const double psi0 = r.at(0).eta_d[kPsi];
        EXPECT_GT(psi0, -kPi);
        EXPECT_LE(psi0, kPi);
        double previous = psi0;
        for (double t = 0.02; t < 170; t += 0.02) {
          const ReferenceSample s = r.at(t);
          const double bearing = std::atan2(s.eta_d_dot[kY], s.eta_d_dot[kX]);
          EXPECT_NEAR(wrap_to_pi(s.eta_d[kPsi] - bearing), 0.0, 1e-12) << t;
          ASSERT_LT(std::abs(s.eta_d[kPsi] - previous), 0.05) << "jump at " << t;
          previous = s.eta_d[kPsi];
        }
        // A figure eight winds as much one way as the other: the heading comes back.
        EXPECT_NEAR(r.at(160).eta_d[kPsi], psi0, 1e-9);
      }
    }
  }
}

TEST(Lemniscate, RatesAreFiniteDifferences) {
  for (double ramp : {0.0, 9.0}) {
    for (Turn turn : {Turn::kClockwise, Turn::kCounterclockwise}) {
      LemniscateParameters p = eight();
      p.turn = turn;
      p.ramp = ramp;
      p.start_phase = 0.3;
      const LemniscateTrajectory r(p);
      for (double t = 0.01; t < 90; t += 0.29) test::expect_rates_are_finite_differences(r, t);
    }
  }
}

TEST(Lemniscate, FixedHeadingAndBadParameters) {
  LemniscateParameters p = eight();
  p.attitude = {false, -0.4, 0.05, 0.0};
  const ReferenceSample s = LemniscateTrajectory(p).at(12);
  EXPECT_EQ(s.eta_d[kPsi], -0.4);
  EXPECT_EQ(s.eta_d[kTheta], 0.05);
  EXPECT_EQ(s.eta_d_dot[kPsi], 0.0);
  p.size = -1;
  EXPECT_THROW(LemniscateTrajectory{p}, std::invalid_argument);
  p = eight();
  p.period = 0;
  EXPECT_THROW(LemniscateTrajectory{p}, std::invalid_argument);
  EXPECT_NE(LemniscateTrajectory(eight()).describe().find("lemniscate of Gerono"),
            std::string::npos);
}

}  // namespace
}  // namespace uuvtrack
