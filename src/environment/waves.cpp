#include "uuvtrack/environment/waves.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "uuvtrack/core/random_streams.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

Waves::Waves(const WavesParams& params, std::uint64_t seed, std::uint64_t run_index)
    : spectrum_(params.spectrum),
      omega_min_(params.omega_min > 0 ? params.omega_min
                                      : 0.5 * spectrum_.lowest_peak_frequency()),
      omega_max_(params.omega_max > 0 ? params.omega_max
                                      : 5.0 * spectrum_.highest_peak_frequency()) {
  if (params.components < 1) throw std::invalid_argument("waves: components must be at least 1");
  if (!(omega_min_ < omega_max_) || !std::isfinite(omega_max_))
    throw std::invalid_argument("waves: the band needs 0 < omega_min < omega_max (rad/s)");
  if (params.spreading && !(*params.spreading >= 0.5 && std::isfinite(*params.spreading)))
    throw std::invalid_argument("waves: spreading must be at least 0.5");
  std::mt19937_64 rng = random_stream(seed, run_index, RandomStream::Waves);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = params.components;
  const double d_omega = (omega_max_ - omega_min_) / n;
  components_.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    Component c;
    c.omega = omega_min_ + (i + unit(rng)) * d_omega;
    c.amplitude = std::sqrt(2.0 * spectrum_.density(c.omega) * d_omega);
    c.k = c.omega * c.omega / kGravity;
    c.phase = 2.0 * kPi * unit(rng);
    double beta = params.direction;
    if (params.spreading) {
      // cos^(2s) on [-pi/2, pi/2] by rejection from the uniform.
      for (;;) {
        const double offset = kPi * (unit(rng) - 0.5);
        if (unit(rng) <= std::pow(std::cos(offset), 2.0 * *params.spreading)) {
          beta += offset;
          break;
        }
      }
    }
    c.cos_beta = std::cos(beta);
    c.sin_beta = std::sin(beta);
    components_.push_back(c);
  }
}

double Waves::elevation(double t, double x, double y) const {
  double zeta = 0;
  for (const Component& c : components_)
    zeta += c.amplitude * std::cos(c.k * (x * c.cos_beta + y * c.sin_beta) - c.omega * t + c.phase);
  return zeta;
}

WaveKinematics Waves::at(double t, const Vec3& p) const {
  WaveKinematics w;
  const double depth = std::max(p.z(), 0.0);
  double horizontal_v[2] = {0, 0}, horizontal_a[2] = {0, 0};
  for (const Component& c : components_) {
    const double theta =
        c.k * (p.x() * c.cos_beta + p.y() * c.sin_beta) - c.omega * t + c.phase;
    const double cos_t = std::cos(theta), sin_t = std::sin(theta);
    const double a = c.amplitude, decayed = a * c.omega * std::exp(-c.k * depth);
    w.elevation += a * cos_t;
    const double speed = decayed * cos_t, rate = decayed * c.omega * sin_t;
    horizontal_v[0] += speed * c.cos_beta;
    horizontal_v[1] += speed * c.sin_beta;
    horizontal_a[0] += rate * c.cos_beta;
    horizontal_a[1] += rate * c.sin_beta;
    w.velocity.z() -= decayed * sin_t;
    w.acceleration.z() += decayed * c.omega * cos_t;
  }
  w.velocity.x() = horizontal_v[0];
  w.velocity.y() = horizontal_v[1];
  w.acceleration.x() = horizontal_a[0];
  w.acceleration.y() = horizontal_a[1];
  return w;
}

}  // namespace uuvtrack
