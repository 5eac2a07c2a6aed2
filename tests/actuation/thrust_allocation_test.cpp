// Thrust allocation: exactness, limits, redistribution, symmetry, rank deficiency.

#include "uuvtrack/actuation/thrust_allocation.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "support/plant_test_support.h"

namespace uuvtrack {
namespace {

Vec6 random_wrench(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vec6 tau;
  for (int i = 0; i < 6; ++i) tau[i] = u(rng);
  return tau;
}

TEST(ThrustAllocation, FeasibleWrenchIsReproducedExactly) {
  const ThrustAllocator a(test::bluerov2_heavy_thrusters());
  ASSERT_EQ(a.rank(), 6);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 1000; ++k) {
    // Small enough to stay inside the limits: forces up to 10 N, moments up to 1 N m.
    Vec6 tau = random_wrench(rng, 10.0);
    tau.tail<3>() *= 0.1;
    const AllocationResult r = a.allocate(tau);
    ASSERT_EQ(r.saturated, 0) << tau.transpose();
    EXPECT_EQ(r.passes, 1);
    EXPECT_TRUE(r.feasible);
    EXPECT_LE((a.B() * r.f - tau).cwiseAbs().maxCoeff(), 1e-12) << tau.transpose();
    EXPECT_LE(r.residual.cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ThrustAllocation, IsTheWeightedPseudoInverse) {
  // Against the textbook formula f = W^-1 B^T (B W^-1 B^T)^-1 tau, solved here with a
  // Cholesky factorisation, with unequal weights.
  std::vector<Thruster> thrusters = test::bluerov2_heavy_thrusters();
  for (size_t i = 0; i < thrusters.size(); ++i) thrusters[i].weight = 1.0 + 0.5 * i;
  const ThrustAllocator a(thrusters);
  const Eigen::MatrixXd B = a.B();
  Eigen::VectorXd w_inv(8);
  for (int i = 0; i < 8; ++i) w_inv[i] = 1.0 / thrusters[static_cast<size_t>(i)].weight;
  const Eigen::MatrixXd A = B * w_inv.asDiagonal() * B.transpose();
  const Vec6 tau = (Vec6() << 3, -2, 5, 0.2, -0.3, 0.4).finished();
  const Eigen::VectorXd expected = w_inv.asDiagonal() * B.transpose() * A.llt().solve(tau);
  const AllocationResult r = a.allocate(tau);
  ASSERT_EQ(r.saturated, 0);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(r.f[i], expected[i], 1e-12) << i;
}

TEST(ThrustAllocation, LimitsAreNeverExceeded) {
  const std::vector<Thruster> thrusters = test::bluerov2_heavy_thrusters();
  const ThrustAllocator a(thrusters);
  std::mt19937_64 rng(11);
  int saturated_runs = 0;
  for (int k = 0; k < 5000; ++k) {
    const Vec6 tau = random_wrench(rng, 400.0);
    for (const AllocationResult& r : {a.allocate(tau), a.allocate_clamped(tau)}) {
      for (int i = 0; i < 8; ++i) {
        ASSERT_GE(r.f[i], thrusters[static_cast<size_t>(i)].f_min) << tau.transpose();
        ASSERT_LE(r.f[i], thrusters[static_cast<size_t>(i)].f_max) << tau.transpose();
      }
      EXPECT_TRUE(r.wrench.isApprox(a.B() * r.f));
      EXPECT_LE(r.passes, 9);
    }
    saturated_runs += a.allocate(tau).saturated > 0;
  }
  EXPECT_GT(saturated_runs, 4000);  // the draw does saturate: the test tests something
}

TEST(ThrustAllocation, RedistributionBeatsClampingOnASaturatedCommand) {
  const ThrustAllocator a(test::bluerov2_heavy_thrusters());
  // Full surge plus yaw: the pseudo-inverse asks two horizontal thrusters for more than
  // 51.5 N; the others have room to spare.
  const Vec6 tau = (Vec6() << 120, 0, 0, 0, 0, 8).finished();
  const AllocationResult clamped = a.allocate_clamped(tau);
  const AllocationResult redistributed = a.allocate(tau);
  ASSERT_GT(clamped.saturated, 0);
  EXPECT_GT(redistributed.passes, 1);
  EXPECT_LT(redistributed.residual.norm(), 0.5 * clamped.residual.norm())
      << "redistributed " << redistributed.residual.transpose() << "\nclamped "
      << clamped.residual.transpose();

  // Over many saturated commands, never worse than clamping.
  std::mt19937_64 rng(5);
  int better = 0, saturated = 0;
  for (int k = 0; k < 2000; ++k) {
    Vec6 t = random_wrench(rng, 150.0);
    t.tail<3>() *= 0.1;
    const AllocationResult c = a.allocate_clamped(t), r = a.allocate(t);
    if (c.saturated == 0) continue;
    ++saturated;
    EXPECT_LE(r.residual.norm(), c.residual.norm() * (1 + 1e-12) + 1e-12) << t.transpose();
    better += r.residual.norm() < c.residual.norm() - 1e-9;
  }
  EXPECT_GT(saturated, 500);
  EXPECT_GT(better, saturated / 2);
}

TEST(ThrustAllocation, RedistributionReachesAFeasibleCommandTheClampMisses) {
  // 100 N of surge and 4 N m of yaw: the pseudo-inverse asks h4 (a rear thruster, pushing
  // backwards) for 100/(4 cos 45) + 4/(4 arm) = 40.66 N of reverse thrust, past its 40.2 N.
  // Adding the horizontal thrusters' null direction (all four pushing equally, which cancels)
  // makes room, so the command is feasible: redistribution finds it, the clamp does not.
  const ThrustAllocator a(test::bluerov2_heavy_thrusters());
  const Vec6 tau = (Vec6() << 100, 0, 0, 0, 0, 4).finished();
  const AllocationResult clamped = a.allocate_clamped(tau);
  EXPECT_NEAR(a.pseudo_inverse().row(3) * tau, -100 / (4 * std::sqrt(0.5)) - 4 / (4 * 0.188798),
              1e-4);
  EXPECT_EQ(clamped.saturated, 1);
  EXPECT_GT(clamped.residual.norm(), 0.1);
  const AllocationResult r = a.allocate(tau);
  EXPECT_TRUE(r.feasible) << r.residual.transpose();
  EXPECT_LE((a.B() * r.f - tau).norm(), 1e-9);
}

TEST(ThrustAllocation, PureYawUsesTheFourHorizontalThrustersSymmetrically) {
  const ThrustAllocator a(test::bluerov2_heavy_thrusters());
  const double N = 3.0;  // N m
  const AllocationResult r = a.allocate((Vec6() << 0, 0, 0, 0, 0, N).finished());
  ASSERT_EQ(r.saturated, 0);
  // Each gives N / (4 arm), arm = (0.156 + 0.111)/sqrt(2) m, in the sense that turns to
  // starboard: h1, h4 push backwards-to-starboard... their sign is the sign of their yaw arm.
  const double arm = (0.156 + 0.111) / std::sqrt(2.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(std::abs(r.f[i]), N / (4 * arm), 1e-12) << i;
    EXPECT_GT(r.f[i] * a.B()(kPsi, i), 0.0) << i;
  }
  for (int i = 4; i < 8; ++i) EXPECT_NEAR(r.f[i], 0.0, 1e-12) << i;
  EXPECT_NEAR(r.f[0], -r.f[1], 1e-12);
  EXPECT_NEAR(r.f[0], r.f[3], 1e-12);
  EXPECT_NEAR(r.f[1], r.f[2], 1e-12);
}

TEST(ThrustAllocation, InactiveDofsAreNotAllocated) {
  // The paper's five DOFs: a roll moment in tau is ignored, and not an error.
  const ThrustAllocator a(test::bluerov2_heavy_thrusters(), DofSet::paper());
  EXPECT_EQ(a.rank(), 5);
  EXPECT_TRUE(a.pseudo_inverse().col(kPhi).isZero(0.0));
  const Vec6 tau = (Vec6() << 5, 1, -2, 7.0, 0.3, 0.2).finished();
  const AllocationResult r = a.allocate(tau);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.residual[kPhi], 0.0);
  for (int i : DofSet::paper()) EXPECT_NEAR(r.wrench[i], tau[i], 1e-12) << i;
}

TEST(ThrustAllocation, RankDeficientLayoutGivesTheLeastSquaresWrench) {
  // Only the four horizontal thrusters: no heave, pitch tied to surge and roll to sway (they
  // sit 0.085 m below the origin), so B has rank 3. A pure yaw command is still met exactly;
  // a heave command cannot be, and comes back whole as the residual.
  std::vector<Thruster> horizontal = test::bluerov2_heavy_thrusters();
  horizontal.resize(4);
  const ThrustAllocator a(horizontal);
  EXPECT_EQ(a.rank(), 3);
  const AllocationResult yaw = a.allocate((Vec6() << 0, 0, 0, 0, 0, 2).finished());
  EXPECT_TRUE(yaw.feasible);
  const Vec6 heave = (Vec6() << 0, 0, 10, 0, 0, 0).finished();
  const AllocationResult r = a.allocate(heave);
  EXPECT_FALSE(r.feasible);
  EXPECT_NEAR((r.residual - heave).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.f.norm(), 0.0, 1e-12);
}

TEST(ThrustAllocation, RefusesInconsistentInput) {
  const ThrustMatrix B = thrust_configuration_matrix(test::bluerov2_heavy_thrusters());
  const ThrustVector lo = ThrustVector::Constant(8, -1), hi = ThrustVector::Constant(8, 1);
  EXPECT_THROW(ThrustAllocator(B, lo.head(7), hi), std::invalid_argument);
  EXPECT_THROW(ThrustAllocator(B, hi, lo), std::invalid_argument);
  EXPECT_THROW(ThrustAllocator(B, lo, hi, DofSet::all(), ThrustVector::Zero(8)),
               std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
