// The error-state Kalman filter: its Jacobians against finite differences, the chi-square
// gate, consistency (mean NEES within [d/2, 2d]) over a simulated trajectory, convergence from
// a stated initial error, outlier rejection (a 50 m USBL fix moves nothing), the biases
// estimated, and delayed fixes replayed to the same result as fixes on time.

#include "uuvtrack/sensing/eskf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <type_traits>
#include <vector>

#include "uuvtrack/sensing/attitude_math.h"
#include "uuvtrack/sensing/navigation_sensors.h"
#include "support/navigation_sensor_set.h"

namespace uuvtrack {
namespace {

using Kind = AidingMeasurement::Kind;

/// A vehicle moving in 6 DOF: its body velocity is given in closed form; its pose is
/// integrated with RK4 at 1 kHz.
class Trajectory {
 public:
  explicit Trajectory(const Vec6& eta0) { eta_ = eta0; }
  static Vec6 nu_at(double t) {
    Vec6 nu;
    nu << 1 + 0.2 * std::sin(0.1 * t), 0.1 * std::cos(0.2 * t), 0.05 * std::sin(0.3 * t),
        0.05 * std::sin(0.5 * t), 0.03 * std::cos(0.4 * t), 0.1 * std::sin(0.05 * t);
    return nu;
  }
  static Vec6 nu_dot_at(double t) {
    Vec6 d;
    d << 0.02 * std::cos(0.1 * t), -0.02 * std::sin(0.2 * t), 0.015 * std::cos(0.3 * t),
        0.025 * std::cos(0.5 * t), -0.012 * std::sin(0.4 * t), 0.005 * std::cos(0.05 * t);
    return d;
  }
  static Vec6 eta_dot(const Vec6& eta, const Vec6& nu) {
    const double phi = eta[kPhi], theta = eta[kTheta];
    Mat3 T;
    T << 1, std::sin(phi) * std::tan(theta), std::cos(phi) * std::tan(theta), 0, std::cos(phi),
        -std::sin(phi), 0, std::sin(phi) / std::cos(theta), std::cos(phi) / std::cos(theta);
    Vec6 out;
    out << rotation_zyx(eta[kPhi], eta[kTheta], eta[kPsi]) * nu.head<3>(), T * nu.tail<3>();
    return out;
  }
  /// Advances to t + dt in 1 ms steps.
  void advance(double dt) {
    const int n = static_cast<int>(std::lround(dt / 1e-3));
    for (int i = 0; i < n; ++i) {
      const double h = 1e-3, t = t_;
      const Vec6 k1 = eta_dot(eta_, nu_at(t));
      const Vec6 k2 = eta_dot(eta_ + 0.5 * h * k1, nu_at(t + 0.5 * h));
      const Vec6 k3 = eta_dot(eta_ + 0.5 * h * k2, nu_at(t + 0.5 * h));
      const Vec6 k4 = eta_dot(eta_ + h * k3, nu_at(t + h));
      eta_ += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t_ = (static_cast<double>(std::lround(t_ * 1e3)) + 1) * 1e-3;
    }
  }
  NavigationTruth truth() const {
    NavigationTruth tr;
    tr.eta = eta_;
    tr.nu = nu_at(t_);
    tr.nu_dot = nu_dot_at(t_);
    return tr;
  }
  double t() const { return t_; }

