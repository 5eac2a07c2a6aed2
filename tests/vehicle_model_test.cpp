// The vehicle model (Eqs. 5-10): analytic derivatives, inverses and energy invariants.

#include "uuvtrack/vehicle_model.h"

#include <gtest/gtest.h>

#include "test_support.h"
#include "uuvtrack/rk4.h"

namespace uuvtrack {
namespace {

/// A smooth pose trajectory with its exact rate.
Vec5 eta_of(double t) {
  return (Vec5() << 1.0 + 0.5 * t, -2.0 + std::sin(t), 0.3 * t * t, 0.6 * std::sin(0.7 * t),
          1.5 * std::cos(0.4 * t) + 0.2 * t)
      .finished();
}
Vec5 eta_dot_of(double t) {
  return (Vec5() << 0.5, std::cos(t), 0.6 * t, 0.42 * std::cos(0.7 * t),
          -0.6 * std::sin(0.4 * t) + 0.2)
      .finished();
}

TEST(VehicleModel, JDotMatchesCentralDifferencesOfJAlongATrajectory) {
  const double h = 1e-5;
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const Mat5 numeric =
        (VehicleModel::J(eta_of(t + h)) - VehicleModel::J(eta_of(t - h))) / (2 * h);
    const Mat5 analytic = VehicleModel::J_dot(eta_of(t), eta_dot_of(t));
    EXPECT_LT((numeric - analytic).cwiseAbs().maxCoeff(), 1e-8) << "t = " << t;
  }
}

TEST(VehicleModel, JDotTimesMatchesTheMatrix) {
  const Vec5 v = (Vec5() << 0.3, -0.2, 0.1, 0.05, -0.07).finished();
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const Vec5 expected = VehicleModel::J_dot(eta_of(t), eta_dot_of(t)) * v;
    EXPECT_LT((J_dot_times(Attitude(eta_of(t)), eta_dot_of(t), v) - expected).norm(), 1e-14);
  }
}

TEST(VehicleModel, JInverseTimesJIsIdentity) {
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const Mat5 product = VehicleModel::J_inv(eta_of(t)) * VehicleModel::J(eta_of(t));
    EXPECT_LT((product - Mat5::Identity()).cwiseAbs().maxCoeff(), 1e-14) << "t = " << t;
    const Vec5 v = eta_dot_of(t);
    EXPECT_LT((J_times(eta_of(t), v) - VehicleModel::J(eta_of(t)) * v).norm(), 1e-14);
    EXPECT_LT((J_inv_times(eta_of(t), v) - VehicleModel::J_inv(eta_of(t)) * v).norm(), 1e-14);
  }
}

