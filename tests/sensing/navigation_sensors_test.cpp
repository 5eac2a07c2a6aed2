// The navigation sensors: the IMU's specific force from the true motion, noise and bias
// statistics (the random walk's variance grows as walk^2 t), rates and delays, bottom-lock
// losses, USBL range-dependent noise and outliers, independent streams, bad parameters.

#include "uuvtrack/sensing/navigation_sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "uuvtrack/sensing/attitude_math.h"

namespace uuvtrack {
namespace {

NavigationTruth at_rest(double phi, double theta, double psi) {
  NavigationTruth truth;
  truth.eta << 1, 2, 3, phi, theta, psi;
  return truth;
}

struct Moments {
  Vec3 mean = Vec3::Zero(), var = Vec3::Zero();
};

Moments moments(const std::vector<Vec3>& xs) {
  Moments m;
  for (const Vec3& x : xs) m.mean += x;
  m.mean /= static_cast<double>(xs.size());
  for (const Vec3& x : xs) m.var += (x - m.mean).cwiseAbs2();
  m.var /= static_cast<double>(xs.size() - 1);
  return m;
}

TEST(NavigationSensors, AtRestTheSpecificForceIsMinusGravityInTheBody) {
  NavigationSensorParams p;
  p.imu.gravity = 9.81;
  NavigationSensors s(p, 1, 0);
  const NavigationTruth truth = at_rest(0.3, -0.2, 1.1);
  const std::optional<ImuSample> imu = s.sample_imu(0.0, truth);
  ASSERT_TRUE(imu);
  const Mat3 R = rotation_zyx(0.3, -0.2, 1.1);
  const Vec3 expected = -(R.transpose() * Vec3(0, 0, 9.81));
  EXPECT_LT((imu->specific_force - expected).norm(), 1e-12);
  EXPECT_LT(imu->angular_rate.norm(), 1e-15);
  // Level: f = [0, 0, -g], the accelerometer's reading of a vehicle held still.
  const Vec3 level = NavigationSensors::true_specific_force(at_rest(0, 0, 2.0), Vec3::Zero(), 9.81);
  EXPECT_NEAR(level.z(), -9.81, 1e-12);
  EXPECT_NEAR(level.head<2>().norm(), 0.0, 1e-12);
}

TEST(NavigationSensors, MotionAndLeverArmEnterTheSpecificForce) {
  // Turning at r = 0.5 rad/s with surge u = 2 m/s, level: the centripetal w x v = [0, 1, 0];
  // an IMU 0.2 m ahead adds w x (w x r) = [-0.05, 0, 0].
  NavigationTruth truth = at_rest(0, 0, 0);
  truth.nu << 2, 0, 0, 0, 0, 0.5;
  truth.nu_dot << 0.1, 0, 0, 0, 0, 0;
  const Vec3 f = NavigationSensors::true_specific_force(truth, Vec3(0.2, 0, 0), 9.81);
  EXPECT_NEAR(f.x(), 0.1 - 0.05, 1e-12);
  EXPECT_NEAR(f.y(), 1.0, 1e-12);
  EXPECT_NEAR(f.z(), -9.81, 1e-12);
}

TEST(NavigationSensors, ImuNoiseHasItsSigmaAndTheConstantBiasItsMean) {
  NavigationSensorParams p;
  p.imu.rate_hz = 100;
  p.imu.accel_noise = 0.02;
  p.imu.gyro_noise = 0.003;
  p.imu.accel_bias.constant = Vec3(0.05, -0.03, 0.01);
  p.imu.gyro_bias.constant = Vec3(0.001, 0.002, -0.004);
  NavigationSensors s(p, 7, 3);
  const NavigationTruth truth = at_rest(0, 0, 0);
  std::vector<Vec3> f, w;
  for (int k = 0; k < 40000; ++k) {
    const std::optional<ImuSample> imu = s.sample_imu(k * 0.01, truth);
    ASSERT_TRUE(imu) << k;
    f.push_back(imu->specific_force - Vec3(0, 0, -9.81));
    w.push_back(imu->angular_rate);
  }
  const Moments mf = moments(f), mw = moments(w);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mf.mean[i], p.imu.accel_bias.constant[i], 4 * 0.02 / 200) << i;
    EXPECT_NEAR(std::sqrt(mf.var[i]), 0.02, 0.02 * 0.02) << i;
    EXPECT_NEAR(mw.mean[i], p.imu.gyro_bias.constant[i], 4 * 0.003 / 200) << i;
    EXPECT_NEAR(std::sqrt(mw.var[i]), 0.003, 0.003 * 0.02) << i;
  }
}

