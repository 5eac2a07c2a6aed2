// LOS, ILOS and ALOS guidance in a kinematic simulation: a vehicle at speed U through the
// water, heading as commanded, carried by a constant current. Plain LOS settles at the
// analytic offset Delta tan(beta); ILOS and ALOS take the cross-track error to zero and their
// crab-angle estimate to beta = asin(V_c sin(beta_c - pi_h) / U). Waypoints switch inside the
// circle of acceptance (or on passing a missed one), or by MSS's along-track rule.

#include "uuvtrack/reference/los_guidance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "uuvtrack/reference/heading_reference_filter.h"

namespace uuvtrack {
namespace {

constexpr double kU = 1.5;   // speed through the water, m/s
constexpr double kVc = 0.3;  // current speed, m/s

struct Kinematic {
  double x, y;
  // Forward Euler over h with heading psi and a current of speed vc towards beta_c (NED).
  void step(double psi, double vc, double beta_c, double h) {
    x += h * (kU * std::cos(psi) + vc * std::cos(beta_c));
    y += h * (kU * std::sin(psi) + vc * std::sin(beta_c));
  }
};

// A long diagonal leg (bearing atan2(4, 3) = 53.13 deg), so the rotation into path axes is
// exercised; 20 km, never reached in these runs.
const std::vector<Vec3> kLeg{{0, 0, 20}, {12000, 16000, 20}};
const double kPathAngle = std::atan2(4.0, 3.0);

LosParams params(LosLaw law, double gain) {
  LosParams p;
  p.law = law;
  p.lookahead = 10;
  p.gain = gain;
  p.acceptance_radius = 5;
  return p;
}

// Runs `seconds` from 30 m right of the leg's start; returns the last output.
LosOutput run(LosGuidance& guidance, double vc, double seconds,
              std::vector<double>* y_e = nullptr) {
  const double h = 0.01;
  Kinematic v{-30 * std::sin(kPathAngle), 30 * std::cos(kPathAngle)};  // right: y_e = 30
  LosOutput out;
  for (int k = 0; k < static_cast<int>(std::lround(seconds / h)); ++k) {
    out = guidance.update(v.x, v.y, h);
    if (y_e) y_e->push_back(out.cross_track);
    v.step(out.psi_ref, vc, kPathAngle + kPi / 4, h);
  }
  return out;
}

// The crab angle a 0.3 m/s current at 45 deg to the leg imposes at 1.5 m/s: 0.14190 rad.
const double kCrab = std::asin(kVc * std::sin(kPi / 4) / kU);

TEST(LosGuidance, CrossTrackSignAndLaw) {
  // A north-going leg; a vehicle 4 m east of it is right of the path: y_e = 4, and LOS turns
  // it left, psi_ref = -atan(4 / 10).
  LosGuidance g({{0, 0, 0}, {100, 0, 0}}, params(LosLaw::kLos, 0));
  const LosOutput out = g.update(20, 4, 0.1);
  EXPECT_DOUBLE_EQ(out.cross_track, 4.0);
  EXPECT_DOUBLE_EQ(out.along_track, 20.0);
  EXPECT_DOUBLE_EQ(out.path_angle, 0.0);
  EXPECT_DOUBLE_EQ(out.psi_ref, -std::atan(0.4));
  EXPECT_EQ(out.leg, 0);
  EXPECT_FALSE(out.finished);
}

TEST(LosGuidance, LosConvergesToAStraightLineAtTheLinearRate) {
  LosGuidance g(kLeg, params(LosLaw::kLos, 0));
  std::vector<double> y_e;
  run(g, 0.0, 150, &y_e);
  EXPECT_NEAR(y_e.front(), 30.0, 1e-9);
  for (size_t k = 1; k < y_e.size(); ++k) ASSERT_LE(std::abs(y_e[k]), std::abs(y_e[k - 1]));
  EXPECT_LT(std::abs(y_e.back()), 1e-5);
  // Near the path y_e' = -U y_e / Delta: the error falls by exp(-U / Delta) a second (Euler's
  // step 0.01 s errs by 1e-4 of it).
  const double ratio = y_e[12000] / y_e[11900];
  EXPECT_NEAR(ratio, std::exp(-kU / 10), 1e-3);
}

TEST(LosGuidance, LosUnderCurrentSettlesAtTheAnalyticOffset) {
  LosGuidance g(kLeg, params(LosLaw::kLos, 0));
  const LosOutput out = run(g, kVc, 400);
  // At rest on the path's normal: U sin(atan(y_e / Delta)) = V_c sin 45 deg.
  EXPECT_NEAR(out.cross_track, 10 * std::tan(kCrab), 1e-6);
  EXPECT_GT(out.cross_track, 1.4);  // 1.4286 m: the offset ALOS and ILOS remove
  EXPECT_EQ(out.crab_angle, 0.0);
}

TEST(LosGuidance, AlosEstimatesTheCrabAngleAndRemovesTheOffset) {
  LosGuidance g(kLeg, params(LosLaw::kAlos, 0.005));
  std::vector<double> y_e;
  const LosOutput out = run(g, kVc, 600, &y_e);
  EXPECT_LT(std::abs(out.cross_track), 1e-4);
  EXPECT_NEAR(out.crab_angle, kCrab, 1e-5);
  // The heading holds the crab: psi_ref = pi_h - beta.
  EXPECT_NEAR(out.psi_ref, kPathAngle - kCrab, 1e-4);
  // Without adaptation it is plain LOS: the offset stays.
  LosGuidance frozen(kLeg, params(LosLaw::kAlos, 0.0));
  EXPECT_NEAR(run(frozen, kVc, 400).cross_track, 10 * std::tan(kCrab), 1e-6);
}

TEST(LosGuidance, IlosRemovesTheOffset) {
  LosGuidance g(kLeg, params(LosLaw::kIlos, 0.5));
  const LosOutput out = run(g, kVc, 800);
  EXPECT_LT(std::abs(out.cross_track), 1e-4);
  EXPECT_NEAR(out.crab_angle, kCrab, 1e-5);
}

TEST(LosGuidance, ResetStartsAgain) {
  LosGuidance g(kLeg, params(LosLaw::kAlos, 0.005));
  const LosOutput first = g.update(3, -4, 0.1);
  run(g, kVc, 50);
  g.reset();
  const LosOutput again = g.update(3, -4, 0.1);
  EXPECT_EQ(again.psi_ref, first.psi_ref);
  EXPECT_EQ(again.crab_angle, 0.0);
}

// A lawnmower: four legs, 200 m and 40 m, turning 90 degrees.
const std::vector<Vec3> kMower{{0, 0, 20}, {200, 0, 20}, {200, 40, 20}, {0, 40, 20}, {0, 80, 20}};

TEST(LosGuidance, SwitchesInsideTheCircleOfAcceptance) {
  LosParams p = params(LosLaw::kAlos, 0.005);
  LosGuidance g(kMower, p);
  HeadingReferenceFilter heading(0.5);
  heading.reset(0.0);
  Kinematic v{0, -2};
  const double h = 0.05;
  int leg = 0;
  std::vector<double> rms_late(4, 0.0);
  std::vector<int> samples_late(4, 0);
  for (int k = 0; k < 20000 && !g.update(v.x, v.y, 0).finished; ++k) {
    const LosOutput out = g.update(v.x, v.y, h);
    if (out.leg != leg) {
      // Each switch happens in order, on entering the circle: inside it, and less than a
      // step's travel (0.1 m at 1.8 m/s over 0.05 s) past its rim.
      ASSERT_EQ(out.leg, leg + 1);
      const Vec3& reached = kMower[static_cast<size_t>(out.leg)];
      const double distance = std::hypot(v.x - reached[0], v.y - reached[1]);
      EXPECT_LT(distance, p.acceptance_radius) << "switch to leg " << out.leg;
      EXPECT_GT(distance, p.acceptance_radius - 0.1) << "switch to leg " << out.leg;
      leg = out.leg;
    }
    // The last half of each leg, once the turn has settled.
    const double length =
        std::hypot(kMower[leg + 1][0] - kMower[leg][0], kMower[leg + 1][1] - kMower[leg][1]);
    if (out.along_track > length / 2) {
      rms_late[static_cast<size_t>(leg)] += out.cross_track * out.cross_track;
      ++samples_late[static_cast<size_t>(leg)];
    }
    heading.step(out.psi_ref, h);
    v.step(heading.psi_d(), kVc, kPi / 4, h);
  }
  EXPECT_EQ(leg, 3);
  EXPECT_TRUE(g.update(v.x, v.y, 0).finished);
  EXPECT_EQ(g.update(v.x, v.y, 0).leg, 4);
  // Under the current, through the heading filter, ALOS holds the long legs' second halves.
  for (int i : {0, 2}) {
    ASSERT_GT(samples_late[static_cast<size_t>(i)], 0);
    EXPECT_LT(std::sqrt(rms_late[static_cast<size_t>(i)] / samples_late[static_cast<size_t>(i)]),
              0.5)
        << "leg " << i;
  }
}

TEST(LosGuidance, AMissedCircleSwitchesOnPassingTheWaypoint) {
  LosGuidance g(kMower, params(LosLaw::kLos, 0));
  // Positions along the first leg, 8 m wide of it (outside the 5 m circle): no switch until
  // x_e reaches the leg's 200 m.
  EXPECT_EQ(g.update(199.9, 8, 0.1).leg, 0);
  const LosOutput out = g.update(200.0, 8, 0.1);
  EXPECT_EQ(out.leg, 1);
  EXPECT_DOUBLE_EQ(out.path_angle, kPi / 2);
  EXPECT_NEAR(out.cross_track, 0.0, 1e-12);  // on the second leg's line x = 200
}

TEST(LosGuidance, AlongTrackRuleSwitchesAtTheDistanceToGo) {
  LosParams p = params(LosLaw::kLos, 0);
  p.switching = WaypointSwitching::kAlongTrack;
  LosGuidance g(kMower, p);
  // MSS's rule: leg length - x_e < R, however far off the path.
  EXPECT_EQ(g.update(195.0, 30, 0.1).leg, 0);
  EXPECT_EQ(g.update(195.1, 30, 0.1).leg, 1);
}

TEST(LosGuidance, FollowsTheLastLegsExtensionWhenFinished) {
  LosGuidance g({{0, 0, 0}, {100, 0, 0}, {100, 100, 0}}, params(LosLaw::kLos, 0));
  EXPECT_EQ(g.update(98, 0, 0.1).leg, 1);
  const LosOutput done = g.update(101, 98, 0.1);
  EXPECT_TRUE(done.finished);
  EXPECT_EQ(done.leg, 2);
  // Beyond the last waypoint the path goes on along the last leg's bearing, east (pi/2).
  const LosOutput beyond = g.update(103, 250, 0.1);
  EXPECT_DOUBLE_EQ(beyond.path_angle, kPi / 2);
  EXPECT_NEAR(beyond.along_track, 150.0, 1e-12);
  EXPECT_NEAR(beyond.cross_track, -3.0, 1e-12);  // 3 m north of an east-going path: its left
}

std::string error_of(const std::vector<Vec3>& w, const LosParams& p) {
  try {
    LosGuidance g(w, p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LosGuidance, RejectsBadInputByName) {
  const LosParams p = params(LosLaw::kAlos, 0.001);
  EXPECT_NE(error_of({{0, 0, 0}}, p).find("waypoints = 1: expected at least 2"), std::string::npos);
  EXPECT_NE(error_of({{0, 0, 0}, {3, 0, 0}}, p)
                .find("leg 0 (waypoints 0 to 1) is 3 m long horizontally: expected longer than "
                      "the acceptance_radius 5 m"),
            std::string::npos)
      << error_of({{0, 0, 0}, {3, 0, 0}}, p);
  LosParams bad = p;
  bad.lookahead = 0;
  EXPECT_NE(error_of(kMower, bad).find("lookahead = 0: expected > 0"), std::string::npos);
  bad = p;
  bad.gain = -1;
  EXPECT_NE(error_of(kMower, bad).find("gain = -1"), std::string::npos);
  EXPECT_NE(error_of({{0, 0, 0}, {NAN, 9, 0}}, p).find("waypoint 1"), std::string::npos);
  EXPECT_EQ(error_of(kMower, p), "");
}

}  // namespace
}  // namespace uuvtrack
