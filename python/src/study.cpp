// The study block in Python: run_study and tune, the engines of uuvtrack.study()
// (python/uuvtrack/studies.py) and uuvtrack.tune() (python/uuvtrack/tuning.py). The GIL is
// released while they run. A study's C++ controllers run on `jobs` workers; the calling thread
// runs its Python controllers (one run after another) and checks for signals and reports
// progress before each of their runs and every 50 ms while it waits, so Ctrl-C stops it (the
// runs in progress are written, the folder can be resumed) and raises KeyboardInterrupt; tuning
// checks for signals between simulations.

#include <fmt/format.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bindings.h"
#include "controller_object.h"
#include "python_controller.h"
#include "scenario_objects.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/names.h"
#include "uuvtrack/io/key_path.h"
#include "uuvtrack/io/scenario_tree.h"
#include "uuvtrack/study/study_file.h"
#include "uuvtrack/study/study_output.h"
#include "uuvtrack/study/study_runner.h"
#include "uuvtrack/study/tuner.h"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace pybind11::literals;

namespace uuvtrack::python {

namespace {

/// tune(): one controller of the scenario tuned as `uuvtrack tune` tunes it; the result as a
/// dict (see uuvtrack.tune).
py::dict tune_scenario_checked(const PyScenario& s, const std::string& name,
                               const std::string& objective,
                               std::optional<std::vector<double>> weights, double effort,
                               double chattering, int budget, unsigned seed, bool per_dof);

/// tune(): with `horizon`, on the scenario with that horizon (see tune_scenario_checked).
py::dict tune_scenario(const PyScenario& s, const std::string& name, const std::string& objective,
                       std::optional<std::vector<double>> weights, double effort, double chattering,
                       int budget, unsigned seed, bool per_dof, std::optional<double> horizon) {
  // As the CLI's --horizon: the scenario again with `simulation.horizon` set, so that its own
  // checks of a horizon (steps, log size) apply. Its vehicle is inlined in the tree already.
  std::optional<PyScenario> with_horizon;
  if (horizon) {
    const Scenario& base = *s.scenario;
    const std::string value = fmt::format("{:.17g}", *horizon);
    const std::string origin = fmt::format("{} (with horizon={})", base.file, value);
    const fs::path file = base.file;
    std::error_code ec;
    const fs::path base_dir =
        fs::is_regular_file(file, ec) ? file.parent_path() : fs::current_path();
    YAML::Node tree = self_contained_scenario_tree(base.source_text, base.file, base_dir);
    try {
      apply_assignments(tree, {"simulation.horizon=" + value}, "tune(horizon)");
      with_horizon.emplace(scenario_from_tree(tree, origin));
    } catch (const InputError& e) {
      throw InputError(fmt::format("tune(horizon={}): {}", value, e.what()));
    }
  }
  return tune_scenario_checked(with_horizon ? *with_horizon : s, name, objective, weights, effort,
                               chattering, budget, seed, per_dof);
}

py::dict tune_scenario_checked(const PyScenario& s, const std::string& name,
                               const std::string& objective,
                               std::optional<std::vector<double>> weights, double effort,
                               double chattering, int budget, unsigned seed, bool per_dof) {
  TuneOptions options;
  options.objective.metric = parse_metric(objective);
  const DofSet dofs = s.scenario->dofs();
  if (weights) {
    if (static_cast<int>(weights->size()) != dofs.size())
      throw py::value_error("weights: expected " + std::to_string(dofs.size()) +
                            " numbers (one per DOF: " + dof_names(dofs) + "), got " +
                            std::to_string(weights->size()));
    for (int k = 0; k < dofs.size(); ++k) {
      if (!((*weights)[static_cast<size_t>(k)] >= 0))
        throw py::value_error("weights: expected numbers >= 0");
      options.objective.weights[dofs[k]] = (*weights)[static_cast<size_t>(k)];
    }
  }
  if (!(effort >= 0) || !(chattering >= 0))
    throw py::value_error("effort, chattering: expected penalty weights >= 0");
  if (budget < 2) throw py::value_error("budget: expected at least 2 simulations");
  options.budget = budget;
  options.seed = seed;
  options.per_dof = per_dof;
  options.objective.effort_weight = effort;
  options.objective.chattering_weight = chattering;
  bool interrupted = false;
  options.cancelled = [&interrupted] {  // Ctrl-C: Python's handlers run between runs
    py::gil_scoped_acquire gil;
    interrupted = PyErr_CheckSignals() != 0;
    return interrupted;
  };
  TuneResult r;
  RunResult start_run, best_run;
  try {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(*s.lock);
    r = tune(*s.scenario, name, options);
    start_run = simulate(*s.scenario, r.start);
    best_run = simulate(*s.scenario, r.best);
  } catch (const TuneCancelled&) {
    if (interrupted) throw py::error_already_set();
    throw;
  }
  py::list history;
  for (const TuneEvaluation& e : r.history)
    history.append(py::dict("index"_a = e.index, "stage"_a = e.stage, "objective"_a = e.objective,
                            "diverged"_a = e.diverged, "values"_a = e.values));
  py::list parameters;
  for (const TuneParameter& p : r.parameters) parameters.append(p.name());
  return py::dict("controller"_a = r.controller, "type"_a = r.best.type,
                  "start_gains"_a = gains_dict(r.start, dofs),
                  "best_gains"_a = gains_dict(r.best, dofs),
                  "start_objective"_a = r.start_objective, "best_objective"_a = r.best_objective,
                  "parameters"_a = parameters, "history"_a = history,
                  "methods"_a = py::make_tuple(r.global_method, r.local_method),
                  "snippet"_a = tuned_gains_yaml(r, dofs), "history_csv"_a = tune_history_csv(r),
                  "report"_a = tune_report_markdown(*s.scenario, r, start_run, best_run));
}

}  // namespace

void bind_study(py::module_& m) {
  // The CLI's limits, so that uuvtrack.study() and tune() check their arguments alike
  // (python/uuvtrack/arguments.py).
  m.attr("STUDY_LIMITS") =
      py::dict("jobs"_a = kMaxJobs, "bootstrap_min"_a = kMinimumResamples,
               "bootstrap_max"_a = kMaxBootstrapResamples, "keep_logs_max"_a = kMaxKeptLogs,
               "runs_max"_a = static_cast<long>(kMaxStudyRows), "tune_budget_max"_a = 1000000);
  m.def(
      "run_study",
      [](const std::string& text, const std::string& origin, const std::filesystem::path& base_dir,
         const std::filesystem::path& out, long runs, std::optional<std::uint64_t> seed, int jobs,
         const std::vector<std::string>& controllers, const std::vector<std::string>& sets,
         int resamples, bool resume, int keep_logs,
         const std::vector<std::pair<std::string, py::object>>& custom,
         const py::object& progress) {
        StudyOverrides overrides;
        overrides.runs = runs;
        overrides.has_seed = seed.has_value();
        overrides.seed = seed.value_or(0);
        overrides.controllers = controllers;
        overrides.assignments = sets;
        StudyOptions options;
        options.jobs = jobs;
        options.resamples = resamples;
        options.resume = resume;
        options.keep_logs = keep_logs;
        // Python controllers: one object serves run after run (reset() before each); they run
        // on this thread, one run after another, while `jobs` workers run the C++ controllers.
        for (const auto& [name, object] : custom) {
          require_identifier(name, "controller name");
          require_python_controller(name, object);
          options.extra_controllers.push_back(
              {name, [object, name](const ControllerConfig& c) -> std::unique_ptr<Controller> {
                 py::gil_scoped_acquire gil;
                 return std::make_unique<PythonObjectController>(
                     object, name, std::make_shared<VehicleModel>(c.model));
               }});
        }
        // Progress: recorded by the workers, reported by this thread (progress(done, total,
        // elapsed_s)) when it polls, as it checks for Ctrl-C. A Python error (KeyboardInterrupt,
        // or the callback's own) cancels the study and is raised once the runs in progress
        // are written.
        std::mutex progress_mutex;
        StudyProgress latest;
        long reported = 0;  // run indices reported (none before the first is done)
        bool python_error = false;
        const auto report = [&] {  // with the GIL
          StudyProgress p;
          {
            const std::lock_guard<std::mutex> lock(progress_mutex);
            p = latest;
          }
          if (progress.is_none() || p.done == reported) return;
          reported = p.done;
          progress(p.done, p.total, p.elapsed_s);
        };
        options.progress = [&](const StudyProgress& p) {
          const std::lock_guard<std::mutex> lock(progress_mutex);
          latest = p;
        };
        options.poll = [&] {
          py::gil_scoped_acquire gil;
          if (python_error) return true;
          try {
            report();
          } catch (py::error_already_set& e) {
            e.restore();
            return python_error = true;
          }
          return python_error = PyErr_CheckSignals() != 0;
        };
        StudyOutcome outcome;
        try {
          py::gil_scoped_release release;
          Study study = load_study_text(text, origin, base_dir, overrides);
          for (const ExtraController& x : options.extra_controllers) {
            if (std::find(study.controllers.begin(), study.controllers.end(), x.name) !=
                study.controllers.end())
              throw InputError("controllers['" + x.name +
                               "']: the study has a controller of that name already: choose "
                               "another name");
            study.controllers.push_back(x.name);
          }
          outcome = run_study(study, out, options);
        } catch (const StudyCancelled&) {
          if (python_error) throw py::error_already_set();
          throw;
        }
        report();
        return py::dict(
            "indices_run"_a = outcome.indices_run, "rows_written"_a = outcome.rows_written,
            "rows_skipped"_a = outcome.rows_skipped, "rows_diverged"_a = outcome.rows_diverged,
            "rows_total"_a = outcome.rows_total, "wall_time_s"_a = outcome.wall_time_s);
      },
      "text"_a, "origin"_a, "base_dir"_a, "out"_a, "runs"_a = 0, "seed"_a = py::none(),
      "jobs"_a = 1, "controllers"_a = std::vector<std::string>{},
      "sets"_a = std::vector<std::string>{}, "resamples"_a = 1000, "resume"_a = false,
      "keep_logs"_a = 0, "custom"_a = std::vector<std::pair<std::string, py::object>>{},
      "progress"_a = py::none(),
      "Runs the study of YAML/JSON `text` (`origin` names it in messages; its scenario path is "
      "relative to `base_dir`) into the folder `out`, as `uuvtrack study` does; returns the "
      "counts. Bad input: InputError. Ctrl-C: KeyboardInterrupt after the runs in progress. "
      "progress: None or a callable progress(done, total, elapsed_s), called on this thread.");
  m.def("tune", &tune_scenario, "scenario"_a, "controller"_a, "objective"_a = "ITAE",
        "weights"_a = py::none(), "effort"_a = 0.0, "chattering"_a = 0.0, "budget"_a = 100,
        "seed"_a = 1, "per_dof"_a = false, "horizon"_a = py::none(),
        "Tunes one controller's gains as `uuvtrack tune` does (NLopt GN_ISRES then LN_BOBYQA); "
        "returns a dict (see uuvtrack.tune). The GIL is released while it runs; Ctrl-C stops it "
        "between simulations.");
}

}  // namespace uuvtrack::python
