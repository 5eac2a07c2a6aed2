#pragma once
/// The navigation of one run with an estimator: the navigation sensors sample the true motion
/// at each control instant, the ESKF fuses them, and the controller is given its estimate of
/// eta and nu. Also keeps the estimation metrics (RMS error per DOF, NEES, NIS, rejections).
/// The filter is the 15-state Eskf, or AidingBiasEskf when the spec estimates an aiding
/// sensor's bias. Internal to the simulation.

#include <cstdint>
#include <variant>
#include <vector>

#include "uuvtrack/sensing/eskf.h"
#include "uuvtrack/sensing/navigation_sensors.h"
#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {

class NavigationLoop {
 public:
  /// `eta0`, `nu0`: the true initial state (the filter starts there plus the spec's error).
  /// `horizon_s` sizes the record of measurements (so that step() does not allocate).
  NavigationLoop(const NavigationSensorParams& sensors, const EstimatorSpec& spec,
                 std::uint64_t seed, std::uint64_t run_index, const Vec6& eta0, const Vec6& nu0,
                 double horizon_s);

  /// One control instant t: sensors, filter; then eta_hat(), nu_hat() hold the estimate of t.
  void step(double t, const NavigationTruth& truth);
  const Vec6& eta_hat() const { return eta_hat_; }
  const Vec6& nu_hat() const { return nu_hat_; }
  /// The log's navigation columns of now.
  void fill(EstimationLog& row) const;
  EstimationMetrics finish() const;
  /// Every aiding measurement so far, in arrival order, with the filter's decision.
  const std::vector<MeasurementRecord>& measurements() const { return records_; }

 private:
  template <class Filter>
  void step_with(Filter& filter, double t, const NavigationTruth& truth);

  NavigationSensors sensors_;
  std::variant<Eskf, AidingBiasEskf> filter_;
  std::vector<AidingMeasurement> arrived_;
  std::vector<MeasurementRecord> records_;
  Vec6 eta_hat_ = Vec6::Zero(), nu_hat_ = Vec6::Zero();
  double nees_ = 0;
  Vec6 sum_sq_eta_ = Vec6::Zero(), sum_sq_nu_ = Vec6::Zero();
  double nees_sum_ = 0;
  long samples_ = 0;
};

}  // namespace uuvtrack
