#pragma once
/// Tracking and control metrics per DOF (Eqs. 38-39 and more), accumulated during a run at
/// the full rate: errors at every plant step (trapezoidal rule), controls at every control
/// instant (tau is held, so its integrals are exact).

#include <optional>

#include "uuvtrack/types.h"

namespace uuvtrack {

struct Metrics {
  Vec5 IAE = Vec5::Zero();                           ///< int |e| dt (Eq. 38), m s and rad s
  Vec5 ITAE = Vec5::Zero();                          ///< int t |e| dt (Eq. 39), m s^2 and rad s^2
  Vec5 ISE = Vec5::Zero();                           ///< int e^2 dt, m^2 s and rad^2 s
  Vec5 RMS_error = Vec5::Zero();                     ///< sqrt(ISE / T), m and rad
  Vec5 max_abs_error_after_settling = Vec5::Zero();  ///< m and rad
  bool reached_settling_time = false;  ///< false: the run ended before it (the above is empty)
  Vec5 control_effort = Vec5::Zero();                ///< int |tau| dt, N s and N m s
  Vec5 tau_total_variation = Vec5::Zero();           ///< sum |tau(k) - tau(k-1)|, N and N m
  Vec5 max_abs_tau = Vec5::Zero();                   ///< N and N m
  Vec5 fraction_at_limit = Vec5::Zero();  ///< share of control periods with |tau_cmd| >= limit
  std::optional<Vec5> fdo_rms_error;      ///< RMS of z1 - delta at control instants
  double duration_s = 0;                  ///< time the metrics cover (shorter if diverged)
};

class MetricsAccumulator {
 public:
  MetricsAccumulator(double settling_time_s, const std::optional<Vec5>& tau_max, bool has_fdo);

  /// The pose error at time t; consecutive calls form the trapezoids.
  void add_error(double t, const Vec5& eta_e);
  /// The control held for dt from one control instant.
  void add_control(const Vec5& tau_cmd, const Vec5& tau, double dt);
  /// The observer error z1 - delta at a control instant.
  void add_observer_error(const Vec5& z1_minus_delta);

  Metrics finish() const;

 private:
  double settling_time_s_;
  std::optional<Vec5> tau_max_;
  Metrics m_;
  bool first_error_ = true;
  double t_prev_ = 0;
  Vec5 e_prev_ = Vec5::Zero();
  double t_last_ = 0;
  Vec5 tau_prev_ = Vec5::Zero();
  long control_count_ = 0;
  Vec5 at_limit_count_ = Vec5::Zero();
  Vec5 observer_sq_sum_ = Vec5::Zero();
  long observer_count_ = 0;
  bool has_fdo_;
};

}  // namespace uuvtrack
