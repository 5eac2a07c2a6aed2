#pragma once
/// The C++ objects behind uuvtrack.Trajectory (reference.cpp), uuvtrack.Scenario and RunData
/// (simulation.cpp), which the io, paper and study parts take as arguments.

#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <vector>

#include "uuvtrack/model/vehicle_model.h"
#include "uuvtrack/reference/trajectory.h"
#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack::python {

/// A geometric reference (immutable, so shared freely between threads and runs).
struct PyTrajectory {
  std::shared_ptr<const Trajectory> trajectory;
};

/// A loaded scenario. The lock serialises evaluation: user expressions (muParser) keep their
/// variable inside, so one scenario must not be evaluated from two threads at once.
struct PyScenario {
  std::shared_ptr<const Scenario> scenario;
  std::shared_ptr<VehicleModel> model;            ///< the plant
  std::shared_ptr<VehicleModel> reference_model;  ///< the model tau_d drives (Eq. 11)
  std::shared_ptr<std::mutex> lock = std::make_shared<std::mutex>();

  explicit PyScenario(Scenario s)
      : scenario(std::make_shared<const Scenario>(std::move(s))),
        model(std::make_shared<VehicleModel>(scenario->vehicle)),
        reference_model(std::make_shared<VehicleModel>(scenario->reference.model)) {}

  DofSet dofs() const { return scenario->dofs(); }

  /// The lock, taken with the GIL held; when another thread has it (running this scenario),
  /// waits with the GIL released so other Python threads go on.
  std::unique_lock<std::mutex> acquire() const {
    std::unique_lock<std::mutex> held(*lock, std::try_to_lock);
    if (!held.owns_lock()) {
      pybind11::gil_scoped_release release;
      held.lock();
    }
    return held;
  }
};

/// One controller's run, with the scenario it ran (for writing it out).
struct PyRun {
  std::shared_ptr<const Scenario> scenario;
  RunResult result;
};

/// The runs' results, in order (simulation.cpp).
std::vector<RunResult> results_of(const std::vector<std::shared_ptr<PyRun>>& runs);

/// The scenario the runs ran in: the one that lists Python controllers too, when the runs
/// were made with some (Scenario.simulate), else `s`'s (simulation.cpp).
const Scenario& scenario_of(const PyScenario& s, const std::vector<std::shared_ptr<PyRun>>& runs);

}  // namespace uuvtrack::python
