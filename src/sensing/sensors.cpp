#include "uuvtrack/sensing/sensors.h"

#include <cmath>
#include <stdexcept>

#include "uuvtrack/core/random_streams.h"

namespace uuvtrack {

MeasurementChannel::MeasurementChannel(const MeasurementParams& params, std::mt19937_64 rng,
                                       bool wrap_angles)
    : p_(params),
      rng_(std::move(rng)),
      wrap_angles_(wrap_angles),
      identity_(params.is_identity()),
      delay_(params.delay, Vec6::Zero()) {
  if (!p_.sigma.allFinite() || (p_.sigma.array() < 0).any())
    throw std::invalid_argument("measurement noise sigma must be finite and >= 0");
  if (!p_.bias.allFinite()) throw std::invalid_argument("measurement bias must be finite");
  if (p_.sample_every < 1)
    throw std::invalid_argument("the sample period is a whole number of control periods >= 1");
  for (int i = 0; i < kMaxDofs; ++i)
    perturbed_[static_cast<size_t>(i)] = p_.sigma[i] != 0.0 || p_.bias[i] != 0.0;
}

Vec6 MeasurementChannel::measure(const Vec6& truth) {
  if (identity_) return truth;
  if (tick_ % p_.sample_every == 0) {
    held_ = truth;
    const bool draws = !p_.sigma.isZero(0.0);
    for (int i = 0; i < kMaxDofs; ++i) {
      const double n = draws ? normal_(rng_) : 0.0;
      if (perturbed_[static_cast<size_t>(i)]) held_[i] += p_.bias[i] + p_.sigma[i] * n;
      if (wrap_angles_ && is_angle(i)) held_[i] = wrap_to_pi(held_[i]);
    }
  }
  if (tick_ == 0) delay_.fill(held_);
  ++tick_;
  return delay_.push(held_);
}

namespace {

/// The channel's stream, seeded only when the channel draws from it (seeding from a seed_seq
/// costs more than a short run's whole measurement; a stream never drawn from changes nothing).
std::mt19937_64 channel_stream(const MeasurementParams& params, std::uint64_t seed,
                               std::uint64_t run_index, RandomStream stream) {
  if (params.sigma.isZero(0.0)) return std::mt19937_64{};
  return random_stream(seed, run_index, stream);
}

}  // namespace

Sensors::Sensors(const SensorParams& params, std::uint64_t seed, std::uint64_t run_index)
    : pose_(params.pose, channel_stream(params.pose, seed, run_index, RandomStream::PoseNoise),
            true),
      velocity_(params.velocity,
                channel_stream(params.velocity, seed, run_index, RandomStream::VelocityNoise),
                false) {}

}  // namespace uuvtrack