 private:
  Vec6 eta_;
  double t_ = 0;
};

/// The helix-nav sensor set with constant IMU biases and a noisier USBL.
NavigationSensorParams realistic_sensors() {
  NavigationSensorParams s = helix_nav_sensor_set();
  s.imu.accel_bias.constant = Vec3(0.05, -0.04, 0.03);
  s.imu.gyro_bias.constant = Vec3(0.002, -0.001, 0.003);
  s.usbl.noise = 0.2;
  s.usbl.noise_per_metre = 0.005;
  return s;
}

NominalState true_state(const NavigationTruth& tr, const NavigationSensors& s) {
  NominalState x;
  const Mat3 R = rotation_zyx(tr.eta[kPhi], tr.eta[kTheta], tr.eta[kPsi]);
  x.p = tr.eta.head<3>();
  x.v = R * tr.nu.head<3>();
  x.q = Eigen::Quaterniond(R);
  x.b_a = s.accel_bias();
  x.b_g = s.gyro_bias();
  return x;
}

template <class Filter>
typename Filter::Vec error_of(const Filter& f, const NavigationTruth& tr,
                              const NavigationSensors& s) {
  const Mat3 R = rotation_zyx(tr.eta[kPhi], tr.eta[kTheta], tr.eta[kPsi]);
  return f.error_to(tr.eta.head<3>(), R * tr.nu.head<3>(), R, s.accel_bias(), s.gyro_bias(),
                    s.aiding_biases());
}

using Vec20 = AidingBiasEskf::Vec;

struct RunSummary {
  double mean_nees9 = 0, mean_nees15 = 0;
  double mean_nees_estimated = 0;  ///< over the filter's estimated states
  int estimated_dimension = 0;
  Vec15 final_error = Vec15::Zero();
  Vec15 final_sigma = Vec15::Zero();
  /// The aiding biases' final errors and sigmas (AidingBiasEskf; zero for Eskf).
  Eigen::Matrix<double, 5, 1> final_aiding_error = Eigen::Matrix<double, 5, 1>::Zero();
  Eigen::Matrix<double, 5, 1> final_aiding_sigma = Eigen::Matrix<double, 5, 1>::Zero();
  long usbl_rejected = 0, usbl_received = 0;
};

/// Runs sensors and filter over `horizon_s`; the filter starts at the truth plus
/// `initial_error`. `inject` may alter each arriving measurement.
template <class Filter = Eskf>
RunSummary run(const NavigationSensorParams& sp, std::uint64_t seed, double horizon_s,
               const Vec15& initial_error, const EskfParams& ep_in,
               const std::function<void(AidingMeasurement&)>& inject = {}) {
  Vec6 eta0;
  eta0 << 20, -10, 5, 0.05, -0.03, 0.4;
  Trajectory traj(eta0);
  NavigationSensors sensors(sp, seed, 0);
  EskfParams ep = ep_in;
  NominalState x0 = true_state(traj.truth(), sensors).plus(initial_error);
  x0.b_a.setZero();  // the biases unknown at the start
  x0.b_g.setZero();
  Filter filter(ep, x0);
  std::vector<AidingMeasurement> out;
  out.reserve(8);
  RunSummary r;
  r.estimated_dimension = filter.estimated_dimension();
  long counted = 0;
  const double period = 0.01;
  const long steps = std::lround(horizon_s / period);
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * period;
    const NavigationTruth tr = traj.truth();
    if (std::optional<ImuSample> imu = sensors.sample_imu(t, tr)) filter.propagate_to(*imu);
    sensors.sample_aiding(t, tr, out);
    for (AidingMeasurement& m : out) {
      if (inject) inject(m);
      filter.correct(m);
    }
    if (t >= 30.0) {
      const typename Filter::Vec e = error_of(filter, tr, sensors);
      r.mean_nees9 += filter.nees(e, 9);
      r.mean_nees15 += filter.nees(e, 15);
      r.mean_nees_estimated += filter.nees_estimated(e);
      ++counted;
    }
    if (k == steps) {
      const typename Filter::Vec e = error_of(filter, tr, sensors);
      const typename Filter::Vec sigma = filter.covariance().diagonal().cwiseSqrt();
      r.final_error = e.template head<15>();
      r.final_sigma = sigma.template head<15>();
      if constexpr (std::is_same_v<Filter, AidingBiasEskf>) {
        r.final_aiding_error = e.template tail<5>();
        r.final_aiding_sigma = sigma.template tail<5>();
      }
    }
    traj.advance(period);
  }
  r.mean_nees9 /= static_cast<double>(counted);
  r.mean_nees15 /= static_cast<double>(counted);
  r.mean_nees_estimated /= static_cast<double>(counted);
  r.usbl_rejected = filter.statistics(Kind::Usbl).rejected;
  r.usbl_received = filter.statistics(Kind::Usbl).received;
  return r;
}

NominalState some_state() {
  NominalState x;
  x.p = Vec3(3, -2, 10);
  x.v = Vec3(1.2, -0.4, 0.3);
  x.q = Eigen::Quaterniond(rotation_zyx(0.2, -0.3, 2.5));
  x.b_a = Vec3(0.01, -0.02, 0.03);
  x.b_g = Vec3(0.001, 0.002, -0.003);
  return x;
}

/// b - a in the error coordinates (b = a.plus(result) to first order).
Vec15 difference(const NominalState& b, const NominalState& a) {
  Vec15 d;
  d << b.p - a.p, b.v - a.v, rotation_vector_of(a.q.conjugate() * b.q), b.b_a - a.b_a,
      b.b_g - a.b_g;
  return d;
}

TEST(Eskf, MeasurementJacobiansMatchFiniteDifferences) {
  const Eskf f(EskfParams{}, some_state());
  const NominalState x = some_state();
  for (Kind kind : {Kind::Dvl, Kind::Depth, Kind::Compass, Kind::Usbl}) {
    const MeasurementJacobian H = f.jacobian(x, kind);
    for (int i = 0; i < kErrorStates; ++i) {
      const double eps = 1e-6;
      const Vec15 e = Vec15::Unit(i) * eps;
      const MeasurementVector fd =
          (f.predict(x.plus(e), kind) - f.predict(x.plus(-e), kind)) / (2 * eps);
      for (int r = 0; r < H.rows(); ++r)
        EXPECT_NEAR(H(r, i), fd[r], 1e-7) << "kind " << static_cast<int>(kind) << " row " << r
                                          << " column " << i;
    }
  }
}

TEST(Eskf, TheAidingBiasColumnsOfTheJacobiansMatchFiniteDifferences) {
  EskfParams p;
  p.estimate_dvl_bias = p.estimate_depth_bias = p.estimate_compass_bias = true;
  const AidingBiasEskf f(p, some_state());
  NominalState x = some_state();
  x.aiding.dvl = Vec3(0.02, -0.01, 0.03);
  x.aiding.depth = 0.04;
  x.aiding.compass = -0.01;
  for (Kind kind : {Kind::Dvl, Kind::Depth, Kind::Compass, Kind::Usbl}) {
    const AidingBiasEskf::Jacobian H = f.jacobian(x, kind);
    for (int i = 0; i < kAidingBiasErrorStates; ++i) {
      const double eps = 1e-6;
      const Vec20 e = Vec20::Unit(i) * eps;
      const MeasurementVector fd = (f.predict(x.plus(e), kind) - f.predict(x.plus(-e), kind)) / (2 * eps);
      for (int r = 0; r < H.rows(); ++r)
        EXPECT_NEAR(H(r, i), fd[r], 1e-6) << static_cast<int>(kind) << " " << r << " " << i;
    }
  }
}

TEST(Eskf, TheTransitionMatchesFiniteDifferencesOfThePropagation) {
  const Eskf f(EskfParams{}, some_state());
  const NominalState x = some_state();
  ImuSample imu;
  imu.specific_force = Vec3(0.3, -0.2, -9.7);
  imu.angular_rate = Vec3(0.1, -0.05, 0.2);
  const double dt = 0.01;
  const Mat15 Phi =
      f.transition(x, imu.specific_force - x.b_a, imu.angular_rate - x.b_g, dt);
  const NominalState base = f.propagate_nominal(x, imu, dt);
  for (int i = 0; i < kErrorStates; ++i) {
    const double eps = 1e-6;
    const Vec15 plus = difference(f.propagate_nominal(x.plus(Vec15::Unit(i) * eps), imu, dt), base);
    const Vec15 minus =
        difference(f.propagate_nominal(x.plus(-Vec15::Unit(i) * eps), imu, dt), base);
    const Vec15 fd = (plus - minus) / (2 * eps);
    // Phi is the transition to second order in dt: it agrees to O(dt^3) (about 1e-5 here).
    for (int r = 0; r < kErrorStates; ++r)
      EXPECT_NEAR(Phi(r, i), fd[r], 2e-5) << "row " << r << " column " << i;
  }
}

TEST(Eskf, ChiSquareQuantilesAreTheTablesOnes) {
  EXPECT_NEAR(chi_square_quantile(0.95, 1), 3.8415, 1e-3);
  EXPECT_NEAR(chi_square_quantile(0.95, 2), 5.9915, 1e-3);
  EXPECT_NEAR(chi_square_quantile(0.95, 3), 7.8147, 1e-3);
  EXPECT_NEAR(chi_square_quantile(0.999, 1), 10.828, 1e-3);
  EXPECT_NEAR(chi_square_quantile(0.999, 3), 16.266, 1e-3);
  EXPECT_TRUE(std::isinf(chi_square_quantile(1.0, 3)));
}

TEST(Eskf, IsConsistentOverASimulatedTrajectory) {
  // Mean NEES over 30..300 s, and over three seeds: within [d/2, 2d] for the 9 navigation
  // states (position, velocity, attitude) and for all 15.
  const NavigationSensorParams sp = realistic_sensors();
  const EskfParams ep = eskf_params_matching(sp);
  double mean9 = 0, mean15 = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const RunSummary r = run(sp, seed, 300, Vec15::Zero(), ep);
    EXPECT_GT(r.mean_nees9, 0.5 * 9) << seed;
    EXPECT_LT(r.mean_nees9, 2.0 * 9) << seed;
    mean9 += r.mean_nees9 / 3;
    mean15 += r.mean_nees15 / 3;
  }
  EXPECT_GT(mean9, 4.5);
  EXPECT_LT(mean9, 18.0);
  EXPECT_GT(mean15, 7.5);
  EXPECT_LT(mean15, 30.0);
  std::printf("mean NEES over three seeds: %.2f (d = 9), %.2f (d = 15)\n", mean9, mean15);
}

