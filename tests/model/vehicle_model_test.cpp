// Fossen's 6-DOF model in a DOF set: analytic derivatives, inverses, energy invariants, the
// textbook functions, and the paper's 5-DOF model as the 6-DOF one with roll removed.

#include "uuvtrack/model/vehicle_model.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "support/test_support.h"
#include "uuvtrack/model/gnc.h"
#include "uuvtrack/core/rk4.h"

namespace uuvtrack {
namespace {

/// A smooth 6-DOF pose trajectory with its exact rate (roll, pitch and yaw all moving).
Vec6 eta_of(double t) {
  return (Vec6() << 1.0 + 0.5 * t, -2.0 + std::sin(t), 0.3 * t * t, 0.4 * std::cos(1.1 * t),
          0.6 * std::sin(0.7 * t), 1.5 * std::cos(0.4 * t) + 0.2 * t)
      .finished();
}
Vec6 eta_dot_of(double t) {
  return (Vec6() << 0.5, std::cos(t), 0.6 * t, -0.44 * std::sin(1.1 * t), 0.42 * std::cos(0.7 * t),
          -0.6 * std::sin(0.4 * t) + 0.2)
      .finished();
}

/// The paper's vehicle given in all six DOFs (roll inertia, damping and restoring added).
VehicleParameters paper_vehicle_in_6_dof() {
  VehicleParameters p = test::paper_vehicle();
  p.dofs = DofSet::all();
  p.I_o(0, 0) = 20;
  p.M_A(3, 3) = 10;
  p.D_L(3, 3) = 30;
  p.D_quadratic[3] = 40;
  return p;
}

Vec12 free_motion_step(const VehicleModel& model, const Vec12& x, double h) {
  const auto f = [&](double, const Vec12& s) {
    Vec12 dx;
    dx << model.J_times(Attitude(Vec6(s.head<6>())), s.tail<6>()),
        model.nu_dot(Vec6(s.head<6>()), s.tail<6>(), Vec6::Zero(), Vec6::Zero());
    return dx;
  };
  return rk4_step(f, 0.0, x, h);
}

double kinetic_energy(const VehicleModel& m, const Vec6& nu) { return 0.5 * nu.dot(m.M() * nu); }

TEST(VehicleModel, JDotMatchesCentralDifferencesOfJIn6Dof) {
  const VehicleModel model(test::full_vehicle());
  const double h = 1e-5;
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const Mat6 numeric = (model.J(eta_of(t + h)) - model.J(eta_of(t - h))) / (2 * h);
    const Mat6 analytic = model.J_dot(eta_of(t), eta_dot_of(t));
    EXPECT_LT((numeric - analytic).cwiseAbs().maxCoeff(), 1e-8) << "t = " << t;
    // and the matrix-free form agrees
    const Vec6 v = eta_dot_of(t + 1);
    EXPECT_LT((model.J_dot_times(Attitude(eta_of(t)), eta_dot_of(t), v) - analytic * v).norm(),
              1e-13);
  }
}

TEST(VehicleModel, JDotMatchesCentralDifferencesInThePaperDofSet) {
  const VehicleModel model(test::paper_vehicle());
  const double h = 1e-5;
  const auto no_roll = [](Vec6 v) { return (v[kPhi] = 0, v); };
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const Mat6 numeric =
        (model.J(no_roll(eta_of(t + h))) - model.J(no_roll(eta_of(t - h)))) / (2 * h);
    const Mat6 analytic = model.J_dot(no_roll(eta_of(t)), no_roll(eta_dot_of(t)));
    EXPECT_LT((numeric - analytic).cwiseAbs().maxCoeff(), 1e-8) << "t = " << t;
  }
}