TEST(NavigationSensors, TheBiasRandomWalksVarianceGrowsAsWalkSquaredTimesTime) {
  // Over 600 runs the gyro bias at t has variance walk^2 t: at 25 s and at 100 s.
  NavigationSensorParams p;
  p.imu.rate_hz = 20;
  p.imu.gyro_bias.random_walk = 1e-3;  // rad/s/sqrt(s)
  const int runs = 600;
  std::vector<Vec3> at25, at100;
  for (int run = 0; run < runs; ++run) {
    NavigationSensors s(p, 11, static_cast<std::uint64_t>(run));
    for (int k = 0; k <= 2000; ++k) {
      s.sample_imu(k * 0.05, at_rest(0, 0, 0));
      if (k == 500) at25.push_back(s.gyro_bias());
      if (k == 2000) at100.push_back(s.gyro_bias());
    }
  }
  const Moments m25 = moments(at25), m100 = moments(at100);
  // The sample variance of 600 normals is within about 3 sqrt(2/600) = 17 % of the truth.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m25.var[i] / (1e-6 * 25), 1.0, 0.2) << i;
    EXPECT_NEAR(m100.var[i] / (1e-6 * 100), 1.0, 0.2) << i;
    EXPECT_NEAR(m100.mean[i], 0.0, 4 * std::sqrt(1e-4 / runs)) << i;
  }
}

TEST(NavigationSensors, UsblFixesComeAtTheirRateAndArriveTheirLatencyLate) {
  NavigationSensorParams p;
  p.usbl.enabled = true;
  p.usbl.rate_hz = 0.5;
  p.usbl.delay_s = 0.3;
  NavigationSensors s(p, 1, 0);
  std::vector<AidingMeasurement> out;
  out.reserve(8);
  std::vector<AidingMeasurement> fixes;
  for (int k = 0; k <= 1000; ++k) {  // 10 s at 100 Hz
    NavigationTruth truth = at_rest(0, 0, 0);
    truth.eta[kX] = 0.1 * k;  // moving, so that each fix shows when it was taken
    s.sample_aiding(k * 0.01, truth, out);
    for (const AidingMeasurement& m : out) {
      EXPECT_NEAR(m.t_arrival, k * 0.01, 1e-9);
      fixes.push_back(m);
    }
  }
  ASSERT_EQ(fixes.size(), 5u);  // taken at 0, 2, 4, 6, 8 s; the one of 10 s not yet arrived
  for (size_t i = 0; i < fixes.size(); ++i) {
    EXPECT_NEAR(fixes[i].t_valid, 2.0 * static_cast<double>(i), 1e-9);
    EXPECT_NEAR(fixes[i].t_arrival - fixes[i].t_valid, 0.3, 1e-9);
    EXPECT_NEAR(fixes[i].value.x(), 10.0 * fixes[i].t_valid, 1e-9);  // zero noise: the truth
  }
}

TEST(NavigationSensors, UsblNoiseGrowsWithRangeAndOutliersComeAtTheirRate) {
  NavigationSensorParams p;
  p.usbl.enabled = true;
  p.usbl.rate_hz = 1;
  p.usbl.noise = 0.1;
  p.usbl.noise_per_metre = 0.01;
  p.usbl.outlier_probability = 0.05;
  p.usbl.outlier_size = 50;
  NavigationSensors s(p, 5, 0);
  std::vector<AidingMeasurement> out;
  out.reserve(8);
  std::vector<Vec3> errors;
  int outliers = 0;
  NavigationTruth truth = at_rest(0, 0, 0);
  truth.eta.head<3>() = Vec3(60, 80, 0);  // 100 m from the transceiver at the origin
  for (int k = 0; k < 20000; ++k) {
    s.sample_aiding(k * 1.0, truth, out);
    for (const AidingMeasurement& m : out) {
      const Vec3 e = m.value - truth.eta.head<3>();
      if (m.outlier) {
        ++outliers;
        EXPECT_GT(e.norm(), 40.0);
      } else {
        errors.push_back(e);
      }
    }
  }
  EXPECT_NEAR(outliers / 20000.0, 0.05, 0.006);
  EXPECT_EQ(s.usbl_outliers(), outliers);
  const Moments m = moments(errors);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::sqrt(m.var[i]), 1.1, 1.1 * 0.03) << i;
}

