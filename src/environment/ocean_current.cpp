#include "uuvtrack/environment/ocean_current.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "uuvtrack/core/random_streams.h"

namespace uuvtrack {

GaussMarkovProcess::GaussMarkovProcess(const GaussMarkovParams& params) : p_(params) {
  if (!(std::isfinite(p_.mean) && std::isfinite(p_.sigma) && std::isfinite(p_.mu)))
    throw std::invalid_argument("Gauss-Markov process: mean, sigma and mu must be finite");
  if (p_.sigma < 0) throw std::invalid_argument("Gauss-Markov process: sigma must be >= 0");
  if (p_.mu < 0) throw std::invalid_argument("Gauss-Markov process: mu must be >= 0");
  if (!(p_.min <= p_.mean && p_.mean <= p_.max))
    throw std::invalid_argument(
        fmt::format("Gauss-Markov process: expected min <= mean <= max, got {} <= {} <= {}", p_.min,
                    p_.mean, p_.max));
  x_ = p_.mean;
}

void GaussMarkovProcess::step(double h, double n) {
  if (!p_.varies()) return;
  if (h != last_h_) {
    if (p_.mu > 0) {
      decay_ = std::exp(-p_.mu * h);
      spread_ = p_.sigma * std::sqrt(-std::expm1(-2.0 * p_.mu * h) / (2.0 * p_.mu));
    } else {
      decay_ = 1.0;
      spread_ = p_.sigma * std::sqrt(h);
    }
    last_h_ = h;
  }
  x_ = p_.mean + decay_ * (x_ - p_.mean) + spread_ * n;
  x_ = std::clamp(x_, p_.min, p_.max);
}

namespace {
// A speed is never negative: its lower bound is at least 0.
GaussMarkovParams non_negative(GaussMarkovParams speed) {
  if (speed.mean < 0) throw std::invalid_argument("ocean current: the speed must be >= 0");
  speed.min = std::max(speed.min, 0.0);
  return speed;
}
}  // namespace

Mat3 rotation_body_to_ned(double phi, double theta, double psi) {
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Mat3 R;
  R << cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st,  //
      sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf,   //
      -st, ct * sf, ct * cf;
  return R;
}

OceanCurrent::OceanCurrent(const OceanCurrentParams& params, std::uint64_t seed,
                           std::uint64_t run_index)
    : params_(params),
      speed_(non_negative(params.speed)),
      beta_(params.beta),
      alpha_(params.alpha),
      // Seeded only for a current that draws (step() draws nothing from a constant one).
      rng_(params.is_constant() ? std::mt19937_64{}
                                : random_stream(seed, run_index, RandomStream::Current)) {
  update_velocity();
}

void OceanCurrent::step(double h) {
  if (params_.is_constant()) return;
  // Three draws per step whichever vary, so that one process's numbers do not depend on
  // whether another varies.
  for (GaussMarkovProcess* p : {&speed_, &beta_, &alpha_}) p->step(h, normal_(rng_));
  update_velocity();
}

void OceanCurrent::update_velocity() {
  const double V = speed_.value(), b = beta_.value(), a = alpha_.value();
  v_ned_ = V * Vec3(std::cos(a) * std::cos(b), std::cos(a) * std::sin(b), std::sin(a));
}

Vec6 OceanCurrent::body_velocity(const Vec6& eta) const {
  Vec6 nu_c = Vec6::Zero();
  if (params_.is_zero()) return nu_c;
  nu_c.head<3>() = rotation_body_to_ned(eta[kPhi], eta[kTheta], eta[kPsi]).transpose() * v_ned_;
  return nu_c;
}

Vec6 OceanCurrent::relative_velocity(const Vec6& nu, const Vec6& eta) const {
  if (params_.is_zero()) return nu;
  return nu - body_velocity(eta);
}

}  // namespace uuvtrack
