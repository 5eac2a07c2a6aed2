#pragma once
/// The shared inputs' tables (shared_inputs.h holds them by pointer): what each holds, how big
/// they get, and how they are made. Private to the library.

#include <cstddef>
#include <memory>
#include <vector>

#include "uuvtrack/reference/trajectory.h"
#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/simulation/shared_inputs.h"
#include "simulation/disturbance_oscillators.h"

namespace uuvtrack {

/// The reference at the loop's instants: control instant k = 0..K, plant instant n = 0..N with
/// N = K substeps; masked to the DOF set.
struct SharedReference {
  std::vector<ReferenceSample> sample;  ///< at control instants
  std::vector<Vec6> nu_d;             ///< Eq. 11 nu_d at control instants (empty for a trajectory)
  std::vector<Vec6> eta_d;            ///< eta_d at plant instants
  std::vector<unsigned char> finite;  ///< at plant instants: the reference state is finite
};

/// delta at plant instant n is delta[2n], at the middle of plant step n delta[2n + 1]; masked.
struct SharedDisturbance {
  std::vector<Vec6> delta;
};

/// Whether a run of these options has fewer than 1e9 plant steps: a table indexed by them
/// (shared inputs, oscillators) is sized by that count, which must not overflow.
bool plant_steps_tabulable(const SimulationOptions& o);
/// The memory that shared inputs of these options take, bytes.
std::size_t shared_inputs_bytes(const SimulationOptions& o, bool reference, bool disturbance);
/// Whether they are small enough to hold (at most 512 MiB): longer runs compute their inputs
/// as they go.
bool shared_inputs_fit(const SimulationOptions& o, bool reference, bool disturbance);

/// The scenario's reference and its disturbance, precomputed.
std::shared_ptr<const SharedReference> make_shared_reference(const Scenario& s);
std::shared_ptr<const SharedDisturbance> make_shared_disturbance(const Scenario& s);
/// The same into `out`, reusing its memory (fresh memory costs page faults: about 3 ms per MB
/// on the CI machine, more than computing delta once).
void fill_shared_disturbance(const Scenario& s, SharedDisturbance& out);
}  // namespace uuvtrack
