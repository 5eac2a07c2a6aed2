#pragma once
/// Seeded random streams: one generator per random process of one run, all derived from the
/// scenario's (or study's) seed and the run index, so that a run is reproducible bit for bit and
/// independent of which thread, shard or MPI rank computes it.
///
/// Derivation: std::mt19937_64 seeded with std::seed_seq{seed_lo, seed_hi, run_lo, run_hi,
/// stream}, the 64-bit seed and run index split into 32-bit halves, `stream` the process's
/// fixed number below. Distributions are the standard library's (libstdc++): the same build
/// gives the same numbers.

#include <cstdint>
#include <random>

namespace uuvtrack {

/// The random processes, each its own stream. Numbers are fixed forever: append, never reorder.
enum class RandomStream : std::uint32_t {
  StudyDraw = 1,      ///< a study's drawn parameter values for one run
  Current = 2,        ///< the ocean current's Gauss-Markov process
  PoseNoise = 3,      ///< pose measurement noise
  VelocityNoise = 4,  ///< velocity measurement noise
  Bootstrap = 5,      ///< bootstrap resampling of a study's statistics
  Tuning = 6,         ///< a tuner's own randomness
  // 16..: the navigation sensors (navigation_sensors.h), one stream each.
  Imu = 16,           ///< IMU noise and bias walks
  Dvl = 17,           ///< DVL noise, bias walk and bottom-lock losses
  Depth = 18,         ///< depth sensor noise and bias walk
  Compass = 19,       ///< compass noise and bias walk
  Usbl = 20,          ///< USBL fix noise and outliers
  Waves = 7,          ///< the sea's component frequencies, phases and directions (waves.h)
};

inline std::mt19937_64 random_stream(std::uint64_t seed, std::uint64_t run_index,
                                     RandomStream stream) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(run_index),
                         static_cast<std::uint32_t>(run_index >> 32),
                         static_cast<std::uint32_t>(stream)};
  return std::mt19937_64(sequence);
}

}  // namespace uuvtrack
