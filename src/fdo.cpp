#include "uuvtrack/fdo.h"

#include <cmath>

#include "uuvtrack/cube_root.h"
#include "uuvtrack/fractional_powers.h"

namespace uuvtrack {

FiniteTimeDisturbanceObserver::FiniteTimeDisturbanceObserver(const FdoGains& gains)
    : gains_(gains),
      gain0_(gains.beta1.cwiseProduct(gains.L.unaryExpr([](double l) { return cube_root(l); }))),
      gain1_(gains.beta2.cwiseProduct(gains.L.cwiseSqrt())),
      gain2_(gains.beta3.cwiseProduct(gains.L)) {}

void FiniteTimeDisturbanceObserver::reset(const Vec6& omega_e, DofSet dofs) {
  dofs_ = dofs;
  z0_ = omega_e.cwiseProduct(dofs.mask());
  z1_.setZero();
  z2_.setZero();
}

void FiniteTimeDisturbanceObserver::update(const Vec6& omega_e, const Vec6& input, double dt) {
  // Eq. 18 for the six components at once (those outside the DOF set are computed and
  // dropped), with sig^(2/3)(x) = sign(x) cbrt(x)^2 (fractional_powers.h) and
  // sig^(1/2)(x) = sign(x) sqrt(|x|)
  const Vec6 e0 = z0_ - omega_e;
  const Vec6 cbrt_e0 = cube_roots(e0);
  double xi0[6], xi1[6], xi2[6];
  for (int i = 0; i < 6; ++i) {
    xi0[i] = -gain0_[i] * sign(e0[i]) * cbrt_e0[i] * cbrt_e0[i] + z1_[i];
    const double e1 = z1_[i] - xi0[i];
    xi1[i] = -gain1_[i] * sign(e1) * std::sqrt(std::abs(e1)) + z2_[i];
    xi2[i] = -gain2_[i] * sign(z2_[i] - xi1[i]);
  }
  for (int i : dofs_) {  // Eq. 17
    z0_[i] += dt * (xi0[i] + input[i]);
    z1_[i] += dt * xi1[i];
    z2_[i] += dt * xi2[i];
  }
}

}  // namespace uuvtrack

namespace uuvtrack {

GainSectionSpec fdo_gain_section() {
  const FdoGains d;
  return {"fdo",
          {{"beta1", GainRule::kPositive, d.beta1[0], "1", 0.1, 10, "", "Eq. 18, z0 channel"},
           {"beta2", GainRule::kPositive, d.beta2[0], "1", 0.1, 10, "", "Eq. 18, z1 channel"},
           {"beta3", GainRule::kPositive, d.beta3[0], "1", 0.05, 10, "", "Eq. 18, z2 channel"},
           {"L", GainRule::kPositive, d.L[0], "m/s^4 and rad/s^4", 1, 1000, "",
            "Lipschitz bound of Eq. 18 (on the second derivative of delta)"}}};
}

FdoGains fdo_gains(const GainValues& g) {
  FdoGains f;
  f.beta1 = g.at("fdo", "beta1");
  f.beta2 = g.at("fdo", "beta2");
  f.beta3 = g.at("fdo", "beta3");
  f.L = g.at("fdo", "L");
  return f;
}

}  // namespace uuvtrack