TEST(Eskf, ABiasedDvlDepthAndCompassAreTrustedLess) {
  // The aiding biases are not states: eskf_params_matching adds their constant part to the
  // noise the filter assumes. With a DVL biased 3 cm/s (three times its noise), depth 5 cm and
  // the compass 0.02 rad, that makes the filter less overconfident than one that assumes the
  // bare noise, but not consistent (docs/navigation.md: a constant error is not white noise).
  NavigationSensorParams sp = realistic_sensors();
  sp.dvl.bias.constant = Vec3(0.03, -0.02, 0.01);
  sp.depth.bias.constant.x() = 0.05;
  sp.compass.bias.constant.x() = 0.02;
  const EskfParams widened = eskf_params_matching(sp);
  EXPECT_NEAR(widened.dvl_noise, std::hypot(0.01, 0.03), 1e-15);
  EXPECT_NEAR(widened.depth_noise, std::hypot(0.02, 0.05), 1e-15);
  EXPECT_NEAR(widened.compass_noise, std::hypot(0.01, 0.02), 1e-15);
  const EskfParams bare = eskf_params_matching(realistic_sensors());
  const RunSummary w = run(sp, 1, 300, Vec15::Zero(), widened);
  const RunSummary n = run(sp, 1, 300, Vec15::Zero(), bare);
  std::printf("biased aiding sensors: mean NEES (d = 9) %.1f widened, %.1f with the bare noise\n",
              w.mean_nees9, n.mean_nees9);
  EXPECT_LT(w.mean_nees9, 0.5 * n.mean_nees9);
}

