#pragma once
/// A directional irregular sea of N regular components (deep-water linear wave theory), and
/// the water's motion it causes at a point below the surface.
///
/// Components: the band [omega_min, omega_max] is cut into N equal bins of width d_omega; the
/// component of bin i has a frequency drawn uniformly inside the bin (so that the sea does not
/// repeat itself after 2 pi / d_omega), amplitude a_i = sqrt(2 S(omega_i) d_omega), a phase
/// drawn uniformly in [0, 2 pi), and a direction beta_i (the direction it travels towards, NED,
/// from north through east) drawn from the spreading function
///     D(beta) ~ cos^(2s)(beta - beta_0),  |beta - beta_0| <= pi / 2,
/// around the main direction beta_0 (s = 1: the usual cos^2; larger s, narrower; without
/// spreading every component travels along beta_0: a long-crested sea). Wave number
/// k_i = omega_i^2 / g (deep water). The elevation's variance is sum a_i^2 / 2 = sum S d_omega,
/// about m0 = Hs^2 / 16.
///
/// At a point p = (x, y, z) NED (z down, the still surface z = 0), with the phase
///     theta_i = k_i (x cos beta_i + y sin beta_i) - omega_i t + phi_i,
/// and the depth decay e_i = exp(-k_i max(z, 0)) (a point above the still surface, where linear
/// theory says nothing, takes the surface's motion):
///     elevation (up)       zeta = sum a_i cos(theta_i)                   at (x, y)
///     horizontal velocity  a_i omega_i e_i cos(theta_i) along beta_i
///     vertical velocity    -a_i omega_i e_i sin(theta_i)                 (NED: down)
///     acceleration         their time derivatives: a_i omega_i^2 e_i sin(theta_i) along beta_i,
///                          a_i omega_i^2 e_i cos(theta_i) down.
/// Particles move on circles whose radius a_i e_i shrinks with depth.
///
/// Randomness: random_stream(seed, run_index, RandomStream::Waves); per component, in order,
/// the frequency's place in its bin, the phase, and the direction (rejection sampling, only
/// with spreading). Nothing allocates after construction.

#include <cstdint>
#include <optional>
#include <vector>

#include "uuvtrack/core/types.h"
#include "uuvtrack/environment/wave_spectrum.h"

namespace uuvtrack {

struct WavesParams {
  WaveSpectrumParams spectrum;
  double direction = 0;            ///< main direction beta_0 the waves travel towards, rad
  std::optional<double> spreading;  ///< s of cos^(2s) (>= 0.5); none: long-crested
  int components = 200;            ///< N
  double omega_min = 0;            ///< rad/s; 0: half the peak frequency
  double omega_max = 0;            ///< rad/s; 0: five times the peak frequency
};

/// The water's motion at a point (NED).
struct WaveKinematics {
  double elevation = 0;               ///< the surface above the point's (x, y), m (up positive)
  Vec3 velocity = Vec3::Zero();       ///< particle velocity, m/s
  Vec3 acceleration = Vec3::Zero();   ///< particle acceleration, m/s^2
};

class Waves {
 public:
  /// Throws std::invalid_argument on a bad spectrum, N < 1, spreading < 0.5 or a band that is
  /// not 0 < omega_min < omega_max.
  Waves(const WavesParams& params, std::uint64_t seed, std::uint64_t run_index);

  /// The motion at time t (s) and point p (NED, m).
  WaveKinematics at(double t, const Vec3& p) const;
  /// Only the elevation at (x, y), m.
  double elevation(double t, double x, double y) const;

  const WaveSpectrum& spectrum() const { return spectrum_; }
  double omega_min() const { return omega_min_; }
  double omega_max() const { return omega_max_; }

  struct Component {
    double amplitude, omega, k, cos_beta, sin_beta, phase;  // m, rad/s, 1/m, -, -, rad
  };
  const std::vector<Component>& components() const { return components_; }

 private:
  WaveSpectrum spectrum_;
  double omega_min_, omega_max_;
  std::vector<Component> components_;
};

}  // namespace uuvtrack
