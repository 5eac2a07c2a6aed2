#pragma once
/// The navigation sensors of a real vehicle: an IMU, a DVL, a depth sensor, a compass and USBL
/// position fixes, each with its rate, delay, noise, bias and its own seeded random stream.
/// They feed the error-state Kalman filter (eskf.h); docs/navigation.md describes them.
///
/// Timing. Each sensor is asked once per control instant t (s), in order. It samples the truth
/// when t has reached its next sample time (every 1/rate s from t = 0, on the control instants:
/// its rate must not exceed the control rate) and delivers that sample `delay` s later, at the
/// first control instant at or after t_sample + delay. A measurement carries both times.
///
/// Bias. Every bias is a constant plus a random walk: b(t_j) = b0 + sum of
/// random_walk * sqrt(dt) * n over the sample intervals, n standard normal, so that its
/// variance grows as random_walk^2 t (units of the measurement per sqrt(s)).
///
/// Noise. White and Gaussian per sample (standard deviation in the measurement's units).
///
/// Randomness. One stream per sensor, random_stream(seed, run_index, RandomStream::Imu ...
/// ::Usbl): switching one sensor on or off leaves the others' numbers unchanged. Within a
/// stream, each sample draws its noise first, then its bias steps (then, for the DVL and the
/// USBL, their dropout and outlier draws).

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// Half a microsecond, s: control instants k * T computed in floating point reach a sample time
/// within this, and times on the same control instant compare equal within it.
inline constexpr double kTimeSlack = 5e-7;

/// A constant plus a random walk, per axis.
struct BiasParams {
  Vec3 constant = Vec3::Zero();  ///< b0, the measurement's units
  double random_walk = 0;        ///< the walk's density, units per sqrt(s) (>= 0)
};

struct ImuParams {
  double rate_hz = 100;      ///< sample rate, Hz (100 to 400 for a real one)
  double accel_noise = 0;    ///< specific-force noise per sample, m/s^2
  double gyro_noise = 0;     ///< angular-rate noise per sample, rad/s
  BiasParams accel_bias;     ///< m/s^2; walk in m/s^2/sqrt(s)
  BiasParams gyro_bias;      ///< rad/s; walk in rad/s/sqrt(s)
  Vec3 lever_arm = Vec3::Zero();  ///< the IMU's position from the body origin, body frame, m
  double gravity = 9.81;     ///< g, m/s^2 (NED: g_n = [0, 0, g])
};

struct DvlParams {
  bool enabled = false;
  double rate_hz = 5;             ///< Hz
  double delay_s = 0;             ///< s
  double noise = 0;               ///< per axis, m/s
  BiasParams bias;                ///< m/s
  bool water_relative = false;    ///< measure the velocity through the water, not over ground
  double dropout_rate = 0;        ///< bottom-lock losses per s, at random (Poisson)
  double dropout_duration_s = 1;  ///< how long each loss lasts, s
  double max_altitude = 0;        ///< no bottom lock above this altitude, m (0: no limit)
  double seabed_depth = 0;        ///< the seabed's depth for the altitude, m (with max_altitude)
};

struct DepthParams {
  bool enabled = false;
  double rate_hz = 10;  ///< Hz
  double delay_s = 0;   ///< s
  double noise = 0;     ///< m
  BiasParams bias;      ///< m (x component used)
};

struct CompassParams {
  bool enabled = false;
  double rate_hz = 10;  ///< Hz
  double delay_s = 0;   ///< s
  double noise = 0;     ///< rad
  BiasParams bias;      ///< rad (x component used)
};

struct UsblParams {
  bool enabled = false;
  double rate_hz = 1;                   ///< Hz (0.2 to 1 for a real one)
  double delay_s = 0;                   ///< latency, s
  double noise = 0;                     ///< per axis at zero range, m
  double noise_per_metre = 0;           ///< added per metre of slant range, m/m
  Vec3 transceiver = Vec3::Zero();      ///< the transceiver's NED position, m
  double outlier_probability = 0;       ///< chance that a fix is an outlier, 0..1
  double outlier_size = 0;              ///< an outlier's offset, m, in a random direction
};

/// The aiding sensors' biases: what a measurement reads above the truth.
struct AidingBiases {
  Vec3 dvl = Vec3::Zero();  ///< body, m/s
  double depth = 0;         ///< m
  double compass = 0;       ///< rad
};

struct NavigationSensorParams {
  ImuParams imu;
  DvlParams dvl;
  DepthParams depth;
  CompassParams compass;
  UsblParams usbl;
};

/// The true motion the sensors see at one instant.
struct NavigationTruth {
  Vec6 eta = Vec6::Zero();     ///< NED position and ZYX Euler angles, m, rad
  Vec6 nu = Vec6::Zero();      ///< body velocity over ground, m/s, rad/s
  Vec6 nu_dot = Vec6::Zero();  ///< its time derivative, m/s^2, rad/s^2
  Vec3 water_velocity_body = Vec3::Zero();  ///< body linear velocity through the water, m/s
};