/// The biased aiding sensors of the next tests: a DVL biased (3, -2, 1) cm/s, depth 5 cm, the
/// compass 0.02 rad (each about three times its noise), constant.
NavigationSensorParams biased_aiding_sensors() {
  NavigationSensorParams sp = realistic_sensors();
  sp.dvl.bias.constant = Vec3(0.03, -0.02, 0.01);
  sp.depth.bias.constant.x() = 0.05;
  sp.compass.bias.constant.x() = 0.02;
  return sp;
}

TEST(Eskf, WithTheAidingBiasesAsStatesABiasedDvlDepthAndCompassAreConsistent) {
  // The same biased sensors as above, now with the DVL, depth and compass biases as states
  // (AidingBiasEskf, 20 error states): the mean NEES of the 9 navigation states over 30..300 s
  // is within [d/2, 2d] (and that of all 20) for each of two seeds, and each estimated bias
  // ends within 3 sigma of the truth and within a stated tolerance after 300 s: DVL 5 mm/s (of
  // 1-3 cm/s), depth 3 cm (of 5 cm: only the USBL's down component tells it from the depth, its
  // sigma is 1.9 cm after 300 fixes), compass 6 mrad (of 20 mrad; sigma 2.2 mrad). The 15-state
  // filter (main's, the biases only widening the noise) gives 214 on seed 1.
  const NavigationSensorParams sp = biased_aiding_sensors();
  const EskfParams ep = eskf_params_matching(sp, AidingBiasChoice{true, true, true});
  EXPECT_TRUE(ep.estimate_dvl_bias && ep.estimate_depth_bias && ep.estimate_compass_bias);
  EXPECT_EQ(ep.dvl_noise, 0.01);  // the bare noise: the bias is a state, not noise
  const double tolerance[5] = {0.005, 0.005, 0.005, 0.03, 0.006};
  for (std::uint64_t seed : {1u, 2u}) {
    const RunSummary r = run<AidingBiasEskf>(sp, seed, 300, Vec15::Zero(), ep);
    std::printf("seed %d: mean NEES %.2f (d = 9), %.2f (d = %d); final aiding bias errors "
                "%.4f %.4f %.4f m/s, %.4f m, %.4f rad (sigma %.4f %.4f %.4f, %.4f, %.4f)\n",
                static_cast<int>(seed), r.mean_nees9, r.mean_nees_estimated,
                r.estimated_dimension, r.final_aiding_error[0], r.final_aiding_error[1],
                r.final_aiding_error[2], r.final_aiding_error[3], r.final_aiding_error[4],
                r.final_aiding_sigma[0], r.final_aiding_sigma[1], r.final_aiding_sigma[2],
                r.final_aiding_sigma[3], r.final_aiding_sigma[4]);
    EXPECT_EQ(r.estimated_dimension, 20);
    EXPECT_GT(r.mean_nees9, 0.5 * 9) << seed;
    EXPECT_LT(r.mean_nees9, 2.0 * 9) << seed;
    EXPECT_GT(r.mean_nees_estimated, 0.5 * 20) << seed;
    EXPECT_LT(r.mean_nees_estimated, 2.0 * 20) << seed;
    for (int i = 0; i < 5; ++i) {
      EXPECT_LT(std::abs(r.final_aiding_error[i]), tolerance[i]) << seed << " " << i;
      EXPECT_LT(std::abs(r.final_aiding_error[i]), 3 * r.final_aiding_sigma[i]) << seed << " " << i;
    }
  }
  // The 15-state filter on the same sensors: far outside [d/2, 2d].
  const RunSummary widened = run(sp, 1, 300, Vec15::Zero(), eskf_params_matching(sp));
  EXPECT_GT(widened.mean_nees9, 2.0 * 9);
}

