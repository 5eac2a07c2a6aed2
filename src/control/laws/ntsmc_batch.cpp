#include "control/laws/ntsmc_batch.h"

#include <stdexcept>

#include "control/laws/fdo_batch.h"
#include "control/laws/ntsmc_law.h"
#include "model/lane_moves.h"
#include "core/cpu_features.h"
#include "core/fractional_powers.h"
#include "model/vehicle_dynamics.h"

namespace uuvtrack {

namespace {

using Lanes = RunLanes;
using lane_moves::attitude_columns;
using lane_moves::lane_sources;
using lane_moves::load_lanes;
using lane_moves::six_columns;
using lane_moves::six_rows;
using lane_moves::store_lanes;
using Rows = const double* [kRunLanes];
using OutRows = double* [kRunLanes];

/// The law's inputs and outputs, lane by lane: each run's six-vectors, and its attitude's
/// sphi, cphi, st, ct, sp, cp (contiguous in Attitude).
struct LawRows {
  Rows eta_e, omega_e, Theta_e, z1, dof_mask, attitude;
  OutRows s, tau_cmd;  ///< s read and written; tau_cmd written
};

/// The observer's input J(eta) M^-1 tau + Theta_e, lane by lane.
struct InputRows {
  Rows Theta_e, tau, attitude;
  OutRows input;
};

/// |x|^y lane by lane for the lanes of a DOF some run has (dof_in_use), else 1 (unused).
[[gnu::always_inline]] inline Lanes powers(Lanes x, const double* y, bool dof_in_use) {
  if (!dof_in_use) return Lanes{} + 1.0;
  double in[kRunLanes], out[kRunLanes];
  store_lanes(in, x);
  abs_powers_of_four(in, y, out);
  return load_lanes(out);
}

/// NtsmcController::compute's law, DOF by DOF for the four lanes.
template <bool kShuffle, typename Gains>
[[gnu::always_inline]] inline void law_lanes(const LawRows& r, const Gains& g,
                                             const VehicleShape& shape,
                                             const VehicleConstants<Lanes>& model, unsigned dofs,
                                             const bool (&keep)[kRunLanes]) {
  Lanes eta_e[6], omega_e[6], Theta_e[6], z1[6], dof_mask[6], s[6], a[6];
  six_columns<kShuffle>(r.eta_e, eta_e);
  six_columns<kShuffle>(r.omega_e, omega_e);
  six_columns<kShuffle>(r.Theta_e, Theta_e);
  six_columns<kShuffle>(r.z1, z1);
  six_columns<kShuffle>(r.dof_mask, dof_mask);
  six_columns<kShuffle>(r.s, s);
  for (int d = 0; d < 6; ++d) {
    const bool in_use = (dofs >> d) & 1u;
    const auto moves = dof_mask[d] != 0.0;
    const Lanes k = load_lanes(g.k[d]);
    const Lanes pow_r = powers(omega_e[d], g.q_over_p[d], in_use);
    s[d] = moves ? ntsmc_surface(eta_e[d], k, omega_e[d], pow_r) : s[d];  // Eq. 19
    const Lanes pow_alpha = powers(s[d], g.alpha[d], in_use);
    const Lanes a_d = ntsmc_acceleration(omega_e[d], pow_r, load_lanes(g.q_over_p[d]), k, z1[d],
                                         Theta_e[d], load_lanes(g.kappa[d]), pow_alpha, s[d]);
    a[d] = moves ? a_d : Lanes{};
  }
  // tau = M J(eta)^-1 a: TrackingError::force_for in the model's operations.
  Lanes j_inv_a[6], tau[6];
  dynamics::J_inv_times(shape, model, attitude_columns<kShuffle>(r.attitude), a, j_inv_a);
  dynamics::M_times(shape, model, j_inv_a, tau);
  six_rows<kShuffle>(s, r.s, keep);
  six_rows<kShuffle>(tau, r.tau_cmd, keep);
}

/// input = J(eta) M^-1 tau + Theta_e: TrackingError::acceleration_of in the model's operations.
template <bool kShuffle>
[[gnu::always_inline]] inline void input_lanes(const InputRows& r, const VehicleShape& shape,
                                               const VehicleConstants<Lanes>& model,
                                               const bool (&keep)[kRunLanes]) {
  Lanes Theta_e[6], tau[6], m_inv_tau[6], input[6];
  six_columns<kShuffle>(r.Theta_e, Theta_e);
  six_columns<kShuffle>(r.tau, tau);
  dynamics::M_inv_times(shape, model, tau, m_inv_tau);
  dynamics::J_times(shape, model, attitude_columns<kShuffle>(r.attitude), m_inv_tau, input);
  for (int i = 0; i < 6; ++i) input[i] = input[i] + Theta_e[i];
  six_rows<kShuffle>(input, r.input, keep);
}

template <typename Gains>
void law_lanes_sse2(const LawRows& r, const Gains& g, const VehicleShape& shape,
                    const VehicleConstants<Lanes>& model, unsigned dofs,
                    const bool (&keep)[kRunLanes]) {
  law_lanes<false>(r, g, shape, model, dofs, keep);
}
void input_lanes_sse2(const InputRows& r, const VehicleShape& shape,
                      const VehicleConstants<Lanes>& model, const bool (&keep)[kRunLanes]) {
  input_lanes<false>(r, shape, model, keep);
}

#if defined(__x86_64__)
template <typename Gains>
__attribute__((target("avx2"))) void law_lanes_avx2(const LawRows& r, const Gains& g,
                                                    const VehicleShape& shape,
                                                    const VehicleConstants<Lanes>& model,
                                                    unsigned dofs, const bool (&keep)[kRunLanes]) {
  law_lanes<true>(r, g, shape, model, dofs, keep);
}
__attribute__((target("avx2"))) void input_lanes_avx2(const InputRows& r,
                                                      const VehicleShape& shape,
                                                      const VehicleConstants<Lanes>& model,
                                                      const bool (&keep)[kRunLanes]) {
  input_lanes<true>(r, shape, model, keep);
}
#endif

const Vec6 kZero = Vec6::Zero();

/// active as kRunLanes flags (the slots past its size: false).
void lane_flags(std::span<const bool> active, bool (&flags)[kRunLanes]) {
  for (int l = 0; l < kRunLanes; ++l)
    flags[l] = static_cast<size_t>(l) < active.size() && active[static_cast<size_t>(l)];
}

}  // namespace

std::unique_ptr<ControllerBatch> NtsmcController::batch(
    std::span<Controller* const> group, std::span<const VehicleModel* const> models) {
  if (!Batch::can_take(group, models)) return one_by_one(group);
  return std::make_unique<Batch>(group, models);
}

bool NtsmcController::Batch::can_take(std::span<Controller* const> group,
                                      std::span<const VehicleModel* const> models) {
  if (group.empty() || group.size() > static_cast<size_t>(kRunLanes) ||
      models.size() != group.size())
    return false;
  bool with_fdo = false;
  for (size_t i = 0; i < group.size(); ++i) {
    const auto* c = dynamic_cast<const NtsmcController*>(group[i]);
    if (c == nullptr || models[i] == nullptr) return false;
    if (i == 0) with_fdo = c->fdo_.has_value();
    if (c->fdo_.has_value() != with_fdo || !(models[i]->shape() == models[0]->shape()))
      return false;
  }
  return true;
}

NtsmcController::Batch::Batch(std::span<Controller* const> group,
                              std::span<const VehicleModel* const> models) {
  if (!can_take(group, models))
    throw std::invalid_argument("NtsmcController::Batch: a group it cannot take");
  const int size = static_cast<int>(group.size());
  shape_ = models[0]->shape();
  for (int lane = 0; lane < kRunLanes; ++lane) {
    const size_t i = static_cast<size_t>(lane < size ? lane : 0);
    auto* c = static_cast<NtsmcController*>(group[i]);
    c_[lane] = c;
    lane_moves::set_lane(model_, lane, models[i]->constants());
    for (int d = 0; d < 6; ++d) {
      g_.k[d][lane] = c->gains_.k[d];
      g_.q_over_p[d][lane] = c->q_over_p_[d];
      g_.alpha[d][lane] = c->gains_.alpha[d];
      g_.kappa[d][lane] = c->gains_.kappa[d];
    }
  }
}

void NtsmcController::Batch::compute(std::span<const TrackingError* const> errors,
                                     std::span<Vec6* const> tau_cmd,
                                     std::span<const bool> active_slots) {
  bool active[kRunLanes];
  lane_flags(active_slots, active);
  int src[kRunLanes];
  if (lane_sources(active, src) < 0) return;
  unsigned dofs = 0;
  LawRows r;
  for (int l = 0; l < kRunLanes; ++l) {
    NtsmcController& c = *c_[src[l]];
    const TrackingError& e = *errors[static_cast<size_t>(src[l])];
    if (active[l]) {  // what compute does first: the observer's start, the DOF set's mask
      if (c.fdo_ && !c.fdo_started_) {
        c.fdo_->reset(e.omega_e, e.dofs);
        c.fdo_started_ = true;
      }
      if (!(e.dofs == c.mask_dofs_)) {
        c.mask_dofs_ = e.dofs;
        c.dof_mask_ = e.dofs.mask();
      }
      for (int d : e.dofs) dofs |= 1u << d;
    }
    r.eta_e[l] = e.eta_e.data();
    r.omega_e[l] = e.omega_e.data();
    r.Theta_e[l] = e.Theta_e.data();
    r.z1[l] = c.fdo_ ? c.fdo_->z1().data() : kZero.data();
    r.dof_mask[l] = c.dof_mask_.data();
    r.attitude[l] = &e.attitude.sphi;
    r.s[l] = c.s_.data();
    r.tau_cmd[l] = tau_cmd[static_cast<size_t>(src[l])]->data();
  }
#if defined(__x86_64__)
  if (widest_ && processor_has_avx2()) {
    law_lanes_avx2(r, g_, shape_, model_, dofs, active);
  } else
#endif
    law_lanes_sse2(r, g_, shape_, model_, dofs, active);
}

void NtsmcController::Batch::applied(std::span<const TrackingError* const> errors,
                                     std::span<const Vec6* const> tau,
                                     std::span<const bool> active_slots, double dt) {
  bool active[kRunLanes];
  lane_flags(active_slots, active);
  int src[kRunLanes];
  if (lane_sources(active, src) < 0 || !c_[src[0]]->fdo_) return;
  Vec6 input[kRunLanes];
  InputRows r;
  FiniteTimeDisturbanceObserver* fdo[kRunLanes];
  const double* omega_e[kRunLanes];
  const double* input_rows[kRunLanes];
  for (int l = 0; l < kRunLanes; ++l) {
    const TrackingError& e = *errors[static_cast<size_t>(src[l])];
    r.Theta_e[l] = e.Theta_e.data();
    r.tau[l] = tau[static_cast<size_t>(src[l])]->data();
    r.attitude[l] = &e.attitude.sphi;
    r.input[l] = input[src[l]].data();
    fdo[l] = &*c_[src[l]]->fdo_;
    omega_e[l] = e.omega_e.data();
    input_rows[l] = input[src[l]].data();
  }
#if defined(__x86_64__)
  if (widest_ && processor_has_avx2()) {
    input_lanes_avx2(r, shape_, model_, active);
  } else
#endif
    input_lanes_sse2(r, shape_, model_, active);
  FiniteTimeDisturbanceObserver::Batch::update(fdo, omega_e, input_rows, active, dt, widest_);
}

}  // namespace uuvtrack
