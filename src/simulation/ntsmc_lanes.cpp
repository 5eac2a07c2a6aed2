#include "simulation/ntsmc_lanes.h"

#include <stdexcept>

#include "simulation/lane_moves.h"
#include "core/cpu_features.h"
#include "core/fractional_powers.h"
#include "control/laws/ntsmc_law.h"
#include "model/vehicle_dynamics.h"

namespace uuvtrack {

namespace {

using Lanes = RunLanes;
using lane_moves::lane_sources;
using lane_moves::load_lanes;
using lane_moves::attitude_columns;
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

/// The observer's, lane by lane.
struct ObserverRows {
  Rows omega_e, Theta_e, tau, dof_mask, attitude;
  OutRows z0, z1, z2;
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
template <bool kShuffle>
[[gnu::always_inline]] inline void law_lanes(const LawRows& r, const NtsmcLaneGains& g,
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

/// FiniteTimeDisturbanceObserver::update, DOF by DOF for the four lanes.
template <bool kShuffle>
[[gnu::always_inline]] inline void observer_lanes(const ObserverRows& r, const NtsmcLaneGains& g,
                                                  const VehicleShape& shape,
                                                  const VehicleConstants<Lanes>& model,
                                                  unsigned dofs, double dt,
                                                  const bool (&keep)[kRunLanes]) {
  Lanes z0[6], z1[6], z2[6], omega_e[6], Theta_e[6], tau[6], dof_mask[6];
  six_columns<kShuffle>(r.z0, z0);
  six_columns<kShuffle>(r.z1, z1);
  six_columns<kShuffle>(r.z2, z2);
  six_columns<kShuffle>(r.omega_e, omega_e);
  six_columns<kShuffle>(r.Theta_e, Theta_e);
  six_columns<kShuffle>(r.tau, tau);
  six_columns<kShuffle>(r.dof_mask, dof_mask);
  // input = J(eta) M^-1 tau + Theta_e: TrackingError::acceleration_of in the model's operations.
  Lanes m_inv_tau[6], input[6];
  dynamics::M_inv_times(shape, model, tau, m_inv_tau);
  dynamics::J_times(shape, model, attitude_columns<kShuffle>(r.attitude), m_inv_tau, input);
  for (int i = 0; i < 6; ++i) input[i] = input[i] + Theta_e[i];
  for (int d = 0; d < 6; ++d) {
    if (!((dofs >> d) & 1u)) continue;  // no lane observes it: the estimates kept
    const Lanes e0 = z0[d] - omega_e[d];
    double e0_v[kRunLanes], cbrt_e0[kRunLanes];
    store_lanes(e0_v, e0);
    cube_roots_of_four(e0_v, cbrt_e0);
    const FdoEstimates<Lanes> next = fdo_step(
        FdoEstimates<Lanes>{z0[d], z1[d], z2[d]}, e0, load_lanes(cbrt_e0), load_lanes(g.gain0[d]),
        load_lanes(g.gain1[d]), load_lanes(g.gain2[d]), input[d], dt);
    const auto moves = dof_mask[d] != 0.0;
    z0[d] = moves ? next.z0 : z0[d];
    z1[d] = moves ? next.z1 : z1[d];
    z2[d] = moves ? next.z2 : z2[d];
  }
  six_rows<kShuffle>(z0, r.z0, keep);
  six_rows<kShuffle>(z1, r.z1, keep);
  six_rows<kShuffle>(z2, r.z2, keep);
}

void law_lanes_sse2(const LawRows& r, const NtsmcLaneGains& g, const VehicleShape& shape,
                    const VehicleConstants<Lanes>& model, unsigned dofs,
                    const bool (&keep)[kRunLanes]) {
  law_lanes<false>(r, g, shape, model, dofs, keep);
}
void observer_lanes_sse2(const ObserverRows& r, const NtsmcLaneGains& g, const VehicleShape& shape,
                         const VehicleConstants<Lanes>& model, unsigned dofs, double dt,
                         const bool (&keep)[kRunLanes]) {
  observer_lanes<false>(r, g, shape, model, dofs, dt, keep);
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void law_lanes_avx2(const LawRows& r, const NtsmcLaneGains& g,
                                                    const VehicleShape& shape,
                                                    const VehicleConstants<Lanes>& model,
                                                    unsigned dofs, const bool (&keep)[kRunLanes]) {
  law_lanes<true>(r, g, shape, model, dofs, keep);
}
__attribute__((target("avx2"))) void observer_lanes_avx2(const ObserverRows& r,
                                                         const NtsmcLaneGains& g,
                                                         const VehicleShape& shape,
                                                         const VehicleConstants<Lanes>& model,
                                                         unsigned dofs, double dt,
                                                         const bool (&keep)[kRunLanes]) {
  observer_lanes<true>(r, g, shape, model, dofs, dt, keep);
}
#endif

const Vec6 kZero = Vec6::Zero();

}  // namespace

bool NtsmcLanes::can_share(const std::vector<Controller*>& controllers) {
  if (controllers.empty() || controllers.size() > static_cast<size_t>(kRunLanes)) return false;
  bool with_fdo = false;
  for (size_t i = 0; i < controllers.size(); ++i) {
    const auto* c = dynamic_cast<const NtsmcController*>(controllers[i]);
    if (c == nullptr) return false;
    if (i == 0) with_fdo = c->fdo_.has_value();
    if (c->fdo_.has_value() != with_fdo) return false;
  }
  return true;
}

void NtsmcLanes::set_controller(int lane, NtsmcController* c, const VehicleModel& model) {
  if (lane < 0 || lane >= kRunLanes) throw std::invalid_argument("NtsmcLanes: no such lane");
  if (lane > 0 && !(model.shape() == shape_))
    throw std::invalid_argument("NtsmcLanes: the controller's model is not of lane 0's shape");
  shape_ = model.shape();
  lane_moves::set_lane(model_, lane, model.constants());
  c_[lane] = c;
  for (int d = 0; d < 6; ++d) {
    g_.k[d][lane] = c->gains_.k[d];
    g_.q_over_p[d][lane] = c->q_over_p_[d];
    g_.alpha[d][lane] = c->gains_.alpha[d];
    g_.kappa[d][lane] = c->gains_.kappa[d];
    if (c->fdo_) {
      g_.gain0[d][lane] = c->fdo_->gain0_[d];
      g_.gain1[d][lane] = c->fdo_->gain1_[d];
      g_.gain2[d][lane] = c->fdo_->gain2_[d];
    }
  }
}

void NtsmcLanes::compute(ControlPeriod (&p)[kRunLanes], const bool (&active)[kRunLanes]) {
  int src[kRunLanes];
  if (lane_sources(active, src) < 0) return;
  unsigned dofs = 0;
  LawRows r;
  for (int l = 0; l < kRunLanes; ++l) {
    NtsmcController& c = *c_[src[l]];
    const TrackingError& e = p[src[l]].e;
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
    r.z1[l] = c.fdo_ ? c.fdo_->z1_.data() : kZero.data();
    r.dof_mask[l] = c.dof_mask_.data();
    r.attitude[l] = &e.attitude.sphi;
    r.s[l] = c.s_.data();
    r.tau_cmd[l] = p[l].tau_cmd.data();
  }
#if defined(__x86_64__)
  if (widest_ && processor_has_avx2()) {
    law_lanes_avx2(r, g_, shape_, model_, dofs, active);
  } else
#endif
    law_lanes_sse2(r, g_, shape_, model_, dofs, active);
}

void NtsmcLanes::applied(const ControlPeriod (&p)[kRunLanes], const bool (&active)[kRunLanes],
                         double dt) {
  int src[kRunLanes];
  if (lane_sources(active, src) < 0 || !c_[src[0]]->fdo_) return;
  unsigned dofs = 0;
  ObserverRows r;
  for (int l = 0; l < kRunLanes; ++l) {
    FiniteTimeDisturbanceObserver& fdo = *c_[src[l]]->fdo_;
    if (active[l])
      for (int d : fdo.dofs_) dofs |= 1u << d;
    const TrackingError& e = p[src[l]].e;
    r.omega_e[l] = e.omega_e.data();
    r.Theta_e[l] = e.Theta_e.data();
    r.tau[l] = p[src[l]].tau.data();
    r.attitude[l] = &e.attitude.sphi;
    r.dof_mask[l] = fdo.dof_mask_.data();
    r.z0[l] = fdo.z0_.data();
    r.z1[l] = fdo.z1_.data();
    r.z2[l] = fdo.z2_.data();
  }
#if defined(__x86_64__)
  if (widest_ && processor_has_avx2()) {
    observer_lanes_avx2(r, g_, shape_, model_, dofs, dt, active);
  } else
#endif
    observer_lanes_sse2(r, g_, shape_, model_, dofs, dt, active);
}

}  // namespace uuvtrack
