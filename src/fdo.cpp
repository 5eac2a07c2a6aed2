#include "uuvtrack/fdo.h"

#include <cmath>

namespace uuvtrack {

void FiniteTimeDisturbanceObserver::reset(const Vec5& omega_e) {
  z0_ = omega_e;
  z1_.setZero();
  z2_.setZero();
}

void FiniteTimeDisturbanceObserver::update(const Vec5& omega_e, const Vec5& input, double dt) {
  for (int i = 0; i < kDofs; ++i) {
    const double L = gains_.L[i];
    // Eq. 18
    const double xi0 = -gains_.beta1[i] * std::cbrt(L) * sig(z0_[i] - omega_e[i], 2.0 / 3.0) + z1_[i];
    const double xi1 = -gains_.beta2[i] * std::sqrt(L) * sig(z1_[i] - xi0, 0.5) + z2_[i];
    const double xi2 = -gains_.beta3[i] * L * sign(z2_[i] - xi1);
    // Eq. 17
    z0_[i] += dt * (xi0 + input[i]);
    z1_[i] += dt * xi1;
    z2_[i] += dt * xi2;
  }
}

}  // namespace uuvtrack