TEST(VehicleModel, CoriolisIsSkewSymmetricAndMatchesItsExpandedForm) {
  const VehicleModel model(test::paper_vehicle());
  VehicleParameters undamped = test::paper_vehicle();
  undamped.X_u = undamped.Y_v = undamped.Z_w = undamped.M_q = undamped.N_r = 0;
  undamped.X_uu = undamped.Y_vv = undamped.Z_ww = undamped.M_qq = undamped.N_rr = 0;
  const VehicleModel no_damping(undamped);
  for (double t = 0.0; t < 5.0; t += 0.5) {
    const Vec5 nu = eta_dot_of(t);
    const Mat5 C = model.C(nu);
    EXPECT_LT((C + C.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(nu.dot(C * nu), 0.0, 1e-10);  // C does no work
    EXPECT_LT((no_damping.coriolis_damping_force(nu) - C * nu).norm(), 1e-10);
    EXPECT_LT((model.coriolis_damping_force(nu) - (C + model.D(nu)) * nu).norm(), 1e-10);
  }
}

TEST(VehicleModel, DampingIsPositiveDefiniteForThePaperVehicle) {
  const VehicleModel model(test::paper_vehicle());
  const Vec5 nu = (Vec5() << -0.5, 0.2, 0.0, 0.1, -0.3).finished();
  EXPECT_GT(model.D(nu).diagonal().minCoeff(), 0.0);
  EXPECT_GT(model.M_diagonal().minCoeff(), 0.0);
}

TEST(VehicleModel, RestoringForcesFollowEq9) {
  const VehicleModel model(test::paper_vehicle());
  const Vec5 eta = (Vec5() << 0, 0, 0, 0.3, 1.0).finished();
  const Vec5 g = model.g(eta);
  // Neutral buoyancy: only the pitch moment -z_B B sin(theta) remains; it restores (> 0 for theta >
  // 0).
  EXPECT_DOUBLE_EQ(g[0], 0.0);
  EXPECT_DOUBLE_EQ(g[2], 0.0);
  EXPECT_NEAR(g[3], 0.05 * 1813.0 * std::sin(0.3), 1e-12);
  EXPECT_GT(g[3], 0.0);
}

/// Free motion: nu_dot with tau = 0, delta = 0, integrated with RK4 at 1 ms.
double kinetic_energy(const VehicleModel& m, const Vec5& nu) {
  return 0.5 * nu.dot(m.M_diagonal().cwiseProduct(nu));
}

Vec10 free_motion_step(const VehicleModel& model, const Vec10& x, double h) {
  const auto f = [&](double, const Vec10& s) {
    Vec10 dx;
    dx << J_times(s.head<5>(), s.tail<5>()),
        model.nu_dot(s.head<5>(), s.tail<5>(), Vec5::Zero(), Vec5::Zero());
    return dx;
  };
  return rk4_step(f, 0.0, x, h);
}

TEST(VehicleModel, KineticEnergyIsConservedWithoutDampingAndRestoringForces) {
  VehicleParameters p = test::paper_vehicle();
  p.X_u = p.Y_v = p.Z_w = p.M_q = p.N_r = 0;
  p.X_uu = p.Y_vv = p.Z_ww = p.M_qq = p.N_rr = 0;
  p.W = p.B = 0;  // g = 0
  const VehicleModel model(p);
  Vec10 x;
  x << 0, 0, 0, 0.1, 0.2, 0.8, -0.3, 0.2, 0.05, 0.4;
  const double e0 = kinetic_energy(model, x.tail<5>());
  double worst = 0;
  for (int k = 0; k < 60000; ++k) {  // 60 s at 1 ms
    x = free_motion_step(model, x, 1e-3);
    worst = std::max(worst, std::abs(kinetic_energy(model, x.tail<5>()) - e0) / e0);
  }
  EXPECT_LT(worst, 1e-9) << "relative energy drift over 60 s";
}

TEST(VehicleModel, DampingNeverAddsEnergy) {
  VehicleParameters p = test::paper_vehicle();
  p.W = p.B = 0;
  const VehicleModel model(p);
  Vec10 x;
  x << 0, 0, 0, 0.1, 0.2, 0.8, -0.3, 0.2, 0.05, 0.4;
  double e = kinetic_energy(model, x.tail<5>());
  const double e0 = e;
  for (int k = 0; k < 20000; ++k) {
    x = free_motion_step(model, x, 1e-3);
    const double e_next = kinetic_energy(model, x.tail<5>());
    ASSERT_LE(e_next, e * (1 + 1e-12)) << "step " << k;
    e = e_next;
  }
  EXPECT_LT(e, 0.01 * e0);  // and it does dissipate
}

}  // namespace
}  // namespace uuvtrack

namespace uuvtrack {
namespace {

TEST(VehicleModel, NearbyAttitudeMatchesSinAndCos) {
  const Vec5 base = (Vec5() << 0, 0, 0, -0.13, 2.9).finished();
  const Attitude a0(base);
  for (const double d : {0.0, 1e-7, -3e-4, 2e-3, -0.0099, 0.02, -0.5}) {
    Vec5 eta = base;
    eta[3] += d;
    eta[4] -= 0.7 * d;
    const Attitude nearby(a0, eta[3] - base[3], eta[4] - base[4], eta[3], eta[4]), direct(eta);
    EXPECT_NEAR(nearby.st, direct.st, 4e-16) << d;
    EXPECT_NEAR(nearby.ct, direct.ct, 4e-16) << d;
    EXPECT_NEAR(nearby.sp, direct.sp, 4e-16) << d;
    EXPECT_NEAR(nearby.cp, direct.cp, 4e-16) << d;
  }
}

}  // namespace
}  // namespace uuvtrack
