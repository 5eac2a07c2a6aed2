#pragma once
/// Tracking and control metrics per DOF (Eqs. 38-39 and more), accumulated during a run at
/// the full rate: errors at every plant step (trapezoidal rule), controls at every control
/// instant (tau is held, so its integrals are exact).

#include <optional>
#include <vector>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

struct Metrics {
  Vec6 IAE = Vec6::Zero();                           ///< int |e| dt (Eq. 38), m s and rad s
  Vec6 ITAE = Vec6::Zero();                          ///< int t |e| dt (Eq. 39), m s^2 and rad s^2
  Vec6 ISE = Vec6::Zero();                           ///< int e^2 dt, m^2 s and rad^2 s
  Vec6 RMS_error = Vec6::Zero();                     ///< sqrt(ISE / T), m and rad
  Vec6 max_abs_error_after_settling = Vec6::Zero();  ///< m and rad
  bool reached_settling_time = false;       ///< false: the run ended before it (the above is empty)
  Vec6 control_effort = Vec6::Zero();       ///< int |tau| dt, N s and N m s
  Vec6 tau_total_variation = Vec6::Zero();  ///< sum |tau(k) - tau(k-1)|, N and N m
  Vec6 max_abs_tau = Vec6::Zero();          ///< N and N m
  Vec6 fraction_at_limit = Vec6::Zero();    ///< share of control periods with |tau_cmd| >= limit
  /// RMS of z1 - delta_true at control instants (the observer's truth, simulation.h's LogRow)
  std::optional<Vec6> fdo_rms_error;
  /// int |p - p_d| dt, the Euclidean norm of the position error (x, y, z), m s
  double IAE_position_norm = 0;
  /// int |(e_phi, e_theta, e_psi)| dt, the norm of the (wrapped) attitude error, rad s
  double IAE_attitude_norm = 0;
  double duration_s = 0;                    ///< time the metrics cover (shorter if diverged)
};

/// One per-DOF metric, described once for every place that shows it (metrics.json and its
/// `metric_units`, metrics.md, runs.csv, Python, the report): its name there, its unit on a
/// translational and on a rotational DOF, and its values (nullptr where the run does not define
/// it: settling not reached, no observer).
struct PerDofMetric {
  const char* name;
  const char* translation_unit;  ///< on x, y, z (UTF-8)
  const char* rotation_unit;     ///< on phi, theta, psi
  const Vec6* values;
};

/// The per-DOF metrics of `m` in their documented order (docs/output-format.md).
std::vector<PerDofMetric> per_dof_metrics(const Metrics& m);

class MetricsAccumulator {
 public:
  MetricsAccumulator(double settling_time_s, const std::optional<Vec6>& tau_max, bool has_fdo);

  /// The pose error at time t; consecutive calls form the trapezoids.
  void add_error(double t, const Vec6& eta_e);
  /// The control held for dt from one control instant.
  void add_control(const Vec6& tau_cmd, const Vec6& tau, double dt);
  /// The observer error z1 - delta_true at a control instant.
  void add_observer_error(const Vec6& z1_minus_delta);

  Metrics finish() const;

 private:
  double settling_time_s_;
  std::optional<Vec6> tau_max_;
  Metrics m_;
  bool first_error_ = true;
  double t_prev_ = 0;
  Vec6 e_prev_ = Vec6::Zero();
  double position_norm_prev_ = 0, attitude_norm_prev_ = 0;  // |e| of e_prev_'s two halves
  double t_last_ = 0;
  Vec6 tau_prev_ = Vec6::Zero();
  long control_count_ = 0;
  Vec6 at_limit_count_ = Vec6::Zero();
  Vec6 observer_sq_sum_ = Vec6::Zero();
  long observer_count_ = 0;
  bool has_fdo_;
};

}  // namespace uuvtrack
