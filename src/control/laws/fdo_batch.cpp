#include "control/laws/fdo_batch.h"

#include "control/laws/ntsmc_law.h"
#include "model/lane_moves.h"
#include "core/cpu_features.h"
#include "core/fractional_powers.h"

namespace uuvtrack {

namespace {

using Lanes = RunLanes;
using lane_moves::load_lanes;
using lane_moves::six_columns;
using lane_moves::six_rows;
using lane_moves::store_lanes;
using Rows = const double* [kRunLanes];
using OutRows = double* [kRunLanes];

/// The observers' rows, lane by lane.
struct ObserverRows {
  Rows omega_e, input, dof_mask, gain0, gain1, gain2;
  OutRows z0, z1, z2;
};

/// Eq. 17-18 DOF by DOF for the four lanes (FiniteTimeDisturbanceObserver::update's order).
template <bool kShuffle>
[[gnu::always_inline]] inline void observer_lanes(const ObserverRows& r, unsigned dofs, double dt,
                                                  const bool (&keep)[kRunLanes]) {
  Lanes z0[6], z1[6], z2[6], omega_e[6], input[6], dof_mask[6], gain0[6], gain1[6], gain2[6];
  six_columns<kShuffle>(r.z0, z0);
  six_columns<kShuffle>(r.z1, z1);
  six_columns<kShuffle>(r.z2, z2);
  six_columns<kShuffle>(r.omega_e, omega_e);
  six_columns<kShuffle>(r.input, input);
  six_columns<kShuffle>(r.dof_mask, dof_mask);
  six_columns<kShuffle>(r.gain0, gain0);
  six_columns<kShuffle>(r.gain1, gain1);
  six_columns<kShuffle>(r.gain2, gain2);
  for (int d = 0; d < 6; ++d) {
    if (!((dofs >> d) & 1u)) continue;  // no lane observes it: the estimates kept
    const Lanes e0 = z0[d] - omega_e[d];
    double e0_v[kRunLanes], cbrt_e0[kRunLanes];
    store_lanes(e0_v, e0);
    cube_roots_of_four(e0_v, cbrt_e0);
    const FdoEstimates<Lanes> next =
        fdo_step(FdoEstimates<Lanes>{z0[d], z1[d], z2[d]}, e0, load_lanes(cbrt_e0), gain0[d],
                 gain1[d], gain2[d], input[d], dt);
    const auto moves = dof_mask[d] != 0.0;
    z0[d] = moves ? next.z0 : z0[d];
    z1[d] = moves ? next.z1 : z1[d];
    z2[d] = moves ? next.z2 : z2[d];
  }
  six_rows<kShuffle>(z0, r.z0, keep);
  six_rows<kShuffle>(z1, r.z1, keep);
  six_rows<kShuffle>(z2, r.z2, keep);
}

void observer_lanes_sse2(const ObserverRows& r, unsigned dofs, double dt,
                         const bool (&keep)[kRunLanes]) {
  observer_lanes<false>(r, dofs, dt, keep);
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void observer_lanes_avx2(const ObserverRows& r, unsigned dofs,
                                                         double dt,
                                                         const bool (&keep)[kRunLanes]) {
  observer_lanes<true>(r, dofs, dt, keep);
}
#endif

}  // namespace

void FiniteTimeDisturbanceObserver::Batch::update(FiniteTimeDisturbanceObserver* const (&fdo)[kRunLanes],
                                                  const double* const (&omega_e)[kRunLanes],
                                                  const double* const (&input)[kRunLanes],
                                                  const bool (&active)[kRunLanes], double dt,
                                                  bool widest) {
  int src[kRunLanes];
  if (lane_moves::lane_sources(active, src) < 0) return;
  unsigned dofs = 0;
  ObserverRows r;
  for (int l = 0; l < kRunLanes; ++l) {
    FiniteTimeDisturbanceObserver& o = *fdo[src[l]];
    if (active[l])
      for (int d : o.dofs_) dofs |= 1u << d;
    r.omega_e[l] = omega_e[src[l]];
    r.input[l] = input[src[l]];
    r.dof_mask[l] = o.dof_mask_.data();
    r.gain0[l] = o.gain0_.data();
    r.gain1[l] = o.gain1_.data();
    r.gain2[l] = o.gain2_.data();
    r.z0[l] = o.z0_.data();
    r.z1[l] = o.z1_.data();
    r.z2[l] = o.z2_.data();
  }
#if defined(__x86_64__)
  if (widest && processor_has_avx2()) {
    observer_lanes_avx2(r, dofs, dt, active);
  } else
#endif
    observer_lanes_sse2(r, dofs, dt, active);
}

}  // namespace uuvtrack
