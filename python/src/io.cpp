// The io block in Python: files written whole (write_file_atomic), output folders
// (prepare_output_dir, StagedFolder) and the CLI's output files of runs (metrics_json,
// write_run_folder).

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bindings.h"
#include "os_errors.h"
#include "scenario_objects.h"
#include "uuvtrack/io/atomic_file.h"
#include "uuvtrack/io/output_folder.h"
#include "uuvtrack/io/results_writer.h"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace py::literals;

namespace uuvtrack::python {

void bind_io(py::module_& m) {
  m.def(
      "write_file_atomic",
      [](const fs::path& path, const std::string& content) {
        with_os_errors([&] {
          py::gil_scoped_release release;
          write_file_atomic(path, content);
          return 0;
        });
      },
      "path"_a, "content"_a,
      "Writes text to a temporary file beside path, then renames it over path (a reader never "
      "sees half a file). OSError on failure.");
  m.def(
      "metrics_json",
      [](const PyScenario& s, const std::vector<std::shared_ptr<PyRun>>& runs) {
        return metrics_json(scenario_of(s, runs), results_of(runs));
      },
      "scenario"_a, "runs"_a, "The text of metrics.json for these runs (the CLI's format).");
  m.def(
      "prepare_output_dir",
      [](const fs::path& dir, const std::string& label) {
        with_os_errors([&] {
          prepare_output_dir(dir, label);
          return 0;
        });
      },
      "dir"_a, "label"_a = "output folder",
      "Creates the output folder dir (and its parents) when missing and checks it is writable, "
      "as the CLI does for --out before anything runs; InputError '<label> DIR: ...' otherwise.");
  // Output folders replaced as a whole (output_folder.h): to_folder() writes into path, then
  // commit() swaps it in; dropping it uncommitted (an exception, Ctrl-C) removes it.
  py::class_<StagedFolder>(m, "StagedFolder",
                           "A staging folder beside an output folder, swapped in by commit().")
      .def(py::init([](const fs::path& out, const std::string& label) {
             return with_os_errors([&] { return std::make_unique<StagedFolder>(out, label); });
           }),
           "out"_a, "label"_a = "output folder")
      .def_property_readonly("path", &StagedFolder::path)
      .def("commit",
           [](StagedFolder& f) {
             with_os_errors([&] {
               f.commit();
               return 0;
             });
           })
      .def("discard", &StagedFolder::discard);
  m.def(
      "write_run_folder",
      [](const fs::path& dir, const PyScenario& s,
         const std::vector<std::shared_ptr<PyRun>>& runs) {
        const std::vector<RunResult> results = results_of(runs);
        with_os_errors([&] {
          py::gil_scoped_release release;
          write_run_folder(dir, scenario_of(s, runs), results);
          return 0;
        });
      },
      "dir"_a, "scenario"_a, "runs"_a,
      "Writes DIR/NAME.csv per run, metrics.json, metrics.md and scenario.yaml (as `uuvtrack "
      "run`).");
}

}  // namespace uuvtrack::python
