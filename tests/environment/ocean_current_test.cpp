// Ocean current: direction and frames, Gauss-Markov statistics and bounds, seeding.

#include "uuvtrack/environment/ocean_current.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <cstring>
#include <vector>

namespace uuvtrack {
namespace {

OceanCurrentParams constant(double V, double beta, double alpha = 0) {
  OceanCurrentParams p;
  p.speed.mean = V;
  p.beta.mean = beta;
  p.alpha.mean = alpha;
  return p;
}

Vec6 pose(double phi, double theta, double psi) {
  return (Vec6() << 1, 2, 3, phi, theta, psi).finished();
}

TEST(OceanCurrent, ConstantCurrentDirection) {
  OceanCurrent c(constant(0.5, kPi / 2), 1, 0);  // flowing east
  EXPECT_NEAR((c.velocity_ned() - Vec3(0, 0.5, 0)).norm(), 0, 1e-16);
  c.step(0.1);
  EXPECT_NEAR((c.velocity_ned() - Vec3(0, 0.5, 0)).norm(), 0, 1e-16);
  const OceanCurrent down(constant(0.2, 0.3, kPi / 2), 1, 0);  // straight down
  EXPECT_NEAR((down.velocity_ned() - Vec3(0, 0, 0.2)).norm(), 0, 1e-16);
  const OceanCurrent oblique(constant(2.0, 0.7, -0.4), 1, 0);
  EXPECT_NEAR(oblique.velocity_ned().norm(), 2.0, 1e-15);
  EXPECT_NEAR(std::atan2(oblique.velocity_ned()[1], oblique.velocity_ned()[0]), 0.7, 1e-15);
  EXPECT_NEAR(std::asin(oblique.velocity_ned()[2] / 2.0), -0.4, 1e-15);
}

TEST(OceanCurrent, BodyVelocityByHand) {
  const double V = 0.4;
  const OceanCurrent north(constant(V, 0.0), 1, 0);
  // Heading north: the current is all surge.
  EXPECT_NEAR((north.body_velocity(pose(0, 0, 0)) - (Vec6() << V, 0, 0, 0, 0, 0).finished()).norm(),
              0, 1e-16);
  // Heading east: a north current comes from the left, pushing to port (v < 0).
  EXPECT_NEAR(
      (north.body_velocity(pose(0, 0, kPi / 2)) - (Vec6() << 0, -V, 0, 0, 0, 0).finished()).norm(),
      0, 1e-16);
  // Nose up 30 deg, heading north: u = V cos 30, w = V sin 30 (R = R_y(theta)).
  const double th = kPi / 6;
  EXPECT_NEAR((north.body_velocity(pose(0, th, 0)) -
               (Vec6() << V * std::cos(th), 0, V * std::sin(th), 0, 0, 0).finished())
                  .norm(),
              0, 1e-16);
  // Heading east (body y to the south) and rolled 90 deg to starboard: body y turns down and
  // body z turns to -south = north, so the north current is along +z of the body.
  EXPECT_NEAR(
      (north.body_velocity(pose(kPi / 2, 0, kPi / 2)) - (Vec6() << 0, 0, V, 0, 0, 0).finished())
          .norm(),
      0, 1e-16);
  // And R is a rotation: orthonormal with det 1.
  const Mat3 R = rotation_body_to_ned(0.3, -0.5, 2.0);
  EXPECT_NEAR((R.transpose() * R - Mat3::Identity()).norm(), 0, 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  // The angular part is zero (irrotational), and nu_r = nu - nu_c.
  const Vec6 nu = (Vec6() << 1, 0.1, -0.2, 0.01, 0.02, 0.03).finished();
  const Vec6 nu_c = north.body_velocity(pose(0.1, 0.2, 0.3));
  EXPECT_TRUE(nu_c.tail<3>().isZero(0.0));
  EXPECT_EQ(north.relative_velocity(nu, pose(0.1, 0.2, 0.3)), nu - nu_c);
}

TEST(OceanCurrent, ZeroCurrentLeavesNuBitForBit) {
  const OceanCurrent none(OceanCurrentParams{}, 1, 0);
  const Vec6 nu = (Vec6() << -0.0, 1e-300, 3.7, -2.2, 0.0, 5.5).finished();
  const Vec6 nu_r = none.relative_velocity(nu, pose(0.1, 0.2, 0.3));
  EXPECT_EQ(std::memcmp(nu.data(), nu_r.data(), sizeof(double) * 6), 0);
}

/// Samples of one Gauss-Markov speed process: `n` values after `burn_in` steps of h.
std::vector<double> speed_samples(const GaussMarkovParams& gm, double h, int n, int burn_in,
                                  std::uint64_t run = 0) {
  OceanCurrentParams p;
  p.speed = gm;
  OceanCurrent c(p, 42, run);
  for (int k = 0; k < burn_in; ++k) c.step(h);
  std::vector<double> out;
  for (int k = 0; k < n; ++k) {
    c.step(h);
    out.push_back(c.speed());
  }
  return out;
}

struct Moments {
  double mean, var, lag1;
};
Moments moments(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m += v;
  m /= x.size();
  double s2 = 0, c1 = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    s2 += (x[i] - m) * (x[i] - m);
    if (i > 0) c1 += (x[i] - m) * (x[i - 1] - m);
  }
  return {m, s2 / (x.size() - 1), c1 / s2};
}

TEST(OceanCurrent, GaussMarkovStationaryStatisticsWithinConfidenceIntervals) {
  // mean 0.5 m/s, sigma 0.05 m/s/sqrt(s), mu 0.5 1/s: stationary sd 0.05/sqrt(1) = 0.05 m/s;
  // with h = 1 s the samples are an AR(1) with phi = exp(-0.5).
  GaussMarkovParams gm;
  gm.mean = 0.5;
  gm.sigma = 0.05;
  gm.mu = 0.5;
  gm.min = -10;
  gm.max = 10;
  const int N = 100000;
  const double h = 1.0, phi = std::exp(-gm.mu * h), sd = gm.sigma / std::sqrt(2 * gm.mu);
  const Moments m = moments(speed_samples(gm, h, N, 50));
  // 4-sigma intervals, the AR(1) inflation of the variance of the mean and of the variance.
  const double mean_sd = sd * std::sqrt((1 + phi) / (1 - phi) / N);
  const double var_rel_sd = std::sqrt(2 * (1 + phi * phi) / (1 - phi * phi) / N);
  EXPECT_NEAR(m.mean, gm.mean, 4 * mean_sd);
  EXPECT_NEAR(m.var / (sd * sd), 1.0, 4 * var_rel_sd);
  EXPECT_NEAR(m.lag1, phi, 4 * std::sqrt((1 - phi * phi) / N));

  // Exact discretisation: a 100 times finer step gives the same stationary spread.
  const Moments fine = moments(speed_samples(gm, 0.01, 400000, 5000));
  const double phi_f = std::exp(-gm.mu * 0.01);
  EXPECT_NEAR(fine.var / (sd * sd), 1.0,
              4 * std::sqrt(2 * (1 + phi_f * phi_f) / (1 - phi_f * phi_f) / 400000));
}

TEST(OceanCurrent, RandomWalkVarianceGrowsLinearly) {
  // mu = 0: x(t) - x(0) ~ N(0, sigma^2 t), over independent runs (run index 0..1999).
  GaussMarkovParams gm;
  gm.mean = 1.0;
  gm.sigma = 0.1;
  const int runs = 2000;
  std::vector<double> ends;
  for (int r = 0; r < runs; ++r) ends.push_back(speed_samples(gm, 0.1, 100, 0, r).back());
  const Moments m = moments(ends);
  const double var = gm.sigma * gm.sigma * 10.0;  // t = 100 steps of 0.1 s
  EXPECT_NEAR(m.mean, 1.0, 4 * std::sqrt(var / runs));
  EXPECT_NEAR(m.var / var, 1.0, 4 * std::sqrt(2.0 / runs));
}

TEST(OceanCurrent, BoundsAreRespected) {
  GaussMarkovParams gm;
  gm.mean = 0.5;
  gm.sigma = 0.1;
  gm.mu = 0.2;
  gm.min = 0.45;
  gm.max = 0.6;
  const std::vector<double> x = speed_samples(gm, 0.1, 50000, 0);
  int at_min = 0, at_max = 0;
  for (double v : x) {
    ASSERT_GE(v, gm.min);
    ASSERT_LE(v, gm.max);
    at_min += v == gm.min;
    at_max += v == gm.max;
  }
  EXPECT_GT(at_min, 0);  // the bounds are reached: the test tests them
  EXPECT_GT(at_max, 0);
}

TEST(OceanCurrent, SeededAndReproducible) {
  OceanCurrentParams p = constant(0.3, 0.5, 0.0);
  p.speed.sigma = 0.02;
  p.speed.mu = 0.1;
  p.beta.sigma = 0.05;
  p.beta.mu = 0.1;
  p.alpha.sigma = 0.01;
  OceanCurrent a(p, 9, 3), b(p, 9, 3), other_run(p, 9, 4), other_seed(p, 10, 3);
  bool differs_run = false, differs_seed = false;
  for (int k = 0; k < 1000; ++k) {
    for (OceanCurrent* c : {&a, &b, &other_run, &other_seed}) c->step(0.01);
    ASSERT_EQ(a.velocity_ned(), b.velocity_ned());
    differs_run |= a.velocity_ned() != other_run.velocity_ned();
    differs_seed |= a.velocity_ned() != other_seed.velocity_ned();
  }
  EXPECT_TRUE(differs_run);
  EXPECT_TRUE(differs_seed);
  EXPECT_NE(a.beta(), 0.5);
}

TEST(OceanCurrent, OneProcessDoesNotShiftAnother) {
  // The speed's path is the same whether the direction varies or not.
  OceanCurrentParams p = constant(0.3, 0.5);
  p.speed.sigma = 0.02;
  p.speed.mu = 0.1;
  OceanCurrentParams q = p;
  q.beta.sigma = 0.05;
  OceanCurrent a(p, 9, 0), b(q, 9, 0);
  for (int k = 0; k < 100; ++k) {
    a.step(0.01);
    b.step(0.01);
    ASSERT_EQ(a.speed(), b.speed()) << k;
  }
  EXPECT_NE(a.beta(), b.beta());
}

TEST(OceanCurrent, RefusesBadParameters) {
  GaussMarkovParams gm;
  gm.mean = 1;
  gm.min = 2;
  gm.max = 3;
  EXPECT_THROW(GaussMarkovProcess{gm}, std::invalid_argument);
  gm.min = 0;
  gm.sigma = -1;
  EXPECT_THROW(GaussMarkovProcess{gm}, std::invalid_argument);
  EXPECT_THROW(OceanCurrent(constant(-0.1, 0), 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
