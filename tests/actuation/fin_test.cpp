// A fin's force against PythonVehicleSimulator's REMUS 100 rudder and stern planes (numbers
// worked by hand from remus100.py and checked by running it), and against what holds for any
// fin: zero speed, symmetry, sign conventions, speed-squared growth, saturation, and its
// claimed derivative by finite differences.

#include "uuvtrack/actuation/fin.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "support/remus100_actuators.h"

namespace uuvtrack {
namespace {

using test::kPvsRho;

::testing::AssertionResult close(const Vec6& actual, const Vec6& expected, double rel) {
  const double tol = rel * std::max(1.0, expected.cwiseAbs().maxCoeff());
  const double err = (actual - expected).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max |error| " << err << " > " << tol << "\nactual   " << actual.transpose()
         << "\nexpected " << expected.transpose();
}

const Vec3 kVr(1.5, 0.2, -0.1);  // relative velocity [u, v, w]_r, m/s

TEST(Fin, PvsRudderByHand) {
  // remus100.py: U_rh^2 = u_r^2 + v_r^2 = 2.25 + 0.04 = 2.29;
  // Y_r = -0.5 rho U_rh^2 A_r CL_delta_r delta_r = -0.5 * 1026 * 2.29 * 0.0133 * 0.5 * 0.1
  //     = -0.78122205; X_r = Y_r delta_r = -0.078122205; N = x_r Y_r = -0.8 Y_r = 0.62497764.
  const Fin rudder(test::pvs_rudder(), kPvsRho);
  Vec6 expected;
  expected << -0.078122205, -0.78122205, 0, 0, 0, 0.62497764;
  EXPECT_TRUE(close(rudder.force(kVr, 0.1), expected, 1e-13));
}

TEST(Fin, PvsSternPlaneByHand) {
  // U_rv^2 = u_r^2 + w_r^2 = 2.26; Z_s = -0.5 * 1026 * 2.26 * 0.0133 * 0.7 * (-0.2) = 2.15876556;
  // X_s = -0.5 * 1026 * 2.26 * 0.0133 * 0.7 * 0.04 = -0.431753112; M = -x_s Z_s = 1.727012448.
  const Fin stern(test::pvs_stern_plane(), kPvsRho);
  Vec6 expected;
  expected << -0.431753112, 0, 2.15876556, 0, 1.727012448, 0;
  EXPECT_TRUE(close(stern.force(kVr, -0.2), expected, 1e-13));
}

TEST(Fin, PvsRunDifferences) {
  // Running PVS (c717e07) remus100().dynamics twice at eta = [0, 0, 5, 0.05, -0.1, 0.4],
  // nu = [1.5, 0.2, -0.1, 0.01, 0.02, -0.03], no current, sampleTime 1, with u_actual and
  // u_control both [delta_r, delta_s, 0] and both [0, 0, 0]: M (nu_a - nu_b) is the fin's tau
  // (rounding of the difference ~1e-15).
  const Fin rudder(test::pvs_rudder(), kPvsRho), stern(test::pvs_stern_plane(), kPvsRho);
  Vec6 r01, s02, r05;
  r01 << -7.812220500000340e-02, -7.812220499999991e-01, 0, 0, 0, 6.249776400000001e-01;
  s02 << -0.43175311200000155, 0, 2.15876556, 0, 1.7270124479999995, 0;
  // delta_r = 0.5 rad, beyond the 15 deg limit: PVS saturates it.
  r05 << -5.3544115159083672e-01, -2.0452345442519633e+00, 0, 0, 0, 1.6361876354015714e+00;
  EXPECT_TRUE(close(rudder.force(kVr, 0.1), r01, 1e-12));
  EXPECT_TRUE(close(stern.force(kVr, -0.2), s02, 1e-12));
  EXPECT_TRUE(close(rudder.force(kVr, 0.5), r05, 1e-12));
}

TEST(Fin, NoForceAtRestOrAtZeroDeflection) {
  const Fin rudder(test::pvs_rudder(), kPvsRho);
  EXPECT_EQ(rudder.force(Vec3::Zero(), 0.2), Vec6::Zero());
  EXPECT_EQ(rudder.force(kVr, 0.0), Vec6::Zero());
  // Flow along the hinge axis alone does not reach the fin.
  EXPECT_EQ(rudder.force(Vec3(0, 0, 2.0), 0.2), Vec6::Zero());
  EXPECT_EQ(rudder.force(kVr + Vec3(0, 0, 3.0), 0.2), rudder.force(kVr, 0.2));
}

TEST(Fin, LiftIsOddAndDragEvenInTheDeflection) {
  const Fin stern(test::pvs_stern_plane(), kPvsRho);
  const Vec6 plus = stern.force(kVr, 0.15), minus = stern.force(kVr, -0.15);
  EXPECT_DOUBLE_EQ(plus[kX], minus[kX]);
  EXPECT_LT(plus[kX], 0.0);  // drag always retards
  EXPECT_DOUBLE_EQ(plus[kZ], -minus[kZ]);
  EXPECT_DOUBLE_EQ(plus[kTheta], -minus[kTheta]);
}

TEST(Fin, SignConventions) {
  // PVS's rudder (axis -z) at the tail: positive delta_r pushes the tail to port (Y < 0) and
  // turns the nose to starboard (N > 0). The stern plane (axis +y): positive delta_s lifts the
  // tail (Z < 0) and pitches the nose down (M < 0).
  const Vec3 ahead(1.0, 0, 0);
  const Vec6 r = Fin(test::pvs_rudder(), kPvsRho).force(ahead, 0.1);
  EXPECT_LT(r[kY], 0.0);
  EXPECT_GT(r[kPsi], 0.0);
  const Vec6 s = Fin(test::pvs_stern_plane(), kPvsRho).force(ahead, 0.1);
  EXPECT_LT(s[kZ], 0.0);
  EXPECT_LT(s[kTheta], 0.0);
  // A right-handed rotation about +z (a rudder's leading edge to starboard) lifts to starboard.
  FinParams p = test::pvs_rudder();
  p.axis = Vec3(0, 0, 1);
  EXPECT_GT(Fin(p, kPvsRho).force(ahead, 0.1)[kY], 0.0);
  EXPECT_EQ(Fin(p, kPvsRho).lift_direction(), Vec3(0, 1, 0));
}

TEST(Fin, GrowsWithTheSpeedSquaredAndBacksWithTheSameSign) {
  const Fin rudder(test::pvs_rudder(), kPvsRho);
  EXPECT_TRUE(close(rudder.force(2.0 * kVr, 0.1), 4.0 * rudder.force(kVr, 0.1), 1e-14));
  // PVS's simplification, kept: the flow's direction does not enter.
  EXPECT_TRUE(close(rudder.force(-kVr, 0.1), rudder.force(kVr, 0.1), 1e-14));
}

TEST(Fin, MomentIsTheArmCrossTheForce) {
  FinParams p = test::pvs_stern_plane();
  p.position = Vec3(-0.7, 0.12, 0.05);  // an off-centre plane: drag now has an arm too
  const Fin fin(p, kPvsRho);
  const Vec6 tau = fin.force(kVr, 0.2);
  const Vec3 F = tau.head<3>();
  EXPECT_TRUE(close((Vec6() << F, p.position.cross(F)).finished(), tau, 1e-15));
  EXPECT_NE(tau[kPsi], 0.0);
}

TEST(Fin, SaturatesTheDeflection) {
  const Fin rudder(test::pvs_rudder(), kPvsRho);
  const double limit = 15 * test::kPvsDeg;
  EXPECT_EQ(rudder.force(kVr, 0.9), rudder.force(kVr, limit));
  EXPECT_EQ(rudder.force(kVr, -0.9), rudder.force(kVr, -limit));
  EXPECT_NE(rudder.force(kVr, 0.9 * limit), rudder.force(kVr, limit));
}

TEST(Fin, ForcePerDeflectionIsTheDerivative) {
  for (const FinParams& p : {test::pvs_rudder(), test::pvs_stern_plane()}) {
    const Fin fin(p, kPvsRho);
    for (const double delta : {-0.2, -0.05, 0.0, 0.1, 0.25}) {
      const double e = 1e-6;
      const Vec6 fd = (fin.force(kVr, delta + e) - fin.force(kVr, delta - e)) / (2 * e);
      EXPECT_TRUE(close(fin.force_per_deflection(kVr, delta), fd, 1e-8))
          << p.name << " delta " << delta;
    }
    // Beyond the limit the saturated deflection no longer moves.
    EXPECT_EQ(fin.force_per_deflection(kVr, 0.3), Vec6::Zero());
  }
  // The lift part's size is the effectiveness 1/2 rho U_f^2 A C_L: 7.8122205 N/rad here.
  EXPECT_NEAR(Fin(test::pvs_rudder(), kPvsRho).force_per_deflection(kVr, 0.0)[kY], -7.8122205,
              1e-12);
}

std::string error_of(const FinParams& p, double rho = kPvsRho) {
  try {
    Fin fin(p, rho);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Fin, RejectsBadParametersNamingTheFinAndField) {
  FinParams p = test::pvs_rudder();
  p.axis = Vec3(0, 0, 2);
  EXPECT_NE(error_of(p).find("fin 'rudder': axis = [0, 0, 2]: expected a unit"), std::string::npos)
      << error_of(p);
  p.axis = Vec3(1, 0, 0);
  EXPECT_NE(error_of(p).find("perpendicular to the body x axis"), std::string::npos);
  p = test::pvs_rudder();
  p.area = 0;
  EXPECT_NE(error_of(p).find("fin 'rudder': area = 0"), std::string::npos) << error_of(p);
  p = test::pvs_rudder();
  p.max_deflection = 2.0;
  EXPECT_NE(error_of(p).find("max_deflection = 2"), std::string::npos);
  p = test::pvs_rudder();
  p.time_constant = -1;
  EXPECT_NE(error_of(p).find("time_constant = -1"), std::string::npos);
  EXPECT_NE(error_of(test::pvs_rudder(), 0.0).find("rho = 0"), std::string::npos);
  EXPECT_EQ(error_of(test::pvs_rudder()), "");
}

}  // namespace
}  // namespace uuvtrack
