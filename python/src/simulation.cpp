// The simulation block in Python: uuvtrack.Scenario (a loaded, validated scenario; its runs
// with Scenario.simulate) and RunData (one controller's run as the library returns it).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arrays.h"
#include "bindings.h"
#include "controller_object.h"
#include "python_controller.h"
#include "scenario_objects.h"
#include "uuvtrack/core/names.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/simulation/shared_inputs.h"
#include "uuvtrack/simulation/simulation.h"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace py::literals;

namespace uuvtrack::python {

namespace {

std::vector<ControllerConfig> selected_controllers(
    const Scenario& s, const std::optional<std::vector<std::string>>& names) {
  if (!names) return s.controllers;
  std::vector<ControllerConfig> out;
  for (const std::string& name : *names) {
    const ControllerConfig* c = s.find_controller(name);
    if (!c) {
      std::string known;
      for (const ControllerConfig& k : s.controllers) known += (known.empty() ? "" : ", ") + k.name;
      throw py::value_error("controllers: '" + name + "': no such controller in " + s.file +
                            ": expected one of: " + known);
    }
    out.push_back(*c);
  }
  return out;
}

/// An (n, width) float64 array whose row i is row(log[i], p) filling `width` numbers at p.
template <typename Fill>
py::array_t<double> log_block(const std::vector<LogRow>& log, py::ssize_t width, Fill fill) {
  const py::ssize_t n = static_cast<py::ssize_t>(log.size());
  py::array_t<double> a({n, width});
  double* p = a.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) fill(log[static_cast<size_t>(i)], p + i * width);
  return a;
}

/// The log of a run as numpy arrays: t (n,) and (n, N) for every vector column, N the run's
/// DOF set's size (columns in the order of its DOFs); and the real plant's groups its CSV has
/// (log_columns): f (n, thrusters) and residual (n, N) with thrusters, v_c (n, 3) with a
/// current, eta_m and nu_m (n, N) with sensors that are not ideal.
py::dict log_arrays(const PyRun& run) {
  const RunResult& r = run.result;
  const LogColumns columns = log_columns(*run.scenario, r);
  const py::ssize_t n = static_cast<py::ssize_t>(r.log.size());
  const DofSet dofs = r.dofs;
  const int width = dofs.size();
  py::array_t<double> t(n);
  double* tp = t.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) tp[i] = r.log[static_cast<size_t>(i)].t;
  py::dict out;
  out["t"] = t;
  const auto dof_block = [&](Vec6 LogRow::*member) {
    return log_block(r.log, width, [&](const LogRow& row, double* p) {
      for (int k = 0; k < width; ++k) p[k] = (row.*member)[dofs[k]];
    });
  };
  const std::vector<std::pair<const char*, Vec6 LogRow::*>> fields{
      {"eta", &LogRow::eta},     {"eta_d", &LogRow::eta_d},
      {"nu", &LogRow::nu},       {"nu_d", &LogRow::nu_d},
      {"eta_e", &LogRow::eta_e}, {"omega_e", &LogRow::omega_e},
      {"tau", &LogRow::tau},     {"tau_cmd", &LogRow::tau_cmd},
      {"delta", &LogRow::delta}, {"delta_true", &LogRow::delta_true}, {"z1", &LogRow::z1},
      {"s", &LogRow::s}};
  for (const auto& [name, member] : fields) out[name] = dof_block(member);
  if (columns.thrusters) {
    const auto thrusters = static_cast<py::ssize_t>(run.scenario->vehicle.thrusters.size());
    out["f"] = log_block(r.log, thrusters, [&](const LogRow& row, double* p) {
      for (py::ssize_t k = 0; k < thrusters; ++k) p[k] = k < row.f.size() ? row.f[k] : NAN;
    });
    out["residual"] = dof_block(&LogRow::residual);
  }
  if (columns.current)
    out["v_c"] = log_block(r.log, 3, [](const LogRow& row, double* p) {
      for (int k = 0; k < 3; ++k) p[k] = row.v_c[k];
    });
  if (columns.pose_measured) out["eta_m"] = dof_block(&LogRow::eta_m);
  if (columns.velocity_measured) out["nu_m"] = dof_block(&LogRow::nu_m);
  return out;
}