TEST(VehicleModel, JAndItsInverseAgreeWithTheTextbookFunctions) {
  const VehicleModel model(test::full_vehicle());
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const Vec6 eta = eta_of(t);
    const Mat6 J = model.J(eta);
    EXPECT_LT((J - gnc::eulerang(eta[kPhi], eta[kTheta], eta[kPsi])).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((model.J_inv(eta) * J - Mat6::Identity()).cwiseAbs().maxCoeff(), 1e-13);
    const Vec6 v = eta_dot_of(t);
    EXPECT_LT((model.J_inv_times(Attitude(eta), v) - model.J_inv(eta) * v).norm(), 1e-14);
  }
}

TEST(VehicleModel, InverseOfJOnEveryDofSetWithTheOtherAnglesAtZero) {
  for (const unsigned bits : {0b110111u, 0b100111u, 0b100011u}) {
    VehicleParameters p = test::full_vehicle();
    p.dofs = DofSet::from_bits(bits);
    const VehicleModel model(p);
    const Mat6 I = Vec6(p.dofs.mask()).asDiagonal();
    for (double t = 0.0; t < 10.0; t += 0.37) {
      Vec6 eta = eta_of(t).cwiseProduct(p.dofs.mask());
      EXPECT_LT((model.J_inv(eta) * model.J(eta) - I).cwiseAbs().maxCoeff(), 1e-13)
          << "DOF set " << bits << ", t = " << t;
    }
  }
}

