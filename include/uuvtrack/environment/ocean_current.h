#pragma once
/// The ocean current: an NED velocity v_c^n, constant or driven by first-order Gauss-Markov
/// processes on its speed V_c and direction (beta_c horizontally, alpha_c vertically), and the
/// body-frame current velocity nu_c that enters the dynamics through nu_r = nu - nu_c.
///
/// Direction (NED; beta_c the direction the water flows towards, from north through east;
/// alpha_c the angle below the horizontal, positive downwards since z is down):
///     v_c^n = V_c [cos(alpha_c) cos(beta_c), cos(alpha_c) sin(beta_c), sin(alpha_c)]
/// the spherical form of UUV Simulator's current plugin (there in ENU, angle up); at
/// alpha_c = 0 it is Fossen's (2021) horizontal current of ch. 10.3.
///
/// Irrotational current (Fossen 2021, ch. 10.3: the current has no angular part):
///     nu_c = [R(Theta)^T v_c^n; 0, 0, 0],   nu_r = nu - nu_c,
/// R(Theta) the ZYX Euler rotation from body to NED (Fossen 2021, ch. 2).
///
/// Each varying quantity x (V_c in m/s, beta_c and alpha_c in rad) is a first-order
/// Gauss-Markov process around its mean (Fossen 2021, ch. 10.3, V_c_dot + mu V_c = w, here
/// about a mean):
///     x_dot = -mu (x - mean) + w,   w Gaussian white noise of intensity sigma^2,
/// stepped exactly over the plant step h (the statistics do not depend on h):
///     x <- mean + e^(-mu h) (x - mean) + sqrt(sigma^2 (1 - e^(-2 mu h)) / (2 mu)) n,
///     n ~ N(0, 1), and x <- x + sigma sqrt(h) n for mu = 0 (a random walk),
/// then clamped to [min, max]. It starts at its mean; its stationary standard deviation is
/// sigma / sqrt(2 mu) (before clamping). Unlike UUV Simulator's plugin (Euler step, uniform
/// noise scaled by the step, decay towards zero), this one reverts to its mean and is exact.
///
/// Randomness: random_stream(seed, run_index, RandomStream::Current) (random_streams.h), one
/// standard normal per process per step, drawn in the order V_c, beta_c, alpha_c for all three
/// as soon as one varies (so one process's numbers do not depend on whether another varies).
/// Nothing allocates after construction.

#include <cstdint>
#include <optional>
#include <random>

#include "uuvtrack/core/types.h"
#include "uuvtrack/environment/waves.h"

namespace uuvtrack {

/// One first-order Gauss-Markov process (sigma = 0: the constant `mean`).
struct GaussMarkovParams {
  double mean = 0.0;    ///< start and mean, in the process's unit
  double sigma = 0.0;   ///< white-noise intensity, unit / sqrt(s) (0: constant)
  double mu = 0.0;      ///< inverse time constant, 1/s (>= 0; 0: random walk)
  double min = -1e300;  ///< lower bound, unit
  double max = 1e300;   ///< upper bound, unit (min <= mean <= max)

  bool varies() const { return sigma > 0.0; }
};

/// A first-order Gauss-Markov process, stepped exactly (see the file comment).
class GaussMarkovProcess {
 public:
  GaussMarkovProcess() = default;
  /// Throws std::invalid_argument on sigma < 0, mu < 0, min > max or a mean outside them.
  explicit GaussMarkovProcess(const GaussMarkovParams& params);
  /// Advances by h (s) with the standard normal draw n.
  void step(double h, double n);
  double value() const { return x_; }
  const GaussMarkovParams& params() const { return p_; }

 private:
  GaussMarkovParams p_;
  double x_ = 0.0;
  double last_h_ = -1.0, decay_ = 1.0, spread_ = 0.0;
};

struct OceanCurrentParams {
  GaussMarkovParams speed;  ///< V_c, m/s (>= 0)
  GaussMarkovParams beta;   ///< horizontal direction beta_c, rad (towards, from north to east)
  GaussMarkovParams alpha;  ///< vertical angle alpha_c, rad (below the horizontal)

  /// No current at all: zero speed that never varies.
  bool is_zero() const { return speed.mean == 0.0 && !speed.varies(); }
  /// Nothing varies.
  bool is_constant() const { return !speed.varies() && !beta.varies() && !alpha.varies(); }
};

/// R(Theta): body to NED, ZYX Euler angles phi, theta, psi (rad), Fossen (2021) ch. 2.
Mat3 rotation_body_to_ned(double phi, double theta, double psi);

class OceanCurrent {
 public:
  /// Throws std::invalid_argument on bad parameters (see GaussMarkovProcess) or a negative
  /// mean speed. The speed's lower bound is raised to 0 if below.
  OceanCurrent(const OceanCurrentParams& params, std::uint64_t seed, std::uint64_t run_index);

  /// Advances the processes by the plant step h (s). Does nothing for a constant current.
  void step(double h);
  /// v_c^n, m/s.
  const Vec3& velocity_ned() const { return v_ned_; }
  double speed() const { return speed_.value(); }  ///< V_c, m/s
  double beta() const { return beta_.value(); }    ///< beta_c, rad
  double alpha() const { return alpha_.value(); }  ///< alpha_c, rad
  /// nu_c = [R(Theta)^T v_c^n; 0] for the pose eta (only its angles are used), m/s.
  Vec6 body_velocity(const Vec6& eta) const;
  /// nu_r = nu - nu_c (m/s, rad/s). Bit for bit nu when the current is zero.
  Vec6 relative_velocity(const Vec6& nu, const Vec6& eta) const;
  const OceanCurrentParams& params() const { return params_; }

 private:
  void update_velocity();

  OceanCurrentParams params_;
  GaussMarkovProcess speed_, beta_, alpha_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vec3 v_ned_ = Vec3::Zero();
};

/// The scenario's `environment:` section.
struct EnvironmentParams {
  OceanCurrentParams current;       ///< zero when absent
  std::optional<WavesParams> waves;  ///< none: a calm sea (waves.h)
};

}  // namespace uuvtrack
