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
/// reference does not vary, the disturbance of a scenario run with several controllers. A
/// single run computing its own inputs as it goes is as fast.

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

}  // namespace uuvtrack
