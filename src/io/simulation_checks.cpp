#include "io/simulation_checks.h"

#include <fmt/format.h>

#include <cmath>

#include "uuvtrack/core/input_error.h"
#include "simulation/run_limits.h"

namespace uuvtrack {

RunCounts run_counts(const SimulationOptions& o) {
  RunCounts c;
  c.substeps = std::llround(o.control_period_s / o.plant_step_s);
  // A horizon that is not a whole number of periods is rounded up to the next period (as
  // SimulationOptions::control_steps does).
  c.control_steps = static_cast<std::int64_t>(std::ceil(o.horizon_s / o.control_period_s - 1e-9));
  c.plant_steps = c.substeps * c.control_steps;
  const std::int64_t n = o.log_decimation;
  c.log_rows = (c.control_steps + n - 1) / n + 1;  // k = 0, n, 2n, ... below the end, and the end
  return c;
}

double log_bytes(const SimulationOptions& o, std::size_t controllers, std::size_t row_bytes) {
  const double rows = static_cast<double>(run_counts(o).log_rows);
  return rows *
         (static_cast<double>(controllers) * static_cast<double>(row_bytes) + kCsvBytesPerRow);
}

namespace yaml_reading {

namespace {

/// The node of `key` in the simulation map, or the map itself when the key is absent.
YAML::Node at(const YAML::Node& node, const char* key) {
  if (!node) return YAML::Node();  // absent: a null node (an invalid one throws on Mark())
  if (node.IsMap() && node[key]) return node[key];
  return node;
}

std::string bytes_text(double b) {
  if (b >= 1024.0 * 1024 * 1024) return fmt::format("{:.1f} GiB", b / (1024.0 * 1024 * 1024));
  return fmt::format("{:.0f} MiB", b / (1024.0 * 1024));
}

}  // namespace

int log_decimation(const Where& w, const YAML::Node& node) {
  const double n = number(w, node);
  if (n < 1 || n != std::floor(n) || n > static_cast<double>(kMaxLogDecimation))
    fail(w, node, fmt::format("a whole number from 1 to {}", kMaxLogDecimation));
  return static_cast<int>(n);
}

void check_steps(const Where& w, const YAML::Node& node, const SimulationOptions& o) {
  if (o.plant_step_s < kMinPlantStepS)
    fail(w.child("plant_step"), at(node, "plant_step"),
         fmt::format("a step of at least {:g} s", kMinPlantStepS));
  // The ratio is compared in floating point only to find the nearest whole number; the count
  // itself is an integer, bounded before any conversion (4.294967296 / 1e-9 overflowed an int).
  const double ratio = o.control_period_s / o.plant_step_s;
  const Where wc = w.child("control_period");
  if (!(ratio <= static_cast<double>(kMaxSubsteps) + 0.5))
    fail(wc, at(node, "control_period"),
         fmt::format("at most {} plant steps per control period (control_period / plant_step "
                     "= {:g}; plant_step = {:g} s)",
                     kMaxSubsteps, ratio, o.plant_step_s));
  const std::int64_t n = std::llround(ratio);
  if (n < 1 || std::abs(static_cast<double>(n) * o.plant_step_s - o.control_period_s) >
                   1e-9 * o.control_period_s)
    fail(
        wc, at(node, "control_period"),
        fmt::format("a whole multiple of plant_step = {} s (got {} steps)", o.plant_step_s, ratio));
  if (o.horizon_s < o.control_period_s)
    fail(w.child("horizon"), at(node, "horizon"),
         fmt::format("at least one control period ({} s)", o.control_period_s));
  const double steps = std::ceil(o.horizon_s / o.control_period_s - 1e-9) * static_cast<double>(n);
  if (!(steps <= static_cast<double>(kMaxPlantSteps)))
    throw InputError(fmt::format(
        "{}: keys '{}', '{}': a run of {:g} s in plant steps of {:g} s is {:.3g} steps per "
        "controller, more than the limit of {:.0e}: expected a shorter horizon or a larger "
        "plant_step",
        location(w, at(node, "horizon")), w.child("horizon").key, w.child("plant_step").key,
        o.horizon_s, o.plant_step_s, steps, static_cast<double>(kMaxPlantSteps)));
}

void check_log_memory(const Where& w, const YAML::Node& node, const SimulationOptions& o,
                      std::size_t controllers, std::size_t row_bytes) {
  const double bytes = log_bytes(o, controllers, row_bytes);
  if (bytes <= kMaxLogBytes) return;
  throw InputError(fmt::format(
      "{}: keys '{}', '{}': the log would hold {} samples for each of {} controller(s), about {} "
      "in memory, more than the limit of {}: expected a larger log_decimation or a shorter horizon",
      location(w, at(node, node && node.IsMap() && node["log_decimation"] ? "log_decimation"
                                                                          : "horizon")),
      w.child("horizon").key, w.child("log_decimation").key, run_counts(o).log_rows, controllers,
      bytes_text(bytes), bytes_text(kMaxLogBytes)));
}

}  // namespace yaml_reading

}  // namespace uuvtrack
