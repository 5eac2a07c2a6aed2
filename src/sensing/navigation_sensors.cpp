#include "uuvtrack/sensing/navigation_sensors.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "uuvtrack/core/random_streams.h"
#include "uuvtrack/sensing/attitude_math.h"

namespace uuvtrack {

namespace {


void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void check_bias(const BiasParams& b, const std::string& name) {
  require(b.constant.allFinite(), name + " bias must be finite");
  require(std::isfinite(b.random_walk) && b.random_walk >= 0,
          name + " bias random walk must be finite and >= 0");
}

void check_timing(double rate_hz, double delay_s, const std::string& name) {
  require(std::isfinite(rate_hz) && rate_hz > 0, name + " rate must be finite and > 0 Hz");
  require(std::isfinite(delay_s) && delay_s >= 0, name + " delay must be finite and >= 0 s");
}

void check_noise(double sigma, const std::string& name) {
  require(std::isfinite(sigma) && sigma >= 0, name + " noise must be finite and >= 0");
}

Vec3 normals(std::mt19937_64& rng, std::normal_distribution<double>& normal) {
  const double a = normal(rng), b = normal(rng), c = normal(rng);
  return Vec3(a, b, c);
}

const NavigationSensorParams& checked(const NavigationSensorParams& p) {
  check_timing(p.imu.rate_hz, 0.0, "imu");
  check_noise(p.imu.accel_noise, "imu accelerometer");
  check_noise(p.imu.gyro_noise, "imu gyro");
  check_bias(p.imu.accel_bias, "imu accelerometer");
  check_bias(p.imu.gyro_bias, "imu gyro");
  require(p.imu.lever_arm.allFinite(), "imu lever arm must be finite");
  require(std::isfinite(p.imu.gravity) && p.imu.gravity > 0, "gravity must be finite and > 0");
  check_timing(p.dvl.rate_hz, p.dvl.delay_s, "dvl");
  check_noise(p.dvl.noise, "dvl");
  check_bias(p.dvl.bias, "dvl");
  require(std::isfinite(p.dvl.dropout_rate) && p.dvl.dropout_rate >= 0,
          "dvl dropout rate must be finite and >= 0 per s");
  require(std::isfinite(p.dvl.dropout_duration_s) && p.dvl.dropout_duration_s >= 0,
          "dvl dropout duration must be finite and >= 0 s");
  require(std::isfinite(p.dvl.max_altitude) && p.dvl.max_altitude >= 0,
          "dvl max altitude must be finite and >= 0 m");
  require(std::isfinite(p.dvl.seabed_depth), "dvl seabed depth must be finite");
  check_timing(p.depth.rate_hz, p.depth.delay_s, "depth");
  check_noise(p.depth.noise, "depth");
  check_bias(p.depth.bias, "depth");
  check_timing(p.compass.rate_hz, p.compass.delay_s, "compass");
  check_noise(p.compass.noise, "compass");
  check_bias(p.compass.bias, "compass");
  check_timing(p.usbl.rate_hz, p.usbl.delay_s, "usbl");
  check_noise(p.usbl.noise, "usbl");
  check_noise(p.usbl.noise_per_metre, "usbl range-dependent");
  require(p.usbl.transceiver.allFinite(), "usbl transceiver position must be finite");
  require(std::isfinite(p.usbl.outlier_probability) && p.usbl.outlier_probability >= 0 &&
              p.usbl.outlier_probability <= 1,
          "usbl outlier probability must be within 0..1");
  check_noise(p.usbl.outlier_size, "usbl outlier size");
  return p;
}

}  // namespace

void RandomWalkBias::step(double dt, std::mt19937_64& rng,
                          std::normal_distribution<double>& normal) {
  const Vec3 n = normals(rng, normal);
  if (p_.random_walk > 0) value_ += p_.random_walk * std::sqrt(dt) * n;
}

SampleClock::SampleClock(double rate_hz, double delay_s)
    : period_s_(1.0 / rate_hz), delay_s_(delay_s) {
  queue_.reserve(static_cast<size_t>(std::ceil(delay_s * rate_hz)) + 2);
}

bool SampleClock::due(double t) {
  if (t + kTimeSlack < static_cast<double>(next_) * period_s_) return false;
  // The next sample time after t (a slow control rate skips none of its own instants).
  while (static_cast<double>(next_) * period_s_ <= t + kTimeSlack) ++next_;
  return true;
}

void SampleClock::push(const AidingMeasurement& m) {
  if (queue_.size() == queue_.capacity()) queue_.erase(queue_.begin());  // never: sized for it
  queue_.push_back(m);
}

std::optional<AidingMeasurement> SampleClock::arrived(double t) {
  if (queue_.empty() || queue_.front().t_arrival > t + kTimeSlack) return std::nullopt;
  const AidingMeasurement m = queue_.front();
  queue_.erase(queue_.begin());
  return m;
}

NavigationSensors::NavigationSensors(const NavigationSensorParams& params, std::uint64_t seed,
                                     std::uint64_t run_index)
    : p_(checked(params)),
      imu_rng_(random_stream(seed, run_index, RandomStream::Imu)),
      dvl_rng_(random_stream(seed, run_index, RandomStream::Dvl)),
      depth_rng_(random_stream(seed, run_index, RandomStream::Depth)),
      compass_rng_(random_stream(seed, run_index, RandomStream::Compass)),
      usbl_rng_(random_stream(seed, run_index, RandomStream::Usbl)),
      accel_bias_(params.imu.accel_bias),
      gyro_bias_(params.imu.gyro_bias),
      dvl_bias_(params.dvl.bias),
      depth_bias_(params.depth.bias),
      compass_bias_(params.compass.bias),
      imu_clock_(params.imu.rate_hz, 0.0),
      dvl_clock_(params.dvl.rate_hz, params.dvl.delay_s),
      depth_clock_(params.depth.rate_hz, params.depth.delay_s),
      compass_clock_(params.compass.rate_hz, params.compass.delay_s),
      usbl_clock_(params.usbl.rate_hz, params.usbl.delay_s) {}

Vec3 NavigationSensors::true_specific_force(const NavigationTruth& truth, const Vec3& lever_arm,
                                            double gravity) {
  const Vec3 v = truth.nu.head<3>(), w = truth.nu.tail<3>();
  const Vec3 v_dot = truth.nu_dot.head<3>(), w_dot = truth.nu_dot.tail<3>();
  const Mat3 R = rotation_zyx(truth.eta[kPhi], truth.eta[kTheta], truth.eta[kPsi]);
  // The body origin's NED acceleration in body axes is v_dot + w x v; the lever-arm point adds
  // the tangential and centripetal terms.
  const Vec3 a_body = v_dot + w.cross(v) + w_dot.cross(lever_arm) + w.cross(w.cross(lever_arm));
  return a_body - R.transpose() * Vec3(0, 0, gravity);
}

std::optional<ImuSample> NavigationSensors::sample_imu(double t, const NavigationTruth& truth) {
  if (!imu_clock_.due(t)) return std::nullopt;
  const double dt = t - last_imu_t_;
  last_imu_t_ = t;
  const Vec3 n_f = normals(imu_rng_, normal_), n_w = normals(imu_rng_, normal_);
  accel_bias_.step(dt, imu_rng_, normal_);
  gyro_bias_.step(dt, imu_rng_, normal_);
  ImuSample s;
  s.t = t;
  s.specific_force = true_specific_force(truth, p_.imu.lever_arm, p_.imu.gravity) +
                     accel_bias_.value() + p_.imu.accel_noise * n_f;
  s.angular_rate = truth.nu.tail<3>() + gyro_bias_.value() + p_.imu.gyro_noise * n_w;
  return s;
}

void NavigationSensors::sample_dvl(double t, const NavigationTruth& truth) {
  const double dt = t - last_dvl_t_;
  last_dvl_t_ = t;
  const Vec3 n = normals(dvl_rng_, normal_);
  dvl_bias_.step(dt, dvl_rng_, normal_);
  const double u = uniform_(dvl_rng_);
  if (t >= dvl_lost_until_ && p_.dvl.dropout_rate > 0 &&
      u < 1.0 - std::exp(-p_.dvl.dropout_rate * dt))
    dvl_lost_until_ = t + p_.dvl.dropout_duration_s;
  const bool too_high =
      p_.dvl.max_altitude > 0 && p_.dvl.seabed_depth - truth.eta[kZ] > p_.dvl.max_altitude;
  dvl_locked_ = !too_high && t >= dvl_lost_until_;
  if (!dvl_locked_ && !p_.dvl.water_relative) return;
  AidingMeasurement m;
  m.kind = AidingMeasurement::Kind::Dvl;
  m.t_valid = t;
  m.t_arrival = t + p_.dvl.delay_s;
  const Vec3 v = p_.dvl.water_relative ? truth.water_velocity_body : Vec3(truth.nu.head<3>());
  m.value = v + dvl_bias_.value() + p_.dvl.noise * n;
  dvl_clock_.push(m);
}

void NavigationSensors::sample_usbl(double t, const NavigationTruth& truth) {
  const Vec3 p = truth.eta.head<3>();
  const Vec3 n = normals(usbl_rng_, normal_);
  const double u = uniform_(usbl_rng_);
  const Vec3 direction = normals(usbl_rng_, normal_);
  const double range = (p - p_.usbl.transceiver).norm();
  AidingMeasurement m;
  m.kind = AidingMeasurement::Kind::Usbl;
  m.t_valid = t;
  m.t_arrival = t + p_.usbl.delay_s;
  m.value = p + (p_.usbl.noise + p_.usbl.noise_per_metre * range) * n;
  ++usbl_fixes_;
  if (u < p_.usbl.outlier_probability && direction.norm() > 0) {
    m.value += p_.usbl.outlier_size * direction.normalized();
    m.outlier = true;
    ++usbl_outliers_;
  }
  usbl_clock_.push(m);
}

AidingMeasurement NavigationSensors::sample_scalar(double t, double true_value,
                                                  AidingMeasurement::Kind kind, double noise,
                                                  double delay_s, std::mt19937_64& rng,
                                                  RandomWalkBias& bias, double& last_t) {
  const double dt = t - last_t;
  last_t = t;
  const double n = normal_(rng);
  bias.step(dt, rng, normal_);
  AidingMeasurement m;
  m.kind = kind;
  m.t_valid = t;
  m.t_arrival = t + delay_s;
  m.value.x() = true_value + bias.value().x() + noise * n;
  return m;
}

void NavigationSensors::sample_aiding(double t, const NavigationTruth& truth,
                                      std::vector<AidingMeasurement>& out) {
  out.clear();
  if (p_.dvl.enabled && dvl_clock_.due(t)) sample_dvl(t, truth);
  if (p_.depth.enabled && depth_clock_.due(t))
    depth_clock_.push(sample_scalar(t, truth.eta[kZ], AidingMeasurement::Kind::Depth,
                                    p_.depth.noise, p_.depth.delay_s, depth_rng_, depth_bias_,
                                    last_depth_t_));
  if (p_.compass.enabled && compass_clock_.due(t)) {
    AidingMeasurement m = sample_scalar(t, truth.eta[kPsi], AidingMeasurement::Kind::Compass,
                                        p_.compass.noise, p_.compass.delay_s, compass_rng_,
                                        compass_bias_, last_compass_t_);
    m.value.x() = wrap_to_pi(m.value.x());
    compass_clock_.push(m);
  }
  if (p_.usbl.enabled && usbl_clock_.due(t)) sample_usbl(t, truth);
  for (SampleClock* clock : {&dvl_clock_, &depth_clock_, &compass_clock_, &usbl_clock_})
    while (std::optional<AidingMeasurement> m = clock->arrived(t)) out.push_back(*m);
}

}  // namespace uuvtrack
