// PathFollower (reference/path_follower.h): the depth along a leg, the vertical-track error,
// the distance along the path, the heading reference kept continuous across +-pi, and the
// last waypoint's depth once the path is done.

#include "uuvtrack/reference/path_follower.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uuvtrack {
namespace {

PathReference path(std::vector<Vec3> waypoints, LosLaw law = LosLaw::kLos) {
  PathReference p;
  p.waypoints = std::move(waypoints);
  p.guidance.law = law;
  p.guidance.lookahead = 10;
  p.guidance.acceptance_radius = 5;
  return p;
}

TEST(PathFollower, DepthFollowsTheLegAndVerticalTrackIsTheDifference) {
  PathFollower f(path({{0, 0, 10}, {100, 0, 30}, {100, 100, 30}}));
  const PathFollowerOutput o = f.update(Vec3(25, 2, 12), 0, 0.1);
  EXPECT_DOUBLE_EQ(o.depth, 15);  // a quarter of the way from 10 m to 30 m
  EXPECT_DOUBLE_EQ(o.vertical_track, -3);
  EXPECT_DOUBLE_EQ(o.los.cross_track, 2);
  EXPECT_DOUBLE_EQ(o.along_path, 25);
  EXPECT_DOUBLE_EQ(o.closest[0], 25);
  EXPECT_DOUBLE_EQ(o.closest[1], 0);
  EXPECT_DOUBLE_EQ(o.psi_d, -std::atan(0.2));  // LOS: pi_h - atan(y_e / Delta)
  // Past the first leg's end (x_e >= its length): on the second, 100 m done and 40 along it.
  const PathFollowerOutput o2 = f.update(Vec3(101, 40, 30), 0, 0.1);
  EXPECT_EQ(o2.los.leg, 1);
  EXPECT_DOUBLE_EQ(o2.along_path, 140);
  EXPECT_DOUBLE_EQ(o2.depth, 30);
}

TEST(PathFollower, HeadingStaysContinuousAcrossPi) {
  // A leg due south, the LOS angle crossing +-pi as the vehicle changes sides.
  PathFollower f(path({{0, 0, 5}, {-100, 0, 5}}));
  const double a = f.update(Vec3(-10, -1, 5), 3.1, 0.1).psi_d;  // y_e = 1: pi - atan(0.1)
  const double b = f.update(Vec3(-20, 1, 5), 3.1, 0.1).psi_d;  // y_e = -1: past +pi
  EXPECT_GT(a, 3.0);
  EXPECT_GT(b, kPi);  // continued beyond pi rather than wrapped to -pi
  EXPECT_NEAR(b - a, 2 * std::atan(0.1), 1e-12);
}

TEST(PathFollower, AfterTheLastWaypointTheDepthIsItsDepth) {
  PathFollower f(path({{0, 0, 10}, {50, 0, 20}}));
  (void)f.update(Vec3(30, 0, 15), 0, 0.1);
  const PathFollowerOutput o = f.update(Vec3(80, 0, 15), 0, 0.1);
  EXPECT_TRUE(o.los.finished);
  EXPECT_DOUBLE_EQ(o.depth, 20);
  EXPECT_DOUBLE_EQ(o.along_path, 80);
}

}  // namespace
}  // namespace uuvtrack
