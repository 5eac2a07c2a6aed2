#pragma once
/// The inputs of a run that depend on neither the controller nor the plant, computed once and
/// shared, read-only, by every controller of a scenario and by every run of a study whose
/// reference and disturbance do not vary:
/// - the reference: the Eq. 11 model integrated over the horizon (or a trajectory sampled),
///   its sample at every control instant and eta_d at every plant instant;
/// - the disturbance delta(t) at every RK stage time.
///
/// Each value is computed by the loop's own expressions (vehicle_rhs.h) at the loop's own times:
/// a run given shared inputs gives the same bits as one that computes them itself. They take
/// about 200 bytes per plant step; shared_inputs_fit() says whether they are small enough.
/// Sharing pays where a value is read more than once: the reference of a study whose
/// reference does not vary, the disturbance of a scenario run with several controllers. A
/// single run computing its own inputs as it goes is as fast.

#include <cstddef>
#include <memory>
#include <vector>

#include "uuvtrack/simulation/disturbance_oscillators.h"
#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/reference/trajectory.h"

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

/// Any part may be absent (nullptr): the run then computes it itself. Oscillators
/// (disturbance_oscillators.h) serve a run whose delta itself is not shared.
struct SharedInputs {
  std::shared_ptr<const SharedReference> reference;
  std::shared_ptr<const SharedDisturbance> disturbance;
  std::shared_ptr<const SharedOscillators> oscillators;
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
/// Both, when they fit (shared_inputs_fit); otherwise none.
SharedInputs make_shared_inputs(const Scenario& s);

}  // namespace uuvtrack
