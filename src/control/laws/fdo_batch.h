#pragma once
/// FiniteTimeDisturbanceObserver::update for four observers at once, one per lane of a vector of
/// four doubles, DOF by DOF: the arithmetic is ntsmc_law.h's fdo_step, as one observer's, and
/// the cube roots of a DOF take one library call for the four (fractional_powers.h), so that
/// each observer gets exactly the bits of its own update. For NTSMC's batch (ntsmc_batch.h).

#include "uuvtrack/control/laws/fdo.h"
#include "model/run_lanes.h"

namespace uuvtrack {

struct FiniteTimeDisturbanceObserver::Batch {
  /// fdo[l]->update(omega_e[l], input[l], dt) for each lane l with active[l] (omega_e[l] and
  /// input[l] point at six doubles; every lane's are finite: an inactive lane's may be a copy of
  /// an active one's). widest: the AVX2 build where the processor has it, else SSE2's.
  static void update(FiniteTimeDisturbanceObserver* const (&fdo)[kRunLanes],
                     const double* const (&omega_e)[kRunLanes],
                     const double* const (&input)[kRunLanes], const bool (&active)[kRunLanes],
                     double dt, bool widest);
};

}  // namespace uuvtrack