/// The run's CSV as a table: (column names, (n, columns) float64 array), the CSV's values.
py::tuple log_table(const PyRun& run) {
  const LogColumns columns = log_columns(*run.scenario, run.result);
  const auto width = static_cast<py::ssize_t>(columns.names.size());
  std::vector<double> values;
  const RunResult& r = run.result;
  py::array_t<double> table = log_block(r.log, width, [&](const LogRow& row, double* p) {
    const size_t i = static_cast<size_t>(&row - r.log.data());  // the row's index
    log_row_values(row, columns, values, i < r.auv_log.size() ? &r.auv_log[i] : nullptr);
    std::copy(values.begin(), values.end(), p);
  });
  return py::make_tuple(columns.names, table);
}

/// The thrusters' names, as the CSV's f_* columns name them (their number when unnamed).
py::list thruster_names(const PyRun& run) {
  py::list out;
  const auto& thrusters = run.scenario->vehicle.thrusters;
  for (size_t i = 0; i < thrusters.size(); ++i)
    out.append(thrusters[i].name.empty() ? std::to_string(i + 1) : thrusters[i].name);
  return out;
}

/// simulate() that Ctrl-C can stop: called with the GIL released, it takes the GIL back every
/// few thousand plant steps to run Python's signal handlers (PyErr_CheckSignals); an exception
/// they raise (KeyboardInterrupt) ends the run and propagates, and nothing of the run is kept.
RunResult simulate_interruptibly(const Scenario& scenario, const ControllerConfig& controller,
                                 const SharedInputs& shared = {},
                                 std::unique_ptr<Controller> custom = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  Simulation sim = custom ? Simulation(scenario, controller, std::move(custom), 0, shared)
                          : Simulation(scenario, controller, 0, shared);
  const long every = std::max(1L, 4096L / std::max(1, scenario.simulation.substeps()));
  for (long k = 1; sim.step(); ++k) {
    if (k % every != 0) continue;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  RunResult r = sim.take_result();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

/// Scenario.simulate: its controllers (or those named, in that order) one after the other,
/// then the Python controllers of `custom` ((name, object) pairs), with the GIL released.
std::vector<std::shared_ptr<PyRun>> simulate_scenario(
    const PyScenario& s, const std::optional<std::vector<std::string>>& names,
    const std::vector<std::pair<std::string, py::object>>& custom) {
  std::vector<ControllerConfig> configs = names || custom.empty()
                                              ? selected_controllers(*s.scenario, names)
                                              : std::vector<ControllerConfig>{};
  // Python controllers run in a copy of the scenario that lists them (type "python",
  // the scenario's vehicle as their model), so that their results are written as
  // the built-in ones are.
  std::shared_ptr<const Scenario> scenario = s.scenario;
  if (!custom.empty()) {
    auto extended = std::make_shared<Scenario>(*s.scenario);
    for (const auto& [name, object] : custom) {
      require_identifier(name, "controller name");
      if (extended->find_controller(name))
        throw py::value_error("controllers['" + name + "']: the scenario has a controller " +
                              "of that name already: choose another name");
      require_python_controller(name, object);
      ControllerConfig c;
      c.name = name;
      c.type = "python";
      c.model = s.scenario->vehicle;
      c.model_description = "the plant's vehicle (a Python controller: " + type_name(object) + ")";
      extended->controllers.push_back(c);
    }
    scenario = extended;
  }
  std::vector<std::shared_ptr<PyRun>> runs;
  {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(*s.lock);
    // The reference and disturbance once for all controllers (shared_inputs.h)
    const SharedInputs shared =
        shared_inputs_for_controllers(*scenario, configs.size() + custom.size());
    for (const ControllerConfig& c : configs)
      runs.push_back(
          std::make_shared<PyRun>(PyRun{scenario, simulate_interruptibly(*scenario, c, shared)}));
    for (const auto& [name, object] : custom) {
      const ControllerConfig& c = *scenario->find_controller(name);
      std::unique_ptr<Controller> law;
      {
        py::gil_scoped_acquire gil;
        law = std::make_unique<PythonObjectController>(object, name,
                                                       std::make_shared<VehicleModel>(c.model));
      }
      runs.push_back(std::make_shared<PyRun>(
          PyRun{scenario, simulate_interruptibly(*scenario, c, shared, std::move(law))}));
    }
  }
  return runs;
}

using ScenarioClass = py::class_<PyScenario>;

/// Scenario: its loaders and what it describes (files, vehicles, DOFs, reference).
ScenarioClass bind_scenario_class(py::module_& m) {
  ScenarioClass scenario(m, "Scenario", R"doc(
A loaded, validated scenario: vehicle, time steps, initial states, reference input tau_d(t),
disturbance delta(t), actuator limits and the controllers to compare. Make one with
uuvtrack.load_scenario() (a path, YAML text or a dict) or Scenario.paper(n). Vectors have the
length N of its vehicle's DOF set (`dofs`).)doc");
  scenario
      .def_static(
          "from_file", [](const fs::path& path) { return PyScenario(load_scenario_file(path)); },
          "path"_a,
          "Loads a scenario file; its `vehicle:` path is relative to the file's folder. "
          "InputError (a ValueError) says what is wrong.")
      .def_static(
          "from_text",
          [](const std::string& text, const std::string& origin, const fs::path& base_dir) {
            return PyScenario(load_scenario_text(text, origin, base_dir));
          },
          "text"_a, "origin"_a = "<string>", "base_dir"_a = fs::path("."),
          "A scenario from YAML (or JSON) text; origin names it in messages and outputs, relative "
          "vehicle paths are resolved against base_dir.")
      .def_static(
          "paper", [](int n) { return PyScenario(builtin_paper_scenario(n)); }, "condition"_a,
          "The paper's condition 1, 2 or 3 from the built-in scenario files.")
      .def_property_readonly(
          "name", [](const PyScenario& s) { return s.scenario->name; }, "The scenario's name.")
      .def_property_readonly(
          "description", [](const PyScenario& s) { return s.scenario->description; },
          "Its description.")
      .def_property_readonly(
          "file", [](const PyScenario& s) { return s.scenario->file; },
          "Where it was loaded from ('<string>' / '<dict>' for text).")
      .def_property_readonly(
          "vehicle_file", [](const PyScenario& s) { return s.scenario->vehicle_file; },
          "Where its vehicle was loaded from.")
      .def_property_readonly(
          "source_text", [](const PyScenario& s) { return s.scenario->source_text; },
          "The text it was loaded from (copied to scenario.yaml in output folders).")
      .def_property_readonly(
          "vehicle", [](const PyScenario& s) { return s.model; },
          "Its VehicleModel: the plant, the truth the controllers do not see.")
      .def_property_readonly(
          "reference_vehicle", [](const PyScenario& s) { return s.reference_model; },
          "The VehicleModel tau_d drives in the Eq. 11 reference: the scenario's vehicle as "
          "written, or its `reference: vehicle:`.")
      .def_property_readonly(
          "dofs", [](const PyScenario& s) { return dof_name_list(s.dofs()); },
          "The pose names of its vehicle's DOF set: the meaning of every vector's components.")
      .def_property_readonly(
          "trajectory",
          [](const PyScenario& s) -> std::optional<PyTrajectory> {
            if (!s.scenario->reference.trajectory) return std::nullopt;
            return PyTrajectory{s.scenario->reference.trajectory};
          },
          "Its geometric reference (a Trajectory), or None for the paper's Eq. 11 reference "
          "(tau_d driving reference_vehicle from eta_d0, nu_d0).");
  return scenario;
}

/// Scenario's time steps, initial states, limits and controller names.
void bind_scenario_settings(ScenarioClass& scenario) {
  scenario
      .def_property_readonly(
          "velocity_dofs",
          [](const PyScenario& s) { return dof_name_list(s.dofs(), kVelocityNames); },
          "The body-velocity names of its DOF set, e.g. ['u', 'v', 'w', 'q', 'r'].")
      .def_property_readonly(
          "horizon_s", [](const PyScenario& s) { return s.scenario->simulation.horizon_s; },
          "T, s.")
      .def_property_readonly(
          "plant_step_s", [](const PyScenario& s) { return s.scenario->simulation.plant_step_s; },
          "RK4 step of plant and reference, s.")
      .def_property_readonly(
          "control_period_s",
          [](const PyScenario& s) { return s.scenario->simulation.control_period_s; },
          "Controller sample time, s (a whole multiple of the plant step).")
      .def_property_readonly(
          "substeps", [](const PyScenario& s) { return s.scenario->simulation.substeps(); },
          "Plant steps per control period.")
      .def_property_readonly(
          "control_steps",
          [](const PyScenario& s) { return s.scenario->simulation.control_steps(); },
          "Number of control periods in the horizon.")
      .def_property_readonly(
          "log_decimation",
          [](const PyScenario& s) { return s.scenario->simulation.log_decimation; },
          "A log row every this many control periods.")
      .def_property_readonly(
          "settling_time_s",
          [](const PyScenario& s) { return s.scenario->simulation.settling_time_s; },
          "max |error| is taken after this time, s.")
      .def_property_readonly(
          "eta0", [](const PyScenario& s) { return to_array(s.scenario->initial.eta, s.dofs()); },
          "Initial pose, (N,).")
      .def_property_readonly(
          "nu0", [](const PyScenario& s) { return to_array(s.scenario->initial.nu, s.dofs()); },
          "Initial body velocity, (N,).")
      .def_property_readonly(
          "eta_d0",
          [](const PyScenario& s) { return to_array(s.scenario->initial.eta_d, s.dofs()); },
          "Initial desired pose, (N,).")
      .def_property_readonly(
          "nu_d0", [](const PyScenario& s) { return to_array(s.scenario->initial.nu_d, s.dofs()); },
          "Initial desired body velocity, (N,).")
      .def_property_readonly(
          "tau_max",
          [](const PyScenario& s) -> py::object {
            if (!s.scenario->tau_max) return py::none();
            return to_array(*s.scenario->tau_max, s.dofs());
          },
          "Actuator limits |tau_i| <= tau_max_i, (N,), or None.")
      .def_property_readonly(
          "controller_names",
          [](const PyScenario& s) {
            std::vector<std::string> names;
            for (const ControllerConfig& c : s.scenario->controllers) names.push_back(c.name);
            return names;
          },
          "The names of its controllers, in order.");
}

/// Scenario's controllers, its inputs at a time, its runs, and its text forms.
void bind_scenario_runs(ScenarioClass& scenario) {
  scenario
      .def(
          "controller",
          [](const PyScenario& s, const std::string& name) {
            const ControllerConfig* c = s.scenario->find_controller(name);
            if (!c)
              selected_controllers(*s.scenario,
                                   std::vector<std::string>{name});  // throws the message
            return make_py_controller(*c, std::make_shared<VehicleModel>(c->model),
                                      s.scenario->simulation.control_period_s, s.reference_model);
          },
          "name"_a,
          "A new controller object of its type's class (FdoNtsmc for 'fdo-ntsmc', ...) with "
          "this scenario controller's "
          "gains, its own nominal model (its `model:` entry; by default the plant's vehicle), "
          "the scenario's control period, and the scenario's reference vehicle for Eq. 11 "
          "references (reference_model).")
      .def(
          "tau_d",
          [](const PyScenario& s, Real t) {
            const double tt = scalar_arg(t, "t");
            const auto lock = s.acquire();
            return to_array(s.scenario->reference.tau_d(tt), s.dofs());
          },
          "t"_a, "The reference input tau_d(t) of Eq. 11, (N,), N and N m.")
      .def(
          "delta",
          [](const PyScenario& s, Real t) {
            const double tt = scalar_arg(t, "t");
            const auto lock = s.acquire();
            return to_array(s.scenario->disturbance(tt), s.dofs());
          },
          "t"_a,
          "The disturbance delta(t) incl. step windows, (N,), m/s^2 and rad/s^2 (inertial frame).")
      .def("simulate", &simulate_scenario, "controllers"_a = py::none(),
           "custom"_a = std::vector<std::pair<std::string, py::object>>{},
           "Runs its controllers (or those named, in that order) one after the other, as `uuvtrack "
           "run` does, then the Python controllers of `custom` ((name, object) pairs; with custom "
           "and controllers None, only those); returns a list of RunData. The GIL is released "
           "while the C++ controllers run.")
      .def("__repr__",
           [](const PyScenario& s) {
             std::string names;
             for (const ControllerConfig& c : s.scenario->controllers)
               names += (names.empty() ? "" : ", ") + c.name;
             return "<Scenario '" + s.scenario->name + "' (" + s.scenario->file + "), vehicle '" +
                    s.scenario->vehicle.name + "', T = " +
                    py::repr(py::float_(s.scenario->simulation.horizon_s)).cast<std::string>() +
                    " s, controllers " + names + ">";
           })
      .def(
          "info_json", [](const PyScenario& s) { return metrics_json(*s.scenario, {}); },
          "metrics.json for no results: its 'scenario' entry is the scenario as run.");
}

void bind_run_data(py::module_& m) {
  py::class_<PyRun, std::shared_ptr<PyRun>>(
      m, "RunData", "One controller's run as the library returns it (use uuvtrack.RunResult).")
      .def_property_readonly(
          "controller", [](const PyRun& r) { return r.result.controller; },
          "The controller's name.")
      .def_property_readonly(
          "status",
          [](const PyRun& r) { return r.result.status == RunStatus::Ok ? "ok" : "diverged"; },
          "'ok' or 'diverged'.")
      .def_property_readonly(
          "diverged_at_s",
          [](const PyRun& r) -> std::optional<double> {
            if (r.result.status == RunStatus::Ok) return std::nullopt;
            return r.result.diverged_at_s;
          },
          "When it diverged (s), or None.")
      .def_property_readonly(
          "divergence_cause",
          [](const PyRun& r) -> std::optional<std::string> {
            if (r.result.status == RunStatus::Ok) return std::nullopt;
            return r.result.divergence_cause;
          },
          "Why it diverged, or None.")
      .def_property_readonly(
          "wall_time_s", [](const PyRun& r) { return r.result.wall_time_s; },
          "How long the run took, s.")
      .def_property_readonly(
          "dofs", [](const PyRun& r) { return dof_name_list(r.result.dofs); },
          "The pose names of the run's DOF set: the columns of its (n, N) log arrays.")
      .def_property_readonly(
          "velocity_dofs",
          [](const PyRun& r) { return dof_name_list(r.result.dofs, kVelocityNames); },
          "The body-velocity names of its DOF set (the columns of nu and nu_d).")
      .def("log", &log_arrays,
           "The logged samples as numpy arrays: t (n,) and eta, eta_d, nu, nu_d, eta_e, omega_e, "
           "tau, tau_cmd, delta, z1, s (n, N), N the DOF set's size (columns as in dofs); with a "
           "real plant also f (n, thrusters), residual (n, N), v_c (n, 3), eta_m, nu_m (n, N), "
           "as its CSV has them.")
      .def(
          "measurements_csv",
          [](const PyRun& r) -> py::object {
            if (!r.scenario->estimator) return py::none();
            return py::str(measurements_csv(*r.scenario, r.result));
          },
          "The text of the run's NAME.measurements.csv (with an estimator), else None.")
      .def("table", &log_table,
           "(names, values): the run's CSV columns and an (n, columns) float64 array of them.")
      .def_property_readonly("thruster_names", &thruster_names,
                             "The thrusters' names (the columns of f), [] without thrusters.");
}

}  // namespace

std::vector<RunResult> results_of(const std::vector<std::shared_ptr<PyRun>>& runs) {
  std::vector<RunResult> out;
  out.reserve(runs.size());
  for (const auto& r : runs) out.push_back(r->result);
  return out;
}

/// The scenario the runs ran in: the one that lists Python controllers too, when the runs
/// were made with some (Scenario.simulate), else `s`'s.
const Scenario& scenario_of(const PyScenario& s, const std::vector<std::shared_ptr<PyRun>>& runs) {
  for (const std::shared_ptr<PyRun>& r : runs)
    if (r->scenario->controllers.size() > s.scenario->controllers.size()) return *r->scenario;
  return *s.scenario;
}

void bind_simulation(py::module_& m) {
  bind_run_data(m);  // first: Scenario.simulate's signature names it
  ScenarioClass scenario = bind_scenario_class(m);
  bind_scenario_settings(scenario);
  bind_scenario_runs(scenario);
}

}  // namespace uuvtrack::python
