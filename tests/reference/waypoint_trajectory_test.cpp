// Timed waypoints: each join passes through the poses at their times, is C2 across them, and
// its rates are the finite differences of its poses; analytic cases for each join.

#include "uuvtrack/reference/waypoint_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/trajectory_checks.h"

namespace uuvtrack {
namespace {

constexpr Interpolation kAll[] = {Interpolation::kQuintic, Interpolation::kClampedCubic,
                                  Interpolation::kNaturalCubic};

Vec6 pose(double x, double y, double z, double phi, double theta, double psi) {
  return (Vec6() << x, y, z, phi, theta, psi).finished();
}

/// A lawnmower leg pattern at uneven times, with a heading that goes past pi (continuous).
WaypointTrajectory lawnmower(Interpolation kind) {
  return WaypointTrajectory(
      {0, 20, 27, 50, 58, 80},
      {pose(0, 0, 5, 0, 0, 0), pose(20, 0, 5, 0.1, 0, 0), pose(20, 5, 6, 0, 0.2, 1.6),
       pose(0, 5, 6, 0, 0, 3.1), pose(0, 10, 5, -0.1, -0.1, 4.7), pose(20, 10, 5, 0, 0, 6.3)},
      kind);
}

TEST(Waypoints, PassThroughEveryPoseAtItsTime) {
  for (Interpolation kind : kAll) {
    const WaypointTrajectory r = lawnmower(kind);
    for (size_t i = 0; i < r.times().size(); ++i)
      EXPECT_NEAR((r.at(r.times()[i]).eta_d - r.poses()[i]).norm(), 0.0, 1e-12)
          << interpolation_name(kind) << " point " << i;
  }
}

TEST(Waypoints, AreC2AcrossEveryJoin) {
  const double e = 1e-7;
  for (Interpolation kind : kAll) {
    const WaypointTrajectory r = lawnmower(kind);
    for (size_t i = 1; i + 1 < r.times().size(); ++i) {
      const double t = r.times()[i];
      const ReferenceSample before = r.at(t - e), after = r.at(t + e);
      EXPECT_NEAR((before.eta_d - after.eta_d).norm(), 0.0, 1e-5) << interpolation_name(kind);
      EXPECT_NEAR((before.eta_d_dot - after.eta_d_dot).norm(), 0.0, 1e-5)
          << interpolation_name(kind) << " join " << i;
      EXPECT_NEAR((before.eta_d_ddot - after.eta_d_ddot).norm(), 0.0, 1e-5)
          << interpolation_name(kind) << " join " << i;
    }
  }
}

TEST(Waypoints, RatesAreFiniteDifferencesIncludingNearJoins) {
  for (Interpolation kind : kAll) {
    const WaypointTrajectory r = lawnmower(kind);
    for (double t = 0.013; t < 80; t += 0.41) test::expect_rates_are_finite_differences(r, t);
    for (double join : {20.0, 27.0, 50.0, 58.0})
      for (double d : {-1e-3, -2e-5, 2e-5, 1e-3})
        test::expect_rates_are_finite_differences(r, join + d, 1e-5, 1e-5);
  }
}

TEST(Waypoints, QuinticStopsAtEveryPoseAndFollowsMinimumJerk) {
  const WaypointTrajectory r = lawnmower(Interpolation::kQuintic);
  for (double t : r.times()) {
    EXPECT_EQ(r.at(t).eta_d_dot.norm(), 0.0) << t;
    EXPECT_EQ(r.at(t).eta_d_ddot.norm(), 0.0) << t;
  }
  // Halfway along a minimum-jerk segment: the mean pose, the peak speed 15/8 of the mean
  // speed, no acceleration. First leg: 20 m north in 20 s.
  const ReferenceSample mid = r.at(10);
  EXPECT_NEAR(mid.eta_d[kX], 10.0, 1e-12);
  EXPECT_NEAR(mid.eta_d_dot[kX], 15.0 / 8.0, 1e-12);
  EXPECT_NEAR(mid.eta_d_ddot[kX], 0.0, 1e-12);
  // At a quarter: s = 1/4, 10 s^3 - 15 s^4 + 6 s^5 = 0.103515625.
  EXPECT_NEAR(r.at(5).eta_d[kX], 20 * 0.103515625, 1e-12);
}

TEST(Waypoints, ClampedCubicReproducesACubicWithZeroEndSlopes) {
  // f(t) = 3 t^2 - 2 t^3 on [0, 1] has f'(0) = f'(1) = 0: the clamped spline through any of
  // its samples is f itself.
  const auto f = [](double t) { return 3 * t * t - 2 * t * t * t; };
  const std::vector<double> times{0, 0.15, 0.4, 0.45, 0.8, 1.0};
  std::vector<Vec6> poses;
  for (double t : times) poses.push_back(Vec6::Constant(f(t)));
  const WaypointTrajectory r(times, poses, Interpolation::kClampedCubic);
  for (double t = 0.01; t < 1; t += 0.037) {
    const ReferenceSample s = r.at(t);
    EXPECT_NEAR(s.eta_d[kZ], f(t), 1e-12) << t;
    EXPECT_NEAR(s.eta_d_dot[kPsi], 6 * t - 6 * t * t, 1e-11) << t;
    EXPECT_NEAR(s.eta_d_ddot[kY], 6 - 12 * t, 1e-10) << t;
  }
}

TEST(Waypoints, NaturalCubicReproducesAStraightLineAndHasNoEndAcceleration) {
  const std::vector<double> times{1, 2.5, 3, 7};
  std::vector<Vec6> poses;
  for (double t : times) poses.push_back(Vec6::Constant(2 + 3 * t));
  const WaypointTrajectory line(times, poses, Interpolation::kNaturalCubic);
  for (double t = 1.05; t < 7; t += 0.3) {
    EXPECT_NEAR(line.at(t).eta_d[kX], 2 + 3 * t, 1e-12);
    EXPECT_NEAR(line.at(t).eta_d_dot[kX], 3.0, 1e-12);
    EXPECT_NEAR(line.at(t).eta_d_ddot[kX], 0.0, 1e-12);
  }
  const WaypointTrajectory r = lawnmower(Interpolation::kNaturalCubic);
  EXPECT_NEAR(r.at(1e-9).eta_d_ddot.norm(), 0.0, 1e-6);
  EXPECT_NEAR(r.at(80 - 1e-9).eta_d_ddot.norm(), 0.0, 1e-6);
}

TEST(Waypoints, ClampedCubicStartsAndEndsAtRestWithoutStoppingBetween) {
  const WaypointTrajectory r = lawnmower(Interpolation::kClampedCubic);
  EXPECT_NEAR(r.at(1e-9).eta_d_dot.norm(), 0.0, 1e-6);
  EXPECT_NEAR(r.at(80 - 1e-9).eta_d_dot.norm(), 0.0, 1e-6);
  EXPECT_GT(r.at(20).eta_d_dot.norm(), 0.1);  // passes through the inner poses moving
}

TEST(Waypoints, HoldTheFirstPoseBeforeAndTheLastAfter) {
  for (Interpolation kind : kAll) {
    const WaypointTrajectory r({2, 10}, {pose(1, 2, 3, 0, 0, 0.5), pose(5, 2, 3, 0, 0, 3.5)}, kind);
    const ReferenceSample before = r.at(0), after = r.at(100);
    EXPECT_EQ(before.eta_d, r.poses().front());
    EXPECT_EQ(after.eta_d, r.poses().back());
    EXPECT_EQ(before.eta_d_dot.norm() + before.eta_d_ddot.norm(), 0.0);
    EXPECT_EQ(after.eta_d_dot.norm() + after.eta_d_ddot.norm(), 0.0);
    // Angles are numbers: 0.5 to 3.5 rad goes through 2 rad, not the short way round.
    EXPECT_NEAR(r.at(6).eta_d[kPsi], 2.0, 1e-12);
  }
}

TEST(Waypoints, BadInputThrows) {
  const Vec6 z = Vec6::Zero();
  for (Interpolation kind : kAll) {
    EXPECT_THROW(WaypointTrajectory({0}, {z}, kind), std::invalid_argument);
    EXPECT_THROW(WaypointTrajectory({0, 1}, {z}, kind), std::invalid_argument);
    EXPECT_THROW(WaypointTrajectory({0, 2, 2}, {z, z, z}, kind), std::invalid_argument);
    EXPECT_THROW(WaypointTrajectory({0, 2, 1}, {z, z, z}, kind), std::invalid_argument);
    EXPECT_THROW(WaypointTrajectory({0, std::nan("")}, {z, z}, kind), std::invalid_argument);
    EXPECT_THROW(WaypointTrajectory({0, 1}, {z, Vec6::Constant(INFINITY)}, kind),
                 std::invalid_argument);
  }
}

TEST(Waypoints, DescribeTheirJoin) {
  EXPECT_EQ(lawnmower(Interpolation::kQuintic).describe(),
            "waypoints: 6 poses over 0 to 80 s, quintic (stop at every pose)");
  EXPECT_EQ(lawnmower(Interpolation::kNaturalCubic).describe(),
            "waypoints: 6 poses over 0 to 80 s, natural-cubic spline");
}

}  // namespace
}  // namespace uuvtrack
