// The thrust configuration matrix and the thrust curve.

#include "uuvtrack/actuation/thrusters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/plant_test_support.h"

namespace uuvtrack {
namespace {

Thruster one(Vec3 r, Vec3 d) {
  Thruster t;
  t.name = "t";
  t.r = r;
  t.direction = d;
  return t;
}

TEST(Thrusters, ColumnIsDirectionAndMomentArm) {
  // A thruster 0.5 m forward and 0.2 m to starboard pushing along +x: the force X = 1, and the
  // moment r x d = (0, 0, -0.2)... worked by hand: (ry dz - rz dy, rz dx - rx dz, rx dy - ry dx)
  // = (0.2*0 - 0.1*0, 0.1*1 - 0.5*0, 0.5*0 - 0.2*1) = (0, 0.1, -0.2).
  const ThrustMatrix B = thrust_configuration_matrix({one(Vec3(0.5, 0.2, 0.1), Vec3::UnitX())});
  ASSERT_EQ(B.cols(), 1);
  const Vec6 expected = (Vec6() << 1, 0, 0, 0, 0.1, -0.2).finished();
  EXPECT_TRUE(B.col(0).isApprox(expected, 1e-15)) << B.transpose();
}

TEST(Thrusters, BlueRov2HeavyYawArmsAreEqual) {
  // Each horizontal thruster's yaw arm is |x dy - y dx| = (0.156 + 0.111)/sqrt(2) m.
  const ThrustMatrix B = thrust_configuration_matrix(test::bluerov2_heavy_thrusters());
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(std::abs(B(kPsi, i)), (0.156 + 0.111) / std::sqrt(2.0), 1e-15) << i;
  for (int i = 4; i < 8; ++i) {
    EXPECT_EQ(B(kPsi, i), 0.0) << i;
    EXPECT_EQ(B(kZ, i), -1.0) << i;
  }
}

TEST(Thrusters, RefusesBadLists) {
  EXPECT_THROW(check_thrusters({}), std::invalid_argument);
  EXPECT_THROW(check_thrusters({one(Vec3::Zero(), Vec3(1, 1, 0))}), std::invalid_argument);
  Thruster t = one(Vec3::Zero(), Vec3::UnitZ());
  t.f_min = 2;
  t.f_max = 2;
  EXPECT_THROW(check_thrusters({t}), std::invalid_argument);
  t.f_min = -1;
  t.time_constant = 0.0;
  EXPECT_THROW(check_thrusters({t}), std::invalid_argument);
  t.time_constant.reset();
  t.weight = 0;
  EXPECT_THROW(check_thrusters({t}), std::invalid_argument);
  t.weight = 1;
  EXPECT_NO_THROW(check_thrusters({t}));
  EXPECT_THROW(check_thrusters(std::vector<Thruster>(kMaxThrusters + 1, t)), std::invalid_argument);
}

TEST(ThrustCurve, EvaluatesThePolynomialAndInvertsIt) {
  // F(u) = 2 + 3u + 4u^3 on [-1, 1]: F(0.5) = 2 + 1.5 + 0.5 = 4.
  const ThrustCurve curve({2, 3, 0, 4}, -1, 1);
  EXPECT_DOUBLE_EQ(curve.force(0.5), 4.0);
  EXPECT_DOUBLE_EQ(curve.force_min(), 2 - 3 - 4);
  EXPECT_DOUBLE_EQ(curve.force_max(), 2 + 3 + 4);
  EXPECT_NEAR(curve.command(4.0), 0.5, 1e-14);
  for (double u : {-0.9, -0.3, 0.0, 0.7}) EXPECT_NEAR(curve.command(curve.force(u)), u, 1e-14) << u;
  EXPECT_EQ(curve.command(100.0), 1.0);  // beyond the range: clamped
  EXPECT_EQ(curve.command(-100.0), -1.0);
}

TEST(ThrustCurve, TheT200FitIncreasesOnlyBelowAbout097) {
  // von Benzon et al. (2022)'s T200 fit, force in N of the normalised voltage.
  const std::vector<double> t200{0, 8.9, 0, 176.0, 0, -404.1, 0, 389.9, 0, -140.3};
  EXPECT_NO_THROW(ThrustCurve(t200, -0.97, 0.97));
  EXPECT_THROW(ThrustCurve(t200, -1, 1), std::invalid_argument);  // it turns down near 0.972
  EXPECT_THROW(ThrustCurve({1, -1}, -1, 1), std::invalid_argument);
  EXPECT_THROW(ThrustCurve({1, 1}, 1, 1), std::invalid_argument);
  EXPECT_THROW(ThrustCurve({}, -1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
