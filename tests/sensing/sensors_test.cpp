// Sensors and delays: zero-noise identity, noise statistics, sample-and-hold, delay exactness.

#include "uuvtrack/sensing/sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "uuvtrack/actuation/actuator_delay.h"
#include "uuvtrack/core/random_streams.h"

namespace uuvtrack {
namespace {

MeasurementChannel channel(const MeasurementParams& p, bool wrap = true) {
  return MeasurementChannel(p, random_stream(1, 0, RandomStream::PoseNoise), wrap);
}

Vec6 constant6(double v) { return Vec6::Constant(v); }

TEST(Sensors, CleanChannelsReturnTheTruthBitForBit) {
  Sensors s(SensorParams{}, 123, 0);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int k = 0; k < 1000; ++k) {
    Vec6 x;
    for (int i = 0; i < 6; ++i) x[i] = u(rng);
    if (k == 0) x[kPsi] = -0.0;  // signed zero, and angles beyond pi: left alone
    const Vec6 eta = s.measure_pose(x), nu = s.measure_velocity(x);
    ASSERT_EQ(std::memcmp(eta.data(), x.data(), sizeof(double) * 6), 0) << k;
    ASSERT_EQ(std::memcmp(nu.data(), x.data(), sizeof(double) * 6), 0) << k;
  }
}

TEST(Sensors, NoiseMeanIsTheBiasAndItsSpreadTheSigma) {
  MeasurementParams p;
  p.sigma << 0.01, 0.02, 0.05, 0.005, 0.001, 0.003;
  p.bias << 0.1, -0.05, 0.0, 0.002, -0.001, 0.01;
  MeasurementChannel c = channel(p);
  const Vec6 truth = (Vec6() << 3, -2, 1, 0.1, -0.2, 0.5).finished();
  const int N = 100000;
  Vec6 sum = Vec6::Zero(), sum2 = Vec6::Zero();
  Eigen::Matrix<double, 6, 6> cross = Eigen::Matrix<double, 6, 6>::Zero();
  for (int k = 0; k < N; ++k) {
    const Vec6 e = c.measure(truth) - truth - p.bias;
    sum += e;
    sum2 += e.cwiseProduct(e);
    cross += e * e.transpose();
  }
  for (int i = 0; i < 6; ++i) {
    const double mean = sum[i] / N, sd = std::sqrt(sum2[i] / N - mean * mean);
    // 4-sigma intervals: the mean's sd is sigma/sqrt(N), the sample sd's about sigma/sqrt(2N).
    EXPECT_NEAR(mean, 0.0, 4 * p.sigma[i] / std::sqrt(N)) << i;
    EXPECT_NEAR(sd / p.sigma[i], 1.0, 4 / std::sqrt(2.0 * N)) << i;
    for (int j = 0; j < i; ++j)  // independent DOFs: correlation within 4/sqrt(N)
      EXPECT_NEAR(cross(i, j) / N / (p.sigma[i] * p.sigma[j]), 0.0, 4 / std::sqrt(N)) << i << j;
  }
}

TEST(Sensors, SampleAndHold) {
  MeasurementParams p;
  p.sample_every = 4;
  MeasurementChannel c = channel(p, false);
  for (int k = 0; k < 40; ++k) ASSERT_EQ(c.measure(constant6(k)), constant6(4 * (k / 4))) << k;
}

TEST(Sensors, AStepIsSeenExactlyDPeriodsLater) {
  for (int d : {1, 2, 5, 50}) {
    MeasurementParams p;
    p.delay = d;
    MeasurementChannel c = channel(p, false);
    const int step_at = 10;
    for (int k = 0; k < step_at + d + 20; ++k) {
      const Vec6 y = c.measure(constant6(k >= step_at ? 1.0 : 0.0));
      ASSERT_EQ(y, constant6(k >= step_at + d ? 1.0 : 0.0)) << "d " << d << " k " << k;
    }
  }
}

TEST(Sensors, DelayAndSamplePeriodTogether) {
  // y_k = x at the last sample instant at or before k - d; before that, the first sample.
  MeasurementParams p;
  p.sample_every = 3;
  p.delay = 2;
  MeasurementChannel c = channel(p, false);
  for (int k = 0; k < 30; ++k) {
    const int j = std::max(k - p.delay, 0);
    ASSERT_EQ(c.measure(constant6(100 + k)), constant6(100 + 3 * (j / 3))) << k;
  }
}

TEST(Sensors, PerturbedPoseAnglesAreWrapped) {
  MeasurementParams p;
  p.bias[kPsi] = 0.1;
  p.bias[kX] = 0.1;
  MeasurementChannel pose = channel(p, true), velocity = channel(p, false);
  const Vec6 x = (Vec6() << 3.1, 0, 0, 0, 0, 3.1).finished();
  EXPECT_NEAR(pose.measure(x)[kPsi], 3.2 - 2 * kPi, 1e-15);
  EXPECT_NEAR(velocity.measure(x)[kPsi], 3.2, 1e-15);  // a rate is not wrapped
  EXPECT_NEAR(pose.measure(x)[kX], 3.2, 1e-15);        // nor a position
}

TEST(Sensors, StreamsAreSeededAndDistinct) {
  SensorParams p;
  p.pose.sigma = constant6(1.0);
  p.velocity.sigma = constant6(1.0);
  Sensors a(p, 5, 2), b(p, 5, 2), c(p, 5, 3);
  const Vec6 zero = Vec6::Zero();
  const Vec6 pa = a.measure_pose(zero), va = a.measure_velocity(zero);
  EXPECT_EQ(pa, b.measure_pose(zero));
  EXPECT_EQ(va, b.measure_velocity(zero));
  EXPECT_NE(pa.head<3>(), va.head<3>());                    // pose and velocity streams differ
  EXPECT_NE(pa.head<3>(), c.measure_pose(zero).head<3>());  // and so do runs
}

TEST(Sensors, OneDofsNoiseDoesNotDependOnAnothersSigma) {
  MeasurementParams only_x, x_and_psi;
  only_x.sigma[kX] = 1.0;
  x_and_psi.sigma[kX] = 1.0;
  x_and_psi.sigma[kPsi] = 0.1;
  MeasurementChannel a = channel(only_x), b = channel(x_and_psi);
  for (int k = 0; k < 100; ++k) {
    const Vec6 ya = a.measure(Vec6::Zero()), yb = b.measure(Vec6::Zero());
    ASSERT_EQ(ya[kX], yb[kX]) << k;
    ASSERT_EQ(ya[kPsi], 0.0);
    ASSERT_NE(yb[kPsi], 0.0);
  }
}

TEST(Sensors, RefusesBadParameters) {
  MeasurementParams p;
  p.sigma[0] = -1;
  EXPECT_THROW(channel(p), std::invalid_argument);
  p.sigma[0] = 0;
  p.sample_every = 0;
  EXPECT_THROW(channel(p), std::invalid_argument);
  p.sample_every = 1;
  p.delay = -1;
  EXPECT_THROW(channel(p), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
