#include "uuvtrack/sensing/eskf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "uuvtrack/sensing/attitude_math.h"

namespace uuvtrack {

namespace {

using Kind = AidingMeasurement::Kind;


int dimension_of(Kind kind) {
  return kind == Kind::Dvl || kind == Kind::Usbl ? 3 : 1;
}

double chi_square_cdf(double x, int dof) {
  if (x <= 0) return 0;
  const double half = 0.5 * x;
  if (dof == 1) return std::erf(std::sqrt(half));
  if (dof == 2) return 1.0 - std::exp(-half);
  return std::erf(std::sqrt(half)) - std::sqrt(2.0 * x / kPi) * std::exp(-half);
}

void require_non_negative(double value, const char* name) {
  if (!std::isfinite(value) || value < 0)
    throw std::invalid_argument(std::string("eskf: ") + name + " must be finite and >= 0");
}

}  // namespace

double chi_square_quantile(double probability, int dof) {
  if (dof < 1 || dof > 3) throw std::invalid_argument("chi_square_quantile: dof is 1, 2 or 3");
  if (!(probability > 0 && probability <= 1))
    throw std::invalid_argument("chi_square_quantile: probability must be within (0, 1]");
  if (probability == 1) return std::numeric_limits<double>::infinity();
  double lo = 0, hi = 1;
  while (chi_square_cdf(hi, dof) < probability) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_cdf(mid, dof) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

template <int N>
NominalState NominalState::folded(const Eigen::Matrix<double, N, 1>& dx) const {
  NominalState out = *this;
  out.p += dx.template segment<3>(kDp);
  out.v += dx.template segment<3>(kDv);
  out.q = (q * quaternion_of_rotation_vector(dx.template segment<3>(kDtheta))).normalized();
  out.b_a += dx.template segment<3>(kDba);
  out.b_g += dx.template segment<3>(kDbg);
  if constexpr (N == kAidingBiasErrorStates) {
    out.aiding.dvl += dx.template segment<3>(kDbDvl);
    out.aiding.depth += dx[kDbDepth];
    out.aiding.compass += dx[kDbCompass];
  }
  return out;
}
template NominalState NominalState::folded(const Eigen::Matrix<double, kErrorStates, 1>&) const;
template NominalState NominalState::folded(
    const Eigen::Matrix<double, kAidingBiasErrorStates, 1>&) const;

EskfParams eskf_params_matching(const NavigationSensorParams& s,
                                const AidingBiasChoice& estimated) {
  // Floors keep the filter from trusting an ideal (noise-free) sensor without limit: an ideal
  // sensor in a simulation is still seen through the filter's own discretization.
  EskfParams p;
  p.accel_noise = std::max(s.imu.accel_noise, 1e-3);
  p.gyro_noise = std::max(s.imu.gyro_noise, 1e-4);
  p.accel_bias_walk = std::max(s.imu.accel_bias.random_walk, 1e-5);
  p.gyro_bias_walk = std::max(s.imu.gyro_bias.random_walk, 1e-6);
  p.gravity = s.imu.gravity;
  // An aiding sensor's bias that is not a state (docs/navigation.md) has its constant part
  // added to the noise the filter assumes, so that it trusts a biased sensor less; one that
  // is a state walks as the sensor's does.
  const auto with_bias = [](double noise, const BiasParams& b, int axes, bool state) {
    if (state) return noise;
    const double b0 = b.constant.head(axes).cwiseAbs().maxCoeff();
    return std::sqrt(noise * noise + b0 * b0);
  };
  p.dvl_noise = std::max(with_bias(s.dvl.noise, s.dvl.bias, 3, estimated.dvl), 1e-3);
  p.depth_noise = std::max(with_bias(s.depth.noise, s.depth.bias, 1, estimated.depth), 1e-3);
  p.compass_noise =
      std::max(with_bias(s.compass.noise, s.compass.bias, 1, estimated.compass), 1e-3);
  p.estimate_dvl_bias = estimated.dvl;
  p.estimate_depth_bias = estimated.depth;
  p.estimate_compass_bias = estimated.compass;
  if (estimated.dvl) p.dvl_bias_walk = s.dvl.bias.random_walk;
  if (estimated.depth) p.depth_bias_walk = s.depth.bias.random_walk;
  if (estimated.compass) p.compass_bias_walk = s.compass.bias.random_walk;
  p.usbl_noise = std::max(s.usbl.noise, 1e-2);
  p.usbl_noise_per_metre = s.usbl.noise_per_metre;
  p.usbl_transceiver = s.usbl.transceiver;
  p.imu_rate_hz = s.imu.rate_hz;
  p.history_s = std::max({2.0, 2 * s.usbl.delay_s, 2 * s.dvl.delay_s, 2 * s.depth.delay_s,
                          2 * s.compass.delay_s});
  return p;
}

template <int N>
BasicEskf<N>::BasicEskf(const EskfParams& params, const NominalState& initial)
    : p_(params), x_(initial) {
  for (const auto& [value, name] :
       {std::pair{p_.accel_noise, "accel_noise"}, {p_.gyro_noise, "gyro_noise"},
        {p_.accel_bias_walk, "accel_bias_walk"}, {p_.gyro_bias_walk, "gyro_bias_walk"},
        {p_.dvl_noise, "dvl_noise"}, {p_.depth_noise, "depth_noise"},
        {p_.compass_noise, "compass_noise"}, {p_.usbl_noise, "usbl_noise"},
        {p_.usbl_noise_per_metre, "usbl_noise_per_metre"},
        {p_.initial_position_sigma, "initial_position_sigma"},
        {p_.initial_velocity_sigma, "initial_velocity_sigma"},
        {p_.initial_attitude_sigma, "initial_attitude_sigma"},
        {p_.initial_accel_bias_sigma, "initial_accel_bias_sigma"},
        {p_.initial_gyro_bias_sigma, "initial_gyro_bias_sigma"}, {p_.history_s, "history_s"},
        {p_.dvl_bias_walk, "dvl_bias_walk"}, {p_.depth_bias_walk, "depth_bias_walk"},
        {p_.compass_bias_walk, "compass_bias_walk"},
        {p_.initial_dvl_bias_sigma, "initial_dvl_bias_sigma"},
        {p_.initial_depth_bias_sigma, "initial_depth_bias_sigma"},
        {p_.initial_compass_bias_sigma, "initial_compass_bias_sigma"}})
    require_non_negative(value, name);
  if (N == kErrorStates && p_.estimates_aiding_biases())
    throw std::invalid_argument(
        "eskf: the aiding sensors' biases are states of AidingBiasEskf, not of Eskf");
  if (!(std::isfinite(p_.gravity) && p_.gravity > 0))
    throw std::invalid_argument("eskf: gravity must be finite and > 0");
  if (!(std::isfinite(p_.imu_rate_hz) && p_.imu_rate_hz > 0))
    throw std::invalid_argument("eskf: imu_rate_hz must be finite and > 0");
  if (!(p_.gate_probability > 0 && p_.gate_probability <= 1))
    throw std::invalid_argument("eskf: gate_probability must be within (0, 1]");
  if (!p_.usbl_transceiver.allFinite())
    throw std::invalid_argument("eskf: usbl_transceiver must be finite");
  for (int d = 1; d <= 3; ++d) gate_[d] = chi_square_quantile(p_.gate_probability, d);
  Vec sigma = Vec::Zero();
  sigma.template head<kErrorStates>() << Vec3::Constant(p_.initial_position_sigma),
      Vec3::Constant(p_.initial_velocity_sigma), Vec3::Constant(p_.initial_attitude_sigma),
      Vec3::Constant(p_.initial_accel_bias_sigma), Vec3::Constant(p_.initial_gyro_bias_sigma);
  for (int i = 0; i < kErrorStates; ++i) estimated_[static_cast<size_t>(estimated_count_++)] = i;
  if constexpr (N == kAidingBiasErrorStates) {
    // A bias not chosen keeps a zero variance (and walk): it stays zero.
    const auto choose = [&](bool chosen, int first, int count, double sigma0) {
      if (!chosen) return;
      for (int i = first; i < first + count; ++i) {
        sigma[i] = sigma0;
        estimated_[static_cast<size_t>(estimated_count_++)] = i;
      }
    };
    choose(p_.estimate_dvl_bias, kDbDvl, 3, p_.initial_dvl_bias_sigma);
    choose(p_.estimate_depth_bias, kDbDepth, 1, p_.initial_depth_bias_sigma);
    choose(p_.estimate_compass_bias, kDbCompass, 1, p_.initial_compass_bias_sigma);
  }
  P_ = sigma.cwiseAbs2().asDiagonal();
  for (Kind kind : {Kind::Dvl, Kind::Depth, Kind::Compass, Kind::Usbl})
    stats_[static_cast<size_t>(kind)].dimension = dimension_of(kind);
  history_.resize(static_cast<size_t>(std::ceil(p_.history_s * p_.imu_rate_hz)) + 2);
}

template <int N>
NominalState BasicEskf<N>::propagate_nominal(const NominalState& x, const ImuSample& imu,
                                     double dt) const {
  // The specific force is rotated with the attitude of the step's middle (second order in
  // dt, as the transition is).
  const Vec3 f = imu.specific_force - x.b_a, w = imu.angular_rate - x.b_g;
  const Eigen::Quaterniond q_mid = x.q * quaternion_of_rotation_vector(0.5 * dt * w);
  const Vec3 a = q_mid * f + Vec3(0, 0, p_.gravity);
  NominalState out = x;
  out.p += dt * x.v + 0.5 * dt * dt * a;
  out.v += dt * a;
  out.q = (x.q * quaternion_of_rotation_vector(dt * w)).normalized();
  return out;
}

template <int N>
typename BasicEskf<N>::Mat BasicEskf<N>::transition(const NominalState& x, const Vec3& f,
                                                    const Vec3& w, double dt) const {
  // F at the step's middle attitude: with F frozen at its start, the velocity rows would be
  // only first-order accurate (R turns with w over the step).
  const Mat3 R = (x.q * quaternion_of_rotation_vector(0.5 * dt * w)).toRotationMatrix();
  Mat F = Mat::Zero();
  F.template block<3, 3>(kDp, kDv).setIdentity();
  F.template block<3, 3>(kDv, kDtheta) = -R * skew(f);
  F.template block<3, 3>(kDv, kDba) = -R;
  F.template block<3, 3>(kDtheta, kDtheta) = -skew(w);
  F.template block<3, 3>(kDtheta, kDbg) = -Mat3::Identity();
  const Mat Fdt = F * dt;
  return Mat::Identity() + Fdt + 0.5 * Fdt * Fdt;
}

template <int N>
void BasicEskf<N>::predict_covariance(const NominalState& x, const ImuSample& imu, double dt) {
  const Mat Phi =
      transition(x, imu.specific_force - x.b_a, imu.angular_rate - x.b_g, dt);
  P_ = Phi * P_ * Phi.transpose();
  const double sa = p_.accel_noise * dt, sg = p_.gyro_noise * dt;
  for (int i = 0; i < 3; ++i) {
    P_(kDv + i, kDv + i) += sa * sa;
    P_(kDtheta + i, kDtheta + i) += sg * sg;
    P_(kDba + i, kDba + i) += p_.accel_bias_walk * p_.accel_bias_walk * dt;
    P_(kDbg + i, kDbg + i) += p_.gyro_bias_walk * p_.gyro_bias_walk * dt;
  }
  if constexpr (N == kAidingBiasErrorStates) {
    for (int i = 0; i < 3; ++i)
      P_(kDbDvl + i, kDbDvl + i) += p_.dvl_bias_walk * p_.dvl_bias_walk * dt;
    P_(kDbDepth, kDbDepth) += p_.depth_bias_walk * p_.depth_bias_walk * dt;
    P_(kDbCompass, kDbCompass) += p_.compass_bias_walk * p_.compass_bias_walk * dt;
  }
}

template <int N>
typename BasicEskf<N>::Step& BasicEskf<N>::step_at(size_t age) {
  return history_[(head_ + history_.size() - age) % history_.size()];
}

template <int N>
void BasicEskf<N>::push_step() {
  head_ = (head_ + 1) % history_.size();
  filled_ = std::min(filled_ + 1, history_.size());
  Step& s = history_[head_];
  s.t = t_;
  s.x_before = x_;
  s.P_before = P_;
  s.imu = last_imu_;
  s.count = 0;
}

template <int N>
void BasicEskf<N>::propagate_to(const ImuSample& imu) {
  if (started_) {
    const double dt = imu.t - t_;
    if (!(dt > 0)) throw std::invalid_argument("Eskf::propagate_to: IMU samples out of order");
    predict_covariance(x_, last_imu_, dt);
    x_ = propagate_nominal(x_, last_imu_, dt);
  }
  started_ = true;
  t_ = imu.t;
  last_imu_ = imu;
  push_step();
}

template <int N>
MeasurementVector BasicEskf<N>::predict(const NominalState& x, Kind kind) const {
  MeasurementVector y(dimension_of(kind));
  const Mat3 R = x.q.toRotationMatrix();
  switch (kind) {
    case Kind::Dvl: y = R.transpose() * x.v; break;
    case Kind::Depth: y[0] = x.p.z(); break;
    case Kind::Compass: y[0] = std::atan2(R(1, 0), R(0, 0)); break;
    case Kind::Usbl: y = x.p; break;
  }
  if constexpr (N == kAidingBiasErrorStates) {
    switch (kind) {
      case Kind::Dvl: y += x.aiding.dvl; break;
      case Kind::Depth: y[0] += x.aiding.depth; break;
      case Kind::Compass: y[0] += x.aiding.compass; break;
      case Kind::Usbl: break;
    }
  }
  return y;
}

template <int N>
typename BasicEskf<N>::Jacobian BasicEskf<N>::jacobian(const NominalState& x, Kind kind) const {
  Jacobian H = Jacobian::Zero(dimension_of(kind), N);
  const Mat3 R = x.q.toRotationMatrix();
  switch (kind) {
    case Kind::Dvl:
      H.template block<3, 3>(0, kDv) = R.transpose();
      H.template block<3, 3>(0, kDtheta) = skew(R.transpose() * x.v);
      break;
    case Kind::Depth: H(0, kDp + 2) = 1; break;
    case Kind::Compass: {
      // psi = atan2(R10, R00), with R (I + S(dtheta)) changing the first column by
      // R S(dtheta) e_x = R (0, dtheta_z, -dtheta_y).
      const double den = R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0);
      H(0, kDtheta + 1) = (R(1, 0) * R(0, 2) - R(0, 0) * R(1, 2)) / den;
      H(0, kDtheta + 2) = (R(0, 0) * R(1, 1) - R(1, 0) * R(0, 1)) / den;
      break;
    }
    case Kind::Usbl: H.template block<3, 3>(0, kDp).setIdentity(); break;
  }
  if constexpr (N == kAidingBiasErrorStates) {
    switch (kind) {
      case Kind::Dvl: H.template block<3, 3>(0, kDbDvl).setIdentity(); break;
      case Kind::Depth: H(0, kDbDepth) = 1; break;
      case Kind::Compass: H(0, kDbCompass) = 1; break;
      case Kind::Usbl: break;
    }
  }
  return H;
}

template <int N>
void BasicEskf<N>::apply(Correction& c, bool decide) {
  const Kind kind = c.m.kind;
  const int d = dimension_of(kind);
  const Jacobian H = jacobian(x_, kind);
  MeasurementVector innovation = c.m.value.head(d) - predict(x_, kind);
  if (kind == Kind::Compass) innovation[0] = wrap_to_pi(innovation[0]);
  double sigma = 0;
  switch (kind) {
    case Kind::Dvl: sigma = p_.dvl_noise; break;
    case Kind::Depth: sigma = p_.depth_noise; break;
    case Kind::Compass: sigma = p_.compass_noise; break;
    case Kind::Usbl:
      sigma = p_.usbl_noise +
              p_.usbl_noise_per_metre * (c.m.value - p_.usbl_transceiver).norm();
      break;
  }
  using SquareD = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
  const SquareD Rm = SquareD::Identity(d, d) * (sigma * sigma);
  const SquareD S = H * P_ * H.transpose() + Rm;
  const SquareD S_inv = S.inverse();
  if (decide) {
    AidingStatistics& st = stats_[static_cast<size_t>(kind)];
    const double nis = innovation.dot(S_inv * innovation);
    c.accepted = std::isfinite(nis) && nis <= gate_[d];
    st.last_innovation = innovation;
    decided_.decision = c.accepted ? MeasurementOutcome::Decision::Accepted
                                   : MeasurementOutcome::Decision::Rejected;
    decided_.innovation = innovation;
    decided_.nis = nis;
    if (c.accepted)
      st.nis_sum += nis;
    else
      ++st.rejected;
  }
  if (!c.accepted) return;
  const Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, 3> K = P_ * H.transpose() * S_inv;
  const Vec dx = K * innovation;
  x_ = x_.plus(dx);
  const Mat IKH = Mat::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * Rm * K.transpose();
  // The reset: the attitude error is now measured from the corrected attitude.
  Mat G = Mat::Identity();
  G.template block<3, 3>(kDtheta, kDtheta) -= skew(0.5 * dx.template segment<3>(kDtheta));
  P_ = G * P_ * G.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
}

template <int N>
MeasurementOutcome BasicEskf<N>::correct(const AidingMeasurement& m) {
  AidingStatistics& st = stats_[static_cast<size_t>(m.kind)];
  ++st.received;
  MeasurementOutcome too_late;
  too_late.nis = std::numeric_limits<double>::quiet_NaN();
  if (!started_ || !m.value.allFinite()) {
    ++st.too_late;
    return too_late;
  }
  // The step the measurement belongs to: the last one at or before its time.
  size_t age = 0;
  while (age < filled_ && step_at(age).t > m.t_valid + kTimeSlack) ++age;
  if (age >= filled_) {
    ++st.too_late;
    return too_late;
  }
  Step& at = step_at(age);
  if (at.count == static_cast<int>(at.corrections.size())) {
    ++st.too_late;  // more measurements for one instant than a step holds: never in practice
    return too_late;
  }
  Correction& c = at.corrections[static_cast<size_t>(at.count++)];
  c = Correction{m, false};
  if (age == 0) {
    apply(c, true);
    return decided_;
  }
  // Replay: from the state before that step's corrections, every correction and IMU step since.
  x_ = at.x_before;
  P_ = at.P_before;
  for (size_t a = age;; --a) {
    Step& s = step_at(a);
    if (a != age) {
      s.x_before = x_;
      s.P_before = P_;
    }
    for (int i = 0; i < s.count; ++i) {
      Correction& ci = s.corrections[static_cast<size_t>(i)];
      apply(ci, &ci == &c);
    }
    if (a == 0) break;
    const Step& next = step_at(a - 1);
    const double dt = next.t - s.t;
    predict_covariance(x_, s.imu, dt);
    x_ = propagate_nominal(x_, s.imu, dt);
  }
  return decided_;
}

template <int N>
Vec6 BasicEskf<N>::eta() const {
  Vec6 eta;
  eta << x_.p, euler_zyx(x_.q.toRotationMatrix());
  return eta;
}

template <int N>
Vec6 BasicEskf<N>::nu() const {
  Vec6 nu;
  nu << x_.q.conjugate() * x_.v, last_imu_.angular_rate - x_.b_g;
  return nu;
}

template <int N>
typename BasicEskf<N>::Vec BasicEskf<N>::error_to(const Vec3& p, const Vec3& v, const Mat3& R,
                                                  const Vec3& b_a, const Vec3& b_g,
                                                  const AidingBiases& aiding) const {
  Vec e;
  if constexpr (N == kErrorStates) {
    e << p - x_.p, v - x_.v, rotation_vector_of(x_.q.conjugate() * Eigen::Quaterniond(R)),
        b_a - x_.b_a, b_g - x_.b_g;
  } else {
    e << p - x_.p, v - x_.v, rotation_vector_of(x_.q.conjugate() * Eigen::Quaterniond(R)),
        b_a - x_.b_a, b_g - x_.b_g, aiding.dvl - x_.aiding.dvl, aiding.depth - x_.aiding.depth,
        aiding.compass - x_.aiding.compass;
  }
  return e;
}

template <int N>
double BasicEskf<N>::nees(const Vec& error, int dimension) const {
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, N, N>;
  using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1>;
  const Square P = P_.topLeftCorner(dimension, dimension);
  const Column e = error.head(dimension);
  return e.dot(P.ldlt().solve(e));
}

template <int N>
double BasicEskf<N>::nees_estimated(const Vec& error) const {
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, N, N>;
  using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1>;
  const int d = estimated_count_;
  Square P(d, d);
  Column e(d);
  for (int i = 0; i < d; ++i) {
    const int si = estimated_[static_cast<size_t>(i)];
    e[i] = error[si];
    for (int j = 0; j < d; ++j) P(i, j) = P_(si, estimated_[static_cast<size_t>(j)]);
  }
  return e.dot(P.ldlt().solve(e));
}

template class BasicEskf<kErrorStates>;
template class BasicEskf<kAidingBiasErrorStates>;

}  // namespace uuvtrack
