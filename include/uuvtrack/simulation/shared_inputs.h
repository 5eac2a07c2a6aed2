#pragma once
/// The inputs of a run that depend on neither the controller nor the plant, computed once and
/// shared, read-only, by every controller of a scenario and by every run of a study whose
/// reference and disturbance do not vary:
/// - the reference: the Eq. 11 model integrated over the horizon (or a trajectory sampled),
///   its sample at every control instant and eta_d at every plant instant;
/// - the disturbance delta(t) at every RK stage time.
///
/// Each value is computed by the loop's own expressions (the loop's own code) at the loop's own times:
/// a run given shared inputs gives the same bits as one that computes them itself. They take
/// about 200 bytes per plant step; make_shared_inputs gives none when they would take over
/// 512 MiB.
/// Sharing pays where a value is read more than once: the reference of a study whose
/// reference does not vary, the reference and disturbance of a scenario run with several
/// controllers. A single run computes its own inputs as it goes, faster: a table read once
/// costs its fresh memory's page faults (about 60 ms of CPU for the paper's 60 s at 1 ms).

#include <cstddef>
#include <memory>

#include "uuvtrack/simulation/scenario.h"

namespace uuvtrack {

// The tables themselves are the library's own (src/simulation/shared_input_tables.h): a
// caller holds them, and hands them to the runs, by these pointers.
struct SharedReference;
struct SharedDisturbance;
struct SharedOscillators;

/// Any part may be absent (nullptr): the run then computes it itself. Oscillators
/// serve a run whose delta itself is not shared.
struct SharedInputs {
  std::shared_ptr<const SharedReference> reference;
  std::shared_ptr<const SharedDisturbance> disturbance;
  std::shared_ptr<const SharedOscillators> oscillators;
};

/// Both, when they fit (shared_inputs_fit); otherwise none.
SharedInputs make_shared_inputs(const Scenario& s);

/// What the runs of `controllers` controllers on the scenario `s` share, computed once for all
/// of them (`uuvtrack run` and `paper`, Python's Scenario.simulate): make_shared_inputs(s) for
/// two or more, none for one (it computes its inputs as it goes).
SharedInputs shared_inputs_for_controllers(const Scenario& s, std::size_t controllers);

}  // namespace uuvtrack
