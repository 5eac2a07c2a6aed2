// Studies from Python: uuvtrack._uuvtrack.run_study, the engine of uuvtrack.study()
// (python/uuvtrack/studies.py). The GIL is released while the study runs on its own thread;
// the calling thread checks for signals every 50 ms, so Ctrl-C stops the study (the runs in
// progress are written, the folder can be resumed) and raises KeyboardInterrupt.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>

#include "python_controller.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/names.h"
#include "uuvtrack/study/study_file.h"
#include "uuvtrack/study/study_runner.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace uuvtrack::python {

void bind_study(py::module_& m) {
  m.def(
      "run_study",
      [](const std::string& text, const std::string& origin, const std::filesystem::path& base_dir,
         const std::filesystem::path& out, long runs, std::optional<std::uint64_t> seed, int jobs,
         const std::vector<std::string>& controllers, const std::vector<std::string>& sets,
         int resamples, bool resume, int keep_logs,
         const std::vector<std::pair<std::string, py::object>>& custom) {
        StudyOverrides overrides;
        overrides.runs = runs;
        overrides.has_seed = seed.has_value();
        overrides.seed = seed.value_or(0);
        overrides.controllers = controllers;
        overrides.assignments = sets;
        StudyOptions options;
        options.jobs = std::max(1, jobs);
        options.resamples = resamples;
        options.resume = resume;
        options.keep_logs = keep_logs;
        // Python controllers: one object serves run after run (reset() before each), so they
        // run on one thread; each call takes the GIL.
        for (const auto& [name, object] : custom) {
          require_identifier(name, "controller name");
          require_python_controller(name, object);
          if (jobs > 1)
            throw py::value_error("jobs=" + std::to_string(jobs) +
                                  ": a study with Python controllers runs on one thread (jobs=1)");
          options.extra_controllers.push_back(
              {name, [object, name](const ControllerConfig& c) -> std::unique_ptr<Controller> {
                 py::gil_scoped_acquire gil;
                 return std::make_unique<PythonObjectController>(
                     object, name, std::make_shared<VehicleModel>(c.model));
               }});
        }
        std::atomic<bool> cancel{false}, done{false};
        options.cancel = &cancel;
        StudyOutcome outcome;
        std::exception_ptr error;
        bool interrupted = false;
        {
          py::gil_scoped_release release;
          std::thread worker([&] {
            try {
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
            } catch (...) {
              error = std::current_exception();
            }
            done = true;
          });
          while (!done) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            if (interrupted) continue;
            py::gil_scoped_acquire acquire;
            if (PyErr_CheckSignals() != 0) {  // KeyboardInterrupt (or a handler's error) is set
              interrupted = true;
              cancel = true;
            }
          }
          worker.join();
        }
        if (interrupted) throw py::error_already_set();
        if (error) std::rethrow_exception(error);
        return py::dict(
            "indices_run"_a = outcome.indices_run, "rows_written"_a = outcome.rows_written,
            "rows_skipped"_a = outcome.rows_skipped, "rows_diverged"_a = outcome.rows_diverged,
            "rows_total"_a = outcome.rows_total, "wall_time_s"_a = outcome.wall_time_s);
      },
      "text"_a, "origin"_a, "base_dir"_a, "out"_a, "runs"_a = 0, "seed"_a = py::none(),
      "jobs"_a = 1, "controllers"_a = std::vector<std::string>{},
      "sets"_a = std::vector<std::string>{}, "resamples"_a = 1000, "resume"_a = false,
      "keep_logs"_a = 0, "custom"_a = std::vector<std::pair<std::string, py::object>>{},
      "Runs the study of YAML/JSON `text` (`origin` names it in messages; its scenario path is "
      "relative to `base_dir`) into the folder `out`, as `uuvtrack study` does; returns the "
      "counts. Bad input: InputError. Ctrl-C: KeyboardInterrupt after the runs in progress.");
}

}  // namespace uuvtrack::python