TEST(VehicleModel, MassMatrixIsFossensAndSymmetricPositiveDefinite) {
  const VehicleParameters p = test::full_vehicle();
  const VehicleModel model(p);
  const Mat6 M = model.M();
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat6>(M).eigenvalues().minCoeff(), 0.0);
  // M_RB about CO from the one about CG (Fossen 2021, eq. 3.44): H^T M_CG H with I_g = I_o + m S^2
  const Mat3 S = gnc::Smtrx(p.r_G);
  Mat6 M_cg = Mat6::Zero();
  M_cg.topLeftCorner<3, 3>() = p.m * Mat3::Identity();
  M_cg.bottomRightCorner<3, 3>() = p.I_o + p.m * S * S;
  const Mat6 H = gnc::Hmtrx(p.r_G);
  EXPECT_LT((model.M_RB() - H.transpose() * M_cg * H).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((model.M_inv() * M - Mat6::Identity()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(VehicleModel, CoriolisIsSkewSymmetricAndEqualsTheTextbookM2c) {
  const VehicleParameters p = test::full_vehicle();
  const VehicleModel model(p);
  VehicleParameters undamped = p;
  undamped.D_L.setZero();
  undamped.D_quadratic.setZero();
  const VehicleModel no_damping(undamped);
  for (double t = 0.0; t < 5.0; t += 0.5) {
    const Vec6 nu = eta_dot_of(t);
    const Mat6 C = model.C(nu);
    EXPECT_LT((C + C.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(nu.dot(C * nu), 0.0, 1e-10);  // C does no work
    EXPECT_LT((C - gnc::m2c(model.M_RB(), nu) - gnc::m2c(p.M_A, nu)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((no_damping.coriolis_damping_force(nu) - C * nu).norm(), 1e-10);
    EXPECT_LT((model.coriolis_damping_force(nu) - (C + model.D(nu)) * nu).norm(), 1e-10);
    EXPECT_LT((model.coriolis_damping_force(nu, nu) - model.coriolis_damping_force(nu)).norm(),
              1e-10);
  }
}

TEST(VehicleModel, RestoringForcesAreFossensGvect) {
  const VehicleParameters p = test::full_vehicle();
  const VehicleModel model(p);
  for (double t = 0.0; t < 5.0; t += 0.5) {
    const Vec6 eta = eta_of(t);
    const Vec6 expected = gnc::gvect(p.W, p.B, eta[kTheta], eta[kPhi], p.r_G, p.r_B);
    EXPECT_LT((model.g(eta) - expected).norm(), 1e-12) << "t = " << t;
  }
  // The paper's vehicle, neutral: only the pitch moment -z_B B sin(theta) remains; it restores.
  const VehicleModel paper(test::paper_vehicle());
  const Vec6 g = paper.g((Vec6() << 0, 0, 0, 0, 0.3, 1.0).finished());
  EXPECT_DOUBLE_EQ(g[kX], 0.0);
  EXPECT_DOUBLE_EQ(g[kZ], 0.0);
  EXPECT_NEAR(g[kTheta], 0.05 * 1813.0 * std::sin(0.3), 1e-12);
}

TEST(VehicleModel, KineticEnergyIsConservedWithoutDampingAndRestoringForcesIn6Dof) {
  VehicleParameters p = test::full_vehicle();
  p.D_L.setZero();
  p.D_quadratic.setZero();
  p.W = p.B = 0;  // g = 0
  const VehicleModel model(p);
  Vec12 x;
  x << 0, 0, 0, 0.1, 0.2, 0.3, 0.8, -0.3, 0.2, 0.3, 0.05, 0.4;
  const double e0 = kinetic_energy(model, x.tail<6>());
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {  // 20 s at 1 ms
    x = free_motion_step(model, x, 1e-3);
    worst = std::max(worst, std::abs(kinetic_energy(model, x.tail<6>()) - e0) / e0);
  }
  EXPECT_LT(worst, 1e-9) << "relative energy drift over 20 s";
}

TEST(VehicleModel, DampingNeverAddsEnergy) {
  VehicleParameters p = test::full_vehicle();
  p.W = p.B = 0;
  const VehicleModel model(p);
  Vec12 x;
  x << 0, 0, 0, 0.1, 0.2, 0.3, 0.8, -0.3, 0.2, 0.3, 0.05, 0.4;
  double e = kinetic_energy(model, x.tail<6>());
  const double e0 = e;
  for (int k = 0; k < 20000; ++k) {
    x = free_motion_step(model, x, 1e-3);
    const double e_next = kinetic_energy(model, x.tail<6>());
    ASSERT_LE(e_next, e * (1 + 1e-12)) << "step " << k;
    e = e_next;
  }
  EXPECT_LT(e, 0.01 * e0);  // and it does dissipate
}

TEST(VehicleModel, FiveDofPaperModelIsTheSixDofModelWithRollHeldAtZero) {
  const VehicleModel five(test::paper_vehicle());
  const VehicleModel six(paper_vehicle_in_6_dof());
  ASSERT_EQ(five.dofs(), DofSet::paper());
  const Vec6 tau = (Vec6() << 80, -40, 30, 0, 6, -9).finished();
  const Vec6 delta = (Vec6() << 0.1, -0.2, 0.3, 0, 0.05, -0.07).finished();
  for (double t = 0.0; t < 10.0; t += 0.37) {
    Vec6 eta = eta_of(t), nu = eta_dot_of(t);
    eta[kPhi] = 0;
    nu[kPhi] = 0;  // p, the roll rate
    const Vec6 nu_dot_5 = five.nu_dot(eta, nu, tau, delta),
               nu_dot_6 = six.nu_dot(eta, nu, tau, delta);
    const Vec6 eta_dot_5 = five.J_times(Attitude(eta), nu),
               eta_dot_6 = six.J_times(Attitude(eta), nu);
    for (int i : DofSet::paper()) {
      EXPECT_NEAR(nu_dot_5[i], nu_dot_6[i], 1e-12 * (1 + std::abs(nu_dot_6[i]))) << i;
      EXPECT_NEAR(eta_dot_5[i], eta_dot_6[i], 1e-12 * (1 + std::abs(eta_dot_6[i]))) << i;
    }
    // roll is held in the 5-DOF model: no roll rate, no roll acceleration
    EXPECT_EQ(nu_dot_5[kPhi], 0.0);
    EXPECT_EQ(eta_dot_5[kPhi], 0.0);
  }
}

TEST(VehicleModel, StateDerivativeAndThetaAreTheirFormulasBitForBit) {
  // The plant's one-call derivative and Theta (straight lines for the paper's diagonal vehicle,
  // the general functions otherwise) give exactly the bits of the functions they compose.
  const Vec6 tau = (Vec6() << 80, -40, 30, 0, 6, -9).finished();
  const Vec6 delta = (Vec6() << 0.1, -0.2, 0.3, 0, 0.05, -0.07).finished();
  VehicleParameters heavy = test::paper_vehicle();  // W != B: restoring forces in every row
  heavy.W += 25;
  heavy.r_G = Vec3(0.02, 0, 0.05);
  for (const VehicleParameters& p : {test::paper_vehicle(), heavy, paper_vehicle_in_6_dof()}) {
    const VehicleModel model(p);
    for (double t = 0.0; t < 10.0; t += 0.37) {
      Vec6 eta = eta_of(t), nu = eta_dot_of(t);
      if (!p.dofs.contains(kPhi)) eta[kPhi] = nu[kPhi] = 0;
      const Vec6 mask = p.dofs.mask();
      eta = eta.cwiseProduct(mask);
      nu = nu.cwiseProduct(mask);
      const Attitude a(eta);
      const Vec12 x_dot = model.state_derivative(a, nu, tau.cwiseProduct(mask),
                                                 delta.cwiseProduct(mask));
      const Vec6 eta_dot = model.J_times(a, nu);
      const Vec6 nu_dot = model.nu_dot(a, nu, tau.cwiseProduct(mask), delta.cwiseProduct(mask));
      // Theta (Eq. 13), a straight line for the paper's vehicle too, against its formula
      const Vec6 theta = model.J_times(a, -model.M_inv_times(model.coriolis_damping_force(nu) +
                                                             model.g(a))) +
                         model.J_dot_times(a, model.J_times(a, nu), nu);
      const Vec6 Theta = model.Theta(a, nu);
      for (int i = 0; i < 6; ++i) {
        ASSERT_EQ(x_dot[i], eta_dot[i]) << p.name << " t = " << t << " eta_dot " << i;
        ASSERT_EQ(x_dot[6 + i], nu_dot[i]) << p.name << " t = " << t << " nu_dot " << i;
        ASSERT_EQ(Theta[i], theta[i]) << p.name << " t = " << t << " Theta " << i;
      }
    }
  }
}

TEST(VehicleModel, NearbyAttitudeMatchesSinAndCos) {
  const Vec6 base = (Vec6() << 0, 0, 0, 0.4, -0.13, 2.9).finished();
  const Attitude a0(base);
  for (const double d : {0.0, 1e-7, -3e-4, 2e-3, -0.0099, 0.02, -0.5}) {
    Vec6 eta = base;
    eta[kPhi] += 0.5 * d;
    eta[kTheta] += d;
    eta[kPsi] -= 0.7 * d;
    const Attitude nearby(a0, base, eta), direct(eta);
    EXPECT_NEAR(nearby.sphi, direct.sphi, 4e-16) << d;
    EXPECT_NEAR(nearby.cphi, direct.cphi, 4e-16) << d;
    EXPECT_NEAR(nearby.st, direct.st, 4e-16) << d;
    EXPECT_NEAR(nearby.ct, direct.ct, 4e-16) << d;
    EXPECT_NEAR(nearby.sp, direct.sp, 4e-16) << d;
    EXPECT_NEAR(nearby.cp, direct.cp, 4e-16) << d;
  }
}

TEST(VehicleModel, ScaledParametersScaleTheirMatrices) {
  const VehicleParameters p = test::full_vehicle();
  const VehicleParameters s = scale_parameters(p, {0.8, 0.9, 1.2, 1.3, 1.1});
  EXPECT_DOUBLE_EQ(s.m, 0.8 * p.m);
  EXPECT_LT((s.I_o - 0.9 * p.I_o).norm(), 1e-14);
  EXPECT_LT((s.M_A - 1.2 * p.M_A).norm(), 1e-14);
  EXPECT_LT((s.D_L - 1.3 * p.D_L).norm(), 1e-14);
  EXPECT_DOUBLE_EQ(s.W, 1.1 * p.W);
  EXPECT_DOUBLE_EQ(s.B, 1.1 * p.B);
}

}  // namespace
}  // namespace uuvtrack
