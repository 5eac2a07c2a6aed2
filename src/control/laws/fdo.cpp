#include "uuvtrack/control/laws/fdo.h"

#include <cmath>

#include "core/cube_root.h"
#include "core/double_pair.h"
#include "core/fractional_powers.h"
#include "control/laws/ntsmc_law.h"

namespace uuvtrack {

FiniteTimeDisturbanceObserver::FiniteTimeDisturbanceObserver(const FdoGains& gains)
    : gains_(gains),
      gain0_(gains.beta1.cwiseProduct(gains.L.unaryExpr([](double l) { return cube_root(l); }))),
      gain1_(gains.beta2.cwiseProduct(gains.L.cwiseSqrt())),
      gain2_(gains.beta3.cwiseProduct(gains.L)) {}

void FiniteTimeDisturbanceObserver::reset(const Vec6& omega_e, DofSet dofs) {
  dofs_ = dofs;
  dof_mask_ = dofs.mask();
  z0_ = omega_e.cwiseProduct(dof_mask_);
  z1_.setZero();
  z2_.setZero();
}

void FiniteTimeDisturbanceObserver::update(const Vec6& omega_e, const Vec6& input, double dt) {
  // Eq. 18 for the six components at once, as three pairs (double_pair.h), with
  // sig^(2/3)(x) = sign(x) cbrt(x)^2 (fractional_powers.h) and sig^(1/2)(x) = sign(x) sqrt(|x|);
  // then Eq. 17 for the components in the DOF set (the others keep their zeros).
  const Vec6 e0 = z0_ - omega_e;
  const Vec6 cbrt_e0 = cube_roots(e0);
  for (int k = 0; k < 3; ++k) {
    const FdoEstimates<DoublePair> z = {pair_at(z0_, k), pair_at(z1_, k), pair_at(z2_, k)};
    const FdoEstimates<DoublePair> next =
        fdo_step(z, pair_at(e0, k), pair_at(cbrt_e0, k), pair_at(gain0_, k), pair_at(gain1_, k),
                 pair_at(gain2_, k), pair_at(input, k), dt);
    const MaskPair moves = in_set(dof_mask_, k);
    set_pair(z0_, k, moves ? next.z0 : z.z0);
    set_pair(z1_, k, moves ? next.z1 : z.z1);
    set_pair(z2_, k, moves ? next.z2 : z.z2);
  }
}

}  // namespace uuvtrack

namespace uuvtrack {

GainSectionSpec fdo_gain_section() { return gain_section("fdo", kFdoGainFields); }

FdoGains fdo_gains(const GainValues& g) { return gains_from(g, "fdo", kFdoGainFields); }

}  // namespace uuvtrack
