// 3-D ALOS (alos3d: reference/vertical_alos.h with PathFollower) in a kinematic simulation:
// a vehicle at speed U through the water, heading and pitch as commanded, carried by a
// constant current with a horizontal and a vertical part, on a long descending leg. Plain LOS
// in pitch (gamma_v = 0) settles off the leg; 3-D ALOS estimates the vertical crab angle
// alpha_c and brings the vertical-track error to zero, the horizontal ALOS the cross-track one.

#include "uuvtrack/reference/vertical_alos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "uuvtrack/reference/path_follower.h"

namespace uuvtrack {
namespace {

constexpr double kSpeed = 1.5;  // speed through the water, m/s

// A 5 km leg (bearing 36.87 deg) descending 500 m: pi_v = atan2(-500, 5000) = -5.71 deg.
PathReference sloped_path(double vertical_gain) {
  PathReference p;
  p.waypoints = {Vec3(0, 0, 20), Vec3(4000, 3000, 520)};
  p.speed = kSpeed;
  p.guidance.law = LosLaw::kAlos;
  p.guidance.lookahead = 20;
  p.guidance.gain = 0.005;
  p.guidance.acceptance_radius = 10;
  VerticalAlosParams v;
  v.lookahead = 20;
  v.gain = vertical_gain;
  p.vertical = v;
  p.guidance.max_estimate = v.max_estimate;
  return p;
}

struct Result {
  double y_e, z_e, beta_hat, alpha_hat;
};

// 1500 s from 10 m right of and 5 m above the leg's start, forward Euler at 0.05 s, the
// current 0.3 m/s towards 45 deg off the leg horizontally and 0.1 m/s down.
Result run(double vertical_gain) {
  PathFollower follower(sloped_path(vertical_gain));
  const double h = 0.05, pi_h = std::atan2(3.0, 4.0);
  Vec3 p(-10 * std::sin(pi_h), 10 * std::cos(pi_h), 15);
  const Vec3 current(0.3 * std::cos(pi_h + kPi / 4), 0.3 * std::sin(pi_h + kPi / 4), 0.1);
  PathFollowerOutput out;
  for (int k = 0; k < 30000; ++k) {
    out = follower.update(p, pi_h, h);
    const double psi = out.psi_d, theta = out.pitch.theta_ref;
    p += h * (kSpeed * Vec3(std::cos(theta) * std::cos(psi), std::cos(theta) * std::sin(psi),
                        -std::sin(theta)) +
              current);
  }
  return {out.los.cross_track, out.pitch.vertical_track, out.los.crab_angle,
          out.pitch.crab_angle};
}

TEST(VerticalAlos, TheLawOnAndOffALeg) {
  VerticalAlos alos({20, 0.001, 0.35});
  // Level leg: on it, theta_ref 0; 2 m below it, nose up by atan(2 / 20).
  EXPECT_DOUBLE_EQ(alos.update(Vec3(0, 0, 10), Vec3(100, 0, 10), Vec3(30, 0, 10), 30, 0).theta_ref, 0);
  EXPECT_DOUBLE_EQ(alos.update(Vec3(0, 0, 10), Vec3(100, 0, 10), Vec3(30, 0, 12), 30, 0).theta_ref,
                   std::atan(0.1));
  // Climbing 10 m over 100 m: on the leg, theta_ref = pi_v = atan(0.1), z_e = 0.
  const VerticalAlosOutput on = alos.update(Vec3(0, 0, 10), Vec3(60, 80, 0), Vec3(30, 40, 5), 50, 0);
  EXPECT_NEAR(on.path_angle, std::atan(0.1), 1e-15);
  EXPECT_NEAR(on.vertical_track, 0, 1e-14);
  EXPECT_NEAR(on.theta_ref, std::atan(0.1), 1e-15);
  // 1 m below it vertically: z_e = cos(pi_v) 1 m across the leg.
  EXPECT_NEAR(alos.update(Vec3(0, 0, 10), Vec3(60, 80, 0), Vec3(30, 40, 6), 50, 0).vertical_track,
              std::cos(std::atan(0.1)), 1e-14);
  EXPECT_THROW(VerticalAlos({0, 0.001, 0.35}), std::invalid_argument);
  EXPECT_THROW(VerticalAlos({20, -1, 0.35}), std::invalid_argument);
  EXPECT_THROW(VerticalAlos({20, 0.001, 0}), std::invalid_argument);
}

TEST(VerticalAlos, TheEstimateStepsAfterTheLawAndIsBounded) {
  VerticalAlos alos({20, 0.01, 0.05});
  const Vec3 a(0, 0, 10), b(100, 0, 10);
  const VerticalAlosOutput first = alos.update(a, b, Vec3(10, 0, 15), 10, 1.0);
  EXPECT_EQ(first.crab_angle, 0);  // used before its update, as MSS
  const double expected = 0.01 * 20 * 5 / std::hypot(20.0, 5.0);
  EXPECT_NEAR(alos.update(a, b, Vec3(10, 0, 15), 10, 1.0).crab_angle, expected, 1e-15);
  // Held below the leg for long: the estimate stops just past M = 0.05 rad.
  VerticalAlosOutput out;
  for (int k = 0; k < 1000; ++k) out = alos.update(a, b, Vec3(10, 0, 15), 10, 1.0);
  EXPECT_GT(out.crab_angle, 0.05);
  EXPECT_LT(out.crab_angle, 0.05 + expected);
  // An error of the other sign brings it back.
  EXPECT_LT(alos.update(a, b, Vec3(10, 0, 5), 10, 1.0).crab_angle, out.crab_angle + 1e-15);
  EXPECT_LT(alos.update(a, b, Vec3(10, 0, 5), 10, 1.0).crab_angle, out.crab_angle);
}

TEST(VerticalAlos, ConvergesToASlopedLegUnderACurrentWherePlainLosStaysOff) {
  const Result alos = run(0.005);
  const Result los = run(0.0);
  EXPECT_LT(std::abs(alos.z_e), 0.01);  // m
  EXPECT_LT(std::abs(alos.y_e), 0.01);  // m
  EXPECT_GT(std::abs(los.z_e), 0.5);    // m: plain LOS in pitch keeps an offset
  EXPECT_EQ(los.alpha_hat, 0);
  // The current pushes down: the vehicle must point above the leg, alpha_hat > 0 (nose up).
  EXPECT_GT(alos.alpha_hat, 0.02);
  EXPECT_GT(std::abs(alos.beta_hat), 0.05);  // and crab horizontally
}

}  // namespace
}  // namespace uuvtrack
