#pragma once
/// The scalar metrics of a run (one number each, beside the per-DOF metrics of metrics.h's
/// per_dof_metrics), described once for every place that writes them: metrics.json (each
/// controller's entry, after the per-DOF metrics), metrics.md's "Error norms" table and the
/// console's summary line of `uuvtrack run`. A new scalar metric is a member of Metrics, its
/// accumulation (metrics.cpp) and a row here.

#include <array>

#include "uuvtrack/simulation/metrics.h"

namespace uuvtrack {

struct ScalarMetric {
  const char* name;  ///< its key in metrics.json (and so in Python's RunResult.metrics)
  double Metrics::*member;
  const char* unit;    ///< UTF-8
  const char* column;  ///< its column's heading in metrics.md (UTF-8)
  const char* label;   ///< its label on the console's summary line
};

/// In the order metrics.json, metrics.md and the console give them.
inline constexpr auto kScalarMetrics = std::to_array<ScalarMetric>({
    {"IAE_position_norm", &Metrics::IAE_position_norm, "m s", "IAE of ‖p - p_d‖", "IAE |p-p_d|"},
    {"IAE_attitude_norm", &Metrics::IAE_attitude_norm, "rad s", "IAE of ‖attitude error‖",
     "IAE |att err|"},
});

}  // namespace uuvtrack
