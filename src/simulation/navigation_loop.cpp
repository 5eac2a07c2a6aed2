#include "simulation/navigation_loop.h"

#include <cmath>
#include <limits>
#include <type_traits>

#include "uuvtrack/sensing/attitude_math.h"

namespace uuvtrack {

namespace {

using Kind = AidingMeasurement::Kind;

/// The true initial state plus the stated error; the biases start unknown (zero, plus the
/// error's bias part).
NominalState initial_estimate(const Vec6& eta0, const Vec6& nu0, const Vec15& error) {
  NominalState x;
  const Mat3 R = rotation_zyx(eta0[kPhi], eta0[kTheta], eta0[kPsi]);
  x.p = eta0.head<3>();
  x.v = R * nu0.head<3>();
  x.q = Eigen::Quaterniond(R);
  return x.plus(error);
}

std::variant<Eskf, AidingBiasEskf> make_filter(const EskfParams& p, const NominalState& x0) {
  if (p.estimates_aiding_biases()) return AidingBiasEskf(p, x0);
  return Eskf(p, x0);
}

}  // namespace

NavigationLoop::NavigationLoop(const NavigationSensorParams& sensors, const EstimatorSpec& spec,
                               std::uint64_t seed, std::uint64_t run_index, const Vec6& eta0,
                               const Vec6& nu0, double horizon_s)
    : sensors_(sensors, seed, run_index),
      filter_(make_filter(spec.eskf, initial_estimate(eta0, nu0, spec.initial_error))) {
  arrived_.reserve(16);
  // At most one sample per sensor every 1/rate s from t = 0, the last at the horizon.
  double samples = 0;
  const auto add = [&](bool enabled, double rate_hz) {
    if (enabled) samples += std::floor(horizon_s * rate_hz) + 2;
  };
  add(sensors.dvl.enabled, sensors.dvl.rate_hz);
  add(sensors.depth.enabled, sensors.depth.rate_hz);
  add(sensors.compass.enabled, sensors.compass.rate_hz);
  add(sensors.usbl.enabled, sensors.usbl.rate_hz);
  records_.reserve(static_cast<size_t>(samples));
  std::visit(
      [&](const auto& filter) {
        eta_hat_ = filter.eta();
        nu_hat_ = filter.nu();
      },
      filter_);
}

void NavigationLoop::step(double t, const NavigationTruth& truth) {
  std::visit([&](auto& filter) { step_with(filter, t, truth); }, filter_);
}

template <class Filter>
void NavigationLoop::step_with(Filter& filter, double t, const NavigationTruth& truth) {
  if (std::optional<ImuSample> imu = sensors_.sample_imu(t, truth)) filter.propagate_to(*imu);
  sensors_.sample_aiding(t, truth, arrived_);
  for (const AidingMeasurement& m : arrived_) {
    MeasurementRecord record{m, filter.correct(m)};
    record.measurement.t_arrival = t;  // the control instant it reached the filter
    records_.push_back(record);
  }
  eta_hat_ = filter.eta();
  nu_hat_ = filter.nu();
  const Mat3 R = rotation_zyx(truth.eta[kPhi], truth.eta[kTheta], truth.eta[kPsi]);
  const typename Filter::Vec e =
      filter.error_to(truth.eta.head<3>(), R * truth.nu.head<3>(), R, sensors_.accel_bias(),
                      sensors_.gyro_bias(), sensors_.aiding_biases());
  if constexpr (std::is_same_v<Filter, Eskf>)
    nees_ = filter.nees(e, kErrorStates);
  else
    nees_ = filter.nees_estimated(e);
  nees_sum_ += nees_;
  Vec6 de = eta_hat_ - truth.eta;
  for (int i = kPhi; i <= kPsi; ++i) de[i] = wrap_to_pi(de[i]);
  sum_sq_eta_ += de.cwiseAbs2();
  sum_sq_nu_ += (nu_hat_ - truth.nu).cwiseAbs2();
  ++samples_;
}

void NavigationLoop::fill(EstimationLog& row) const {
  std::visit(
      [&](const auto& filter) {
        row.variance = filter.covariance().diagonal().template head<kErrorStates>();
      },
      filter_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto latest = [&](Kind kind, int i) {
    const AidingStatistics& s =
        std::visit([&](const auto& filter) -> const AidingStatistics& {
          return filter.statistics(kind);
        }, filter_);
    return s.last_innovation.size() > i ? s.last_innovation[i] : nan;
  };
  row.innovation << latest(Kind::Dvl, 0), latest(Kind::Dvl, 1), latest(Kind::Dvl, 2),
      latest(Kind::Depth, 0), latest(Kind::Compass, 0), latest(Kind::Usbl, 0),
      latest(Kind::Usbl, 1), latest(Kind::Usbl, 2);
  row.nees = nees_;
}

EstimationMetrics NavigationLoop::finish() const {
  EstimationMetrics m;
  const double n = samples_ > 0 ? static_cast<double>(samples_) : 1.0;
  m.rms_eta = (sum_sq_eta_ / n).cwiseSqrt();
  m.rms_nu = (sum_sq_nu_ / n).cwiseSqrt();
  m.mean_nees = nees_sum_ / n;
  std::visit(
      [&](const auto& filter) {
        m.nees_dimension = filter.estimated_dimension();
        for (Kind kind : {Kind::Dvl, Kind::Depth, Kind::Compass, Kind::Usbl})
          m.sensors[static_cast<size_t>(kind)] = filter.statistics(kind);
      },
      filter_);
  if (const auto* filter = std::get_if<AidingBiasEskf>(&filter_)) {
    const EskfParams& p = filter->params();
    const NominalState& x = filter->state();
    const AidingBiasEskf::Mat& P = filter->covariance();
    const AidingBiases truth = sensors_.aiding_biases();
    const auto result = [&](bool chosen, int first, int axes, const Vec3& estimate,
                            const Vec3& true_value) {
      AidingBiasResult r;
      r.estimated = chosen;
      r.axes = axes;
      r.estimate = estimate;
      r.truth = true_value;
      for (int i = 0; i < axes; ++i) r.sigma[i] = std::sqrt(P(first + i, first + i));
      return r;
    };
    m.aiding_biases[0] = result(p.estimate_dvl_bias, kDbDvl, 3, x.aiding.dvl, truth.dvl);
    m.aiding_biases[1] = result(p.estimate_depth_bias, kDbDepth, 1, Vec3(x.aiding.depth, 0, 0),
                                Vec3(truth.depth, 0, 0));
    m.aiding_biases[2] =
        result(p.estimate_compass_bias, kDbCompass, 1, Vec3(x.aiding.compass, 0, 0),
               Vec3(truth.compass, 0, 0));
  }
  return m;
}

}  // namespace uuvtrack