TEST(Eskf, AnAidingBiasNotChosenStaysZeroAndChangesNothing) {
  // AidingBiasEskf choosing no bias gives Eskf's estimate to the last bit, and the 15-state
  // filter refuses parameters that ask for an aiding bias.
  const NavigationSensorParams sp = realistic_sensors();
  const EskfParams ep = eskf_params_matching(sp);
  const RunSummary a = run<Eskf>(sp, 9, 40, Vec15::Zero(), ep);
  const RunSummary b = run<AidingBiasEskf>(sp, 9, 40, Vec15::Zero(), ep);
  EXPECT_EQ(b.estimated_dimension, 15);
  for (int i = 0; i < 15; ++i) EXPECT_NEAR(a.final_error[i], b.final_error[i], 1e-12) << i;
  EXPECT_EQ(b.final_aiding_sigma.norm(), 0.0);
  EskfParams chosen = ep;
  chosen.estimate_depth_bias = true;
  EXPECT_THROW(Eskf(chosen, NominalState{}), std::invalid_argument);
}

TEST(Eskf, ConvergesFromAStatedInitialError) {
  // Started 3 m, 0.5 m/s and 10 deg of heading off (and the biases unknown): after 120 s the
  // position is within 0.3 m, the heading within 0.5 deg, each inside 3 sigma.
  const NavigationSensorParams sp = realistic_sensors();
  EskfParams ep = eskf_params_matching(sp);
  ep.initial_position_sigma = 3;
  ep.initial_velocity_sigma = 0.5;
  ep.initial_attitude_sigma = 0.2;
  Vec15 e0 = Vec15::Zero();
  e0.segment<3>(kDp) = Vec3(3, -3, 1);
  e0.segment<3>(kDv) = Vec3(0.5, 0.3, -0.2);
  e0[kDtheta + 2] = 10 * kPi / 180;
  const RunSummary r = run(sp, 4, 120, e0, ep);
  EXPECT_LT(r.final_error.segment<3>(kDp).norm(), 0.3);
  EXPECT_LT(std::abs(r.final_error[kDtheta + 2]), 0.5 * kPi / 180);
  for (int i = 0; i < 9; ++i) EXPECT_LT(std::abs(r.final_error[i]), 3 * r.final_sigma[i]) << i;
}

TEST(Eskf, EstimatesTheImuBiases) {
  // The true biases: accelerometer (0.05, -0.04, 0.03) m/s^2, gyro (2, -1, 3) mrad/s, walking.
  const NavigationSensorParams sp = realistic_sensors();
  const RunSummary r = run(sp, 5, 300, Vec15::Zero(), eskf_params_matching(sp));
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(r.final_error[kDba + i]), 0.01) << i;
    EXPECT_LT(std::abs(r.final_error[kDbg + i]), 2e-4) << i;
  }
}

