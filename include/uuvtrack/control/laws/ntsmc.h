#pragma once
/// Nonsingular terminal sliding mode control (Eqs. 19-23), with or without the FDO.
///   s = eta_e + k sig^(q/p)(omega_e)                                   (Eq. 19)
///   tau = -M J^-1 [ p/(q k) sig^(2-q/p)(omega_e) + z1 + Theta_e + kappa sig^alpha(s) ]
/// FDO-NTSMC takes z1 from the observer; NTSMC (the paper's first baseline) uses z1 = 0.

#include <optional>

#include "uuvtrack/control/controller.h"
#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/control/laws/fdo.h"

namespace uuvtrack {

/// NTSMC gains, per DOF. The paper: q = 7, p = 5, k = 2, alpha = 0.7, kappa = 3.6.
struct NtsmcGains {
  Vec6 p = Vec6::Constant(5.0);      ///< odd positive integer
  Vec6 q = Vec6::Constant(7.0);      ///< odd positive integer, 1 < q/p < 2
  Vec6 k = Vec6::Constant(2.0);      ///< surface gain, s^(q/p) scale
  Vec6 alpha = Vec6::Constant(0.7);  ///< reaching-law power, 0 < alpha < 1
  Vec6 kappa = Vec6::Constant(3.6);  ///< reaching-law gain
};

/// The `ntsmc` section, one row per gain of NtsmcGains (controller_registry.h's GainField).
inline constexpr auto kNtsmcGainFields = std::to_array<GainField<NtsmcGains>>({
    {"p", &NtsmcGains::p, GainRule::kOddPositiveInteger, "1", 0, 0, "",
     "denominator of the surface power q/p (fixed when tuning)"},
    {"q", &NtsmcGains::q, GainRule::kOddPositiveInteger, "1", 0, 0, "",
     "numerator of the surface power q/p, 1 < q/p < 2 (fixed when tuning)"},
    {"k", &NtsmcGains::k, GainRule::kPositive, "s^(q/p) (m or rad)^(1-q/p)", 0.1, 20, "",
     "surface gain of Eq. 19"},
    {"alpha", &NtsmcGains::alpha, GainRule::kOpenUnitInterval, "1", 0.05, 0.95, "",
     "reaching-law power of Eq. 23"},
    {"kappa", &NtsmcGains::kappa, GainRule::kPositive, "(m or rad)^(1-alpha)/s^2", 0.1, 50, "",
     "reaching-law gain of Eq. 23"},
});

class NtsmcController final : public Controller {
 public:
  /// With `fdo` set this is FDO-NTSMC; without, plain NTSMC.
  NtsmcController(const NtsmcGains& gains, const std::optional<FdoGains>& fdo);

  void reset() override;
  Vec6 compute(const TrackingError& error) override;
  void applied(const TrackingError& error, const Vec6& tau, double dt) override;
  const Vec6* disturbance_estimate() const override { return fdo_ ? &fdo_->z1() : nullptr; }

  /// The law for up to four runs at once, one per lane of a vector (src/control/laws/
  /// ntsmc_batch.h), for groups of NTSMC controllers all with an FDO or all without and their
  /// models of one shape; any other group is one_by_one's.
  std::unique_ptr<ControllerBatch> batch(std::span<Controller* const> group,
                                         std::span<const VehicleModel* const> models) override;
  class Batch;

 private:
  NtsmcGains gains_;
  Vec6 q_over_p_;
  std::optional<FiniteTimeDisturbanceObserver> fdo_;
  bool fdo_started_ = false;
  DofSet mask_dofs_ = DofSet::all();  ///< the DOF set of the last tracking error
  Vec6 dof_mask_ = Vec6::Ones();      ///< mask_dofs_.mask(), rebuilt when the set changes
};

/// The `ntsmc` section's gains from a controller's gain values.
NtsmcGains ntsmc_gains(const GainValues& g);

/// The registry entries: "fdo-ntsmc" (sections ntsmc, fdo) and "ntsmc" (section ntsmc).
ControllerType fdo_ntsmc_controller_type();
ControllerType ntsmc_controller_type();

}  // namespace uuvtrack
