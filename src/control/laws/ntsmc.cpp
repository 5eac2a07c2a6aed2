#include "uuvtrack/control/laws/ntsmc.h"

#include <fmt/format.h>

#include <cmath>

#include "core/double_pair.h"
#include "core/fractional_powers.h"
#include "control/laws/ntsmc_law.h"

namespace uuvtrack {

NtsmcController::NtsmcController(const NtsmcGains& gains, const std::optional<FdoGains>& fdo)
    : gains_(gains), q_over_p_(gains.q.cwiseQuotient(gains.p)) {
  if (fdo) fdo_.emplace(*fdo);
}

void NtsmcController::reset() {
  fdo_started_ = false;
  s_.setZero();
  if (fdo_) fdo_->reset(Vec6::Zero());
}

Vec6 NtsmcController::compute(const TrackingError& e) {
  if (fdo_ && !fdo_started_) {
    fdo_->reset(e.omega_e, e.dofs);  // z0(0) = omega_e(0), z1(0) = z2(0) = 0
    fdo_started_ = true;
  }
  // In three pairs of components (double_pair.h); those outside the DOF set keep s = 0, a = 0.
  // |omega_e|^r for every DOF at once (fractional_powers.h); sig^r(we) = sign(we) |we|^r and
  // sig^(2-r)(we) = we^2 / sig^r(we).
  const Vec6 pow_r = abs_powers(e.omega_e, q_over_p_);
  if (!(e.dofs == mask_dofs_)) {
    mask_dofs_ = e.dofs;
    dof_mask_ = e.dofs.mask();
  }
  for (int k = 0; k < 3; ++k) {
    const DoublePair surface = ntsmc_surface(pair_at(e.eta_e, k), pair_at(gains_.k, k),
                                             pair_at(e.omega_e, k), pair_at(pow_r, k));
    set_pair(s_, k, in_set(dof_mask_, k) ? surface : pair_at(s_, k));
  }
  const Vec6 pow_alpha = abs_powers(s_, gains_.alpha);  // |s|^alpha
  const Vec6 z1 = fdo_ ? fdo_->z1() : Vec6::Zero();
  Vec6 a;  // the commanded J M^-1 tau, m/s^2 and rad/s^2
  for (int k = 0; k < 3; ++k) {
    const DoublePair a_k = ntsmc_acceleration(
        pair_at(e.omega_e, k), pair_at(pow_r, k), pair_at(q_over_p_, k), pair_at(gains_.k, k),
        pair_at(z1, k), pair_at(e.Theta_e, k), pair_at(gains_.kappa, k), pair_at(pow_alpha, k),
        pair_at(s_, k));
    set_pair(a, k, in_set(dof_mask_, k) ? a_k : DoublePair{0.0, 0.0});
  }
  return e.force_for(a);
}

void NtsmcController::applied(const TrackingError& e, const Vec6& tau, double dt) {
  if (fdo_) fdo_->update(e.omega_e, e.acceleration_of(tau) + e.Theta_e, dt);
}

}  // namespace uuvtrack

namespace uuvtrack {

namespace {

GainSectionSpec ntsmc_section() { return gain_section("ntsmc", kNtsmcGainFields); }

std::optional<GainIssue> q_over_p_issue(const GainValues& values, DofSet dofs) {
  const NtsmcGains g = ntsmc_gains(values);
  for (int i : dofs) {
    const double r = g.q[i] / g.p[i];
    if (!(r > 1 && r < 2))
      return GainIssue{"ntsmc", "q",
                       fmt::format("q/p in (1, 2) (got q/p = {}/{} = {} for {})", g.q[i], g.p[i], r,
                                   kPoseNames[static_cast<size_t>(i)])};
  }
  return std::nullopt;
}

}  // namespace

NtsmcGains ntsmc_gains(const GainValues& g) { return gains_from(g, "ntsmc", kNtsmcGainFields); }

ControllerType fdo_ntsmc_controller_type() {
  return {"fdo-ntsmc",
          "the paper's FDO-NTSMC: nonsingular terminal sliding mode with a finite-time "
          "disturbance observer (Eqs. 17-23)",
          {ntsmc_section(), fdo_gain_section()},
          [](const GainValues& g) {
            return std::make_unique<NtsmcController>(ntsmc_gains(g), fdo_gains(g));
          },
          q_over_p_issue,
          "FDO-NTSMC",
          "paper"};
}

ControllerType ntsmc_controller_type() {
  return {"ntsmc",
          "nonsingular terminal sliding mode without observer, the paper's first baseline "
          "(Eqs. 19-23 with z1 = 0)",
          {ntsmc_section()},
          [](const GainValues& g) {
            return std::make_unique<NtsmcController>(ntsmc_gains(g), std::nullopt);
          },
          q_over_p_issue,
          "NTSMC",
          "paper"};
}

}  // namespace uuvtrack