TEST(Eskf, AFiftyMetreUsblOutlierMovesTheEstimateByLessThanATenthOfAMetre) {
  const NavigationSensorParams sp = realistic_sensors();
  Vec6 eta0;
  eta0 << 20, -10, 5, 0.05, -0.03, 0.4;
  Trajectory traj(eta0);
  NavigationSensors sensors(sp, 6, 0);
  Eskf filter(eskf_params_matching(sp), true_state(traj.truth(), sensors));
  std::vector<AidingMeasurement> out;
  out.reserve(8);
  int outliers = 0;
  for (long k = 0; k <= 12000; ++k) {  // 120 s
    const double t = static_cast<double>(k) * 0.01;
    const NavigationTruth tr = traj.truth();
    if (std::optional<ImuSample> imu = sensors.sample_imu(t, tr)) filter.propagate_to(*imu);
    sensors.sample_aiding(t, tr, out);
    for (AidingMeasurement& m : out) {
      if (m.kind == Kind::Usbl && t > 60 && k % 1000 < 100) {  // every 10 s, one fix
        m.value += Vec3(30, -40, 0);                            // 50 m off
        const Vec3 before = filter.state().p;
        const MeasurementOutcome o = filter.correct(m);
        EXPECT_LT((filter.state().p - before).norm(), 0.1) << t;
        // The outcome the run's measurements.csv logs: rejected, its NIS beyond the gate.
        EXPECT_EQ(o.decision, MeasurementOutcome::Decision::Rejected) << t;
        EXPECT_GT(o.nis, chi_square_quantile(0.999, 3)) << t;
        EXPECT_NEAR(o.innovation.norm(), 50, 2) << t;
        ++outliers;
      } else {
        filter.correct(m);
      }
    }
    traj.advance(0.01);
  }
  EXPECT_EQ(outliers, 6);
  EXPECT_EQ(filter.statistics(Kind::Usbl).rejected, 6);
}

TEST(Eskf, TheGateIsWhatRejectsTheOutliers) {
  // One fix 50 m off at t = 100 s: gated, the run ends within 1 cm of the clean run (which
  // has that fix's true value, the gated one none); with the gate open (probability 1) the
  // outlier pulls the estimate off.
  const NavigationSensorParams sp = realistic_sensors();
  const EskfParams gate = eskf_params_matching(sp);
  EskfParams open = gate;
  open.gate_probability = 1;
  const auto outlier = [](AidingMeasurement& m) {
    if (m.kind == Kind::Usbl && std::lround(m.t_valid) == 100) m.value += Vec3(30, -40, 0);
  };
  const RunSummary gated_clean = run(sp, 6, 101, Vec15::Zero(), gate);
  const RunSummary gated = run(sp, 6, 101, Vec15::Zero(), gate, outlier);
  const RunSummary open_clean = run(sp, 6, 101, Vec15::Zero(), open);
  const RunSummary ungated = run(sp, 6, 101, Vec15::Zero(), open, outlier);
  EXPECT_EQ(gated.usbl_rejected, gated_clean.usbl_rejected + 1);
  EXPECT_EQ(ungated.usbl_rejected, 0);
  EXPECT_LT((gated.final_error - gated_clean.final_error).segment<3>(kDp).norm(), 0.01);
  EXPECT_GT((ungated.final_error - open_clean.final_error).segment<3>(kDp).norm(), 0.2);
}

TEST(Eskf, DelayedFixesReplayedGiveTheFilterOfFixesOnTime) {
  // Buffer and replay: fixes 0.5 s late end in the estimate that the same fixes on time give
  // (the other sensors' measurements unchanged).
  NavigationSensorParams late = realistic_sensors();
  NavigationSensorParams on_time = late;
  on_time.usbl.delay_s = 0;
  const EskfParams ep = eskf_params_matching(late);
  const RunSummary a = run(late, 8, 60.5, Vec15::Zero(), ep);
  const RunSummary b = run(on_time, 8, 60.5, Vec15::Zero(), ep);
  for (int i = 0; i < kErrorStates; ++i) EXPECT_NEAR(a.final_error[i], b.final_error[i], 1e-9) << i;
  EXPECT_EQ(a.usbl_received, b.usbl_received);
}

TEST(Eskf, BadParametersAreRefusedWithTheirName) {
  EskfParams p;
  p.dvl_noise = -1;
  try {
    Eskf f(p, NominalState{});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dvl_noise"), std::string::npos);
  }
  p = {};
  p.gate_probability = 0;
  EXPECT_THROW(Eskf(p, NominalState{}), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
