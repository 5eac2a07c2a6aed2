#pragma once
/// What the controller sees: measurements of the pose eta and the velocity nu, and the
/// commands it sends, delayed on their way to the thrusters.
///
/// A measurement channel, called once per control period k = 0, 1, 2, ... with the true
/// value x_k (a 6-vector in Fossen's order), returns
///     y_k = s_(k - d),   s_j = x_(P floor(j/P)) + b + sigma .* n_(floor(j/P)),
/// P the sample period and d the delay, both in whole control periods; b the constant bias
/// and sigma the standard deviation of each sample's Gaussian noise, per DOF; n a vector of six
/// standard normals per sample (drawn for all six DOFs, in order x..psi or u..r, whatever their
/// sigma, so that one DOF's noise does not depend on another's sigma). Angles of a perturbed
/// pose channel are wrapped to (-pi, pi]. Before the first delayed sample exists (k < d), the
/// sample of k = 0 is returned: the vehicle is taken to have sat at its initial state before
/// t = 0.
///
/// A channel with zero noise, zero bias, P = 1 and d = 0 returns x_k itself, bit for bit (no
/// draw, no wrap), so that a scenario without sensors gives today's numbers.
///
/// Randomness: random_stream(seed, run_index, RandomStream::PoseNoise) for the pose and
/// RandomStream::VelocityNoise for the velocity (random_streams.h); standard normals from
/// std::normal_distribution<double>.

#include <cstdint>
#include <random>

#include "uuvtrack/core/delay_line.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// One channel's parameters; periods in control periods.
struct MeasurementParams {
  Vec6 sigma = Vec6::Zero();  ///< noise standard deviation per DOF (m, rad; m/s, rad/s)
  Vec6 bias = Vec6::Zero();   ///< constant bias per DOF (same units)
  int sample_every = 1;       ///< sample period P, in control periods (>= 1)
  int delay = 0;              ///< measurement delay d, in control periods (>= 0)

  /// Zero noise and bias, sampled every period, no delay: the truth itself.
  bool is_identity() const {
    return sigma.isZero(0.0) && bias.isZero(0.0) && sample_every == 1 && delay == 0;
  }
};

/// The pose and velocity channels.
struct SensorParams {
  MeasurementParams pose;      ///< of eta: m, rad
  MeasurementParams velocity;  ///< of nu: m/s, rad/s
  bool is_identity() const { return pose.is_identity() && velocity.is_identity(); }
};

class MeasurementChannel {
 public:
  /// Throws std::invalid_argument on a negative or non-finite sigma, a non-finite bias,
  /// sample_every < 1 or delay < 0. `wrap_angles`: wrap the angle DOFs (for the pose).
  MeasurementChannel(const MeasurementParams& params, std::mt19937_64 rng, bool wrap_angles);

  /// y_k for the true x_k; call once per control period, in order.
  Vec6 measure(const Vec6& truth);
  const MeasurementParams& params() const { return p_; }

 private:
  MeasurementParams p_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  bool wrap_angles_;
  bool identity_;
  std::array<bool, kMaxDofs> perturbed_{};
  long tick_ = 0;
  Vec6 held_ = Vec6::Zero();
  DelayLine<Vec6> delay_;
};

/// Both channels, seeded from the scenario's seed and the run index.
class Sensors {
 public:
  Sensors(const SensorParams& params, std::uint64_t seed, std::uint64_t run_index);
  Vec6 measure_pose(const Vec6& eta) { return pose_.measure(eta); }
  Vec6 measure_velocity(const Vec6& nu) { return velocity_.measure(nu); }

 private:
  MeasurementChannel pose_, velocity_;
};

}  // namespace uuvtrack
