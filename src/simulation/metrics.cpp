#include "uuvtrack/simulation/metrics.h"

#include <cmath>

namespace uuvtrack {

std::vector<PerDofMetric> per_dof_metrics(const Metrics& m) {
  return {
      {"IAE", "m s", "rad s", &m.IAE},
      {"ITAE", "m s²", "rad s²", &m.ITAE},
      {"ISE", "m² s", "rad² s", &m.ISE},
      {"RMS_error", "m", "rad", &m.RMS_error},
      {"max_abs_error_after_settling", "m", "rad",
       m.reached_settling_time ? &m.max_abs_error_after_settling : nullptr},
      {"control_effort", "N s", "N m s", &m.control_effort},
      {"tau_total_variation", "N", "N m", &m.tau_total_variation},
      {"max_abs_tau", "N", "N m", &m.max_abs_tau},
      {"fraction_at_limit", "1", "1", &m.fraction_at_limit},
      {"fdo_rms_error", "m/s²", "rad/s²", m.fdo_rms_error ? &*m.fdo_rms_error : nullptr},
  };
}

MetricsAccumulator::MetricsAccumulator(double settling_time_s, const std::optional<Vec6>& tau_max,
                                       bool has_fdo)
    : settling_time_s_(settling_time_s), tau_max_(tau_max), has_fdo_(has_fdo) {}

void MetricsAccumulator::add_error(double t, const Vec6& e) {
  const Vec6 abs_e = e.cwiseAbs();
  const double position_norm = e.head<3>().norm(), attitude_norm = e.tail<3>().norm();
  if (t >= settling_time_s_) {
    m_.max_abs_error_after_settling = m_.max_abs_error_after_settling.cwiseMax(abs_e);
    m_.reached_settling_time = true;
  }
  if (!first_error_) {
    const double dt = t - t_prev_;
    const Vec6 abs_prev = e_prev_.cwiseAbs();
    m_.IAE += 0.5 * dt * (abs_prev + abs_e);
    m_.ITAE += 0.5 * dt * (t_prev_ * abs_prev + t * abs_e);
    m_.ISE += 0.5 * dt * (e_prev_.cwiseAbs2() + e.cwiseAbs2());
    m_.IAE_position_norm += 0.5 * dt * (position_norm_prev_ + position_norm);
    m_.IAE_attitude_norm += 0.5 * dt * (attitude_norm_prev_ + attitude_norm);
  } else {
    t_last_ = t;  // the start time
  }
  first_error_ = false;
  t_prev_ = t;
  e_prev_ = e;
  position_norm_prev_ = position_norm;
  attitude_norm_prev_ = attitude_norm;
}

void MetricsAccumulator::add_control(const Vec6& tau_cmd, const Vec6& tau, double dt) {
  const Vec6 abs_tau = tau.cwiseAbs();
  m_.control_effort += dt * abs_tau;
  if (control_count_ > 0) m_.tau_total_variation += (tau - tau_prev_).cwiseAbs();
  m_.max_abs_tau = m_.max_abs_tau.cwiseMax(abs_tau);
  if (tau_max_)
    for (int i = 0; i < kMaxDofs; ++i)
      if (std::abs(tau_cmd[i]) >= (*tau_max_)[i]) at_limit_count_[i] += 1.0;
  tau_prev_ = tau;
  ++control_count_;
}

void MetricsAccumulator::add_observer_error(const Vec6& z1_minus_delta) {
  observer_sq_sum_ += z1_minus_delta.cwiseAbs2();
  ++observer_count_;
}

Metrics MetricsAccumulator::finish() const {
  Metrics m = m_;
  m.duration_s = first_error_ ? 0.0 : t_prev_ - t_last_;
  if (m.duration_s > 0) m.RMS_error = (m.ISE / m.duration_s).cwiseSqrt();
  if (control_count_ > 0)
    m.fraction_at_limit = at_limit_count_ / static_cast<double>(control_count_);
  if (has_fdo_ && observer_count_ > 0)
    m.fdo_rms_error = (observer_sq_sum_ / static_cast<double>(observer_count_)).cwiseSqrt();
  return m;
}

}  // namespace uuvtrack
