#pragma once
/// The bounds a scenario's `simulation:` keys are checked against at load time, and the
/// exact counts of a run (integers, no float-to-int overflow). A run that would not fit in
/// memory, or would take absurdly long, is refused before it starts, naming the keys.
/// (Streaming the log to disk, so that memory does not grow with the horizon, is left to the
/// output sinks of version 0.2's simulation.)

#include <cstddef>
#include <cstdint>

namespace uuvtrack {

struct SimulationOptions;

/// The smallest plant step, s (1e-320 s is a denormal; nothing below 1 ns is a real step).
inline constexpr double kMinPlantStepS = 1e-9;
/// The most plant steps in one control period (control_period / plant_step).
inline constexpr std::int64_t kMaxSubsteps = 1'000'000;
/// The most plant steps in one controller's run (horizon / plant_step): about 4 h at 1.4 us
/// a step.
inline constexpr std::int64_t kMaxPlantSteps = 10'000'000'000;
/// The most memory the logs of one scenario may take, bytes (2 GiB).
inline constexpr double kMaxLogBytes = 2.0 * 1024 * 1024 * 1024;
/// The largest log_decimation (any value above the number of control steps logs the first and
/// the last sample only).
inline constexpr std::int64_t kMaxLogDecimation = 2'147'483'647;
/// Bytes of one logged sample in memory (the LogRow) and, at most, in its CSV line (56 numbers
/// of at most 24 characters and their separators).
inline constexpr double kCsvBytesPerRow = 56.0 * 25.0;

/// The counts of a run, computed exactly from validated options.
struct RunCounts {
  std::int64_t substeps = 0;       ///< plant steps per control period
  std::int64_t control_steps = 0;  ///< control periods in the horizon (rounded up)
  std::int64_t plant_steps = 0;    ///< substeps * control_steps
  std::int64_t log_rows = 0;       ///< logged samples (every log_decimation-th and the last)
};

/// The counts of `o`; assumes plant_step, control_period and horizon passed their checks.
RunCounts run_counts(const SimulationOptions& o);

/// The memory the logs of `controllers` runs of `o` take at once, bytes: every run's samples
/// (they are written when all have run) plus one CSV text being written.
double log_bytes(const SimulationOptions& o, std::size_t controllers, std::size_t row_bytes);

}  // namespace uuvtrack