struct ImuSample {
  double t = 0;                 ///< s
  Vec3 specific_force = Vec3::Zero();  ///< f = R^T (a - g_n) at the IMU, body, m/s^2
  Vec3 angular_rate = Vec3::Zero();    ///< body, rad/s
};

/// One aiding measurement: valid at `t_valid`, delivered at `t_arrival` (s).
struct AidingMeasurement {
  enum class Kind { Dvl, Depth, Compass, Usbl };
  Kind kind = Kind::Usbl;
  double t_valid = 0, t_arrival = 0;
  Vec3 value = Vec3::Zero();  ///< DVL m/s (body), USBL m (NED); depth and heading in x
  bool outlier = false;       ///< the sensor made it an outlier (for tests and metrics)
};

/// The aiding sensors' names in the order of AidingMeasurement::Kind (the output's names).
inline constexpr std::array<std::string_view, 4> kAidingSensorNames{"dvl", "depth", "compass",
                                                                    "usbl"};
inline std::string_view aiding_sensor_name(AidingMeasurement::Kind kind) {
  return kAidingSensorNames[static_cast<size_t>(kind)];
}

/// A random walk bias, stepped at each sample.
class RandomWalkBias {
 public:
  explicit RandomWalkBias(const BiasParams& p) : p_(p), value_(p.constant) {}
  /// Steps the walk over dt s with three standard normals from `rng`.
  void step(double dt, std::mt19937_64& rng, std::normal_distribution<double>& normal);
  const Vec3& value() const { return value_; }

 private:
  BiasParams p_;
  Vec3 value_;
};

/// Sample times and the delay queue shared by the aiding sensors.
class SampleClock {
 public:
  SampleClock(double rate_hz, double delay_s);
  /// True when a sample is due at t (and moves to the next sample time).
  bool due(double t);
  /// Queues m, to be delivered at m.t_arrival.
  void push(const AidingMeasurement& m);
  /// The oldest queued measurement whose arrival time has come, if any.
  std::optional<AidingMeasurement> arrived(double t);
  double delay_s() const { return delay_s_; }

 private:
  double period_s_, delay_s_;
  long next_ = 0;  ///< index of the next sample (at next_ * period_s_)
  std::vector<AidingMeasurement> queue_;  ///< capacity fixed at construction
};

/// Every navigation sensor of one run. Throws std::invalid_argument on a bad parameter
/// (non-positive rate, negative noise, delay or walk, a probability outside 0..1).
class NavigationSensors {
 public:
  NavigationSensors(const NavigationSensorParams& params, std::uint64_t seed,
                    std::uint64_t run_index);

  /// The IMU sample of instant t, if one is due.
  std::optional<ImuSample> sample_imu(double t, const NavigationTruth& truth);
  /// Samples the aiding sensors due at t; returns those arriving at t (oldest first) through
  /// `out`, which is cleared first (capacity reserved: it does not allocate).
  void sample_aiding(double t, const NavigationTruth& truth, std::vector<AidingMeasurement>& out);

  const NavigationSensorParams& params() const { return p_; }
  const Vec3& accel_bias() const { return accel_bias_.value(); }  ///< the true one, m/s^2
  const Vec3& gyro_bias() const { return gyro_bias_.value(); }    ///< the true one, rad/s
  /// The aiding sensors' true biases now (as of each one's latest sample).
  AidingBiases aiding_biases() const {
    return {dvl_bias_.value(), depth_bias_.value().x(), compass_bias_.value().x()};
  }
  bool bottom_lock() const { return dvl_locked_; }
  long usbl_fixes() const { return usbl_fixes_; }
  long usbl_outliers() const { return usbl_outliers_; }

  /// The ideal specific force at the IMU: R^T (a - g_n) with a the lever-arm point's NED
  /// acceleration, from the truth (no noise, no bias), m/s^2.
  static Vec3 true_specific_force(const NavigationTruth& truth, const Vec3& lever_arm,
                                  double gravity);

 private:
  void sample_dvl(double t, const NavigationTruth& truth);
  void sample_usbl(double t, const NavigationTruth& truth);
  /// A scalar sensor's sample of `true_value` (depth m, heading rad): its noise drawn first,
  /// then its bias (x component) stepped over the time since `last_t`, which becomes t.
  AidingMeasurement sample_scalar(double t, double true_value, AidingMeasurement::Kind kind,
                                  double noise, double delay_s, std::mt19937_64& rng,
                                  RandomWalkBias& bias, double& last_t);

  NavigationSensorParams p_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::mt19937_64 imu_rng_, dvl_rng_, depth_rng_, compass_rng_, usbl_rng_;
  RandomWalkBias accel_bias_, gyro_bias_, dvl_bias_, depth_bias_, compass_bias_;
  SampleClock imu_clock_, dvl_clock_, depth_clock_, compass_clock_, usbl_clock_;
  double last_imu_t_ = 0, last_dvl_t_ = 0, last_depth_t_ = 0, last_compass_t_ = 0;
  bool dvl_locked_ = true;
  double dvl_lost_until_ = -1;
  long usbl_fixes_ = 0, usbl_outliers_ = 0;
};

}  // namespace uuvtrack