TEST(NavigationSensors, TheDvlLosesBottomLockAtItsRateAndAboveItsAltitude) {
  NavigationSensorParams p;
  p.dvl.enabled = true;
  p.dvl.rate_hz = 5;
  p.dvl.dropout_rate = 0.1;       // per s
  p.dvl.dropout_duration_s = 2;  // s
  NavigationSensors s(p, 9, 0);
  std::vector<AidingMeasurement> out;
  out.reserve(8);
  long samples = 0, received = 0;
  for (int k = 0; k < 5 * 20000; ++k) {
    s.sample_aiding(k * 0.2, at_rest(0, 0, 0), out);
    ++samples;
    received += static_cast<long>(out.size());
  }
  // Lock is lost for 2 s after each loss, losses coming at 0.1 per s of lock: the share of
  // time without lock is 0.2 / 1.2.
  const double lost = 1.0 - static_cast<double>(received) / static_cast<double>(samples);
  EXPECT_NEAR(lost, 0.2 / 1.2, 0.02);

  NavigationSensorParams high;
  high.dvl.enabled = true;
  high.dvl.max_altitude = 30;
  high.dvl.seabed_depth = 50;
  NavigationSensors h(high, 9, 0);
  NavigationTruth truth = at_rest(0, 0, 0);
  truth.eta[kZ] = 10;  // 40 m above the seabed
  h.sample_aiding(0.0, truth, out);
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(h.bottom_lock());
  truth.eta[kZ] = 25;  // 25 m above it
  h.sample_aiding(1.0, truth, out);
  EXPECT_EQ(out.size(), 1u);
}

TEST(NavigationSensors, EachSensorHasItsOwnStream) {
  NavigationSensorParams imu_only;
  imu_only.imu.accel_noise = 0.01;
  NavigationSensorParams all = imu_only;
  all.dvl.enabled = all.depth.enabled = all.compass.enabled = all.usbl.enabled = true;
  all.dvl.noise = all.depth.noise = all.compass.noise = all.usbl.noise = 0.1;
  NavigationSensors a(imu_only, 3, 1), b(all, 3, 1);
  std::vector<AidingMeasurement> out;
  out.reserve(8);
  for (int k = 0; k < 500; ++k) {
    const NavigationTruth truth = at_rest(0, 0, 0);
    b.sample_aiding(k * 0.01, truth, out);
    const std::optional<ImuSample> fa = a.sample_imu(k * 0.01, truth);
    const std::optional<ImuSample> fb = b.sample_imu(k * 0.01, truth);
    ASSERT_EQ(fa->specific_force, fb->specific_force) << k;
  }
}

TEST(NavigationSensors, BadParametersAreRefusedWithTheirName) {
  const auto message = [](NavigationSensorParams p) -> std::string {
    try {
      NavigationSensors s(p, 1, 0);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  NavigationSensorParams p;
  p.imu.rate_hz = 0;
  EXPECT_NE(message(p).find("imu rate"), std::string::npos);
  p = {};
  p.usbl.outlier_probability = 1.5;
  EXPECT_NE(message(p).find("usbl outlier probability"), std::string::npos);
  p = {};
  p.dvl.bias.random_walk = -1;
  EXPECT_NE(message(p).find("dvl bias random walk"), std::string::npos);
  p = {};
  p.depth.delay_s = std::nan("");
  EXPECT_NE(message(p).find("depth delay"), std::string::npos);
}

}  // namespace
}  // namespace uuvtrack
