// The paper block in Python: the files built into the library (builtin_file) and the paper's
// Tables 1-3 of the runs of its three conditions (tables_csv, tables_markdown).

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "scenario_objects.h"
#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/paper/paper_tables.h"

namespace py = pybind11;
using namespace py::literals;

namespace uuvtrack::python {

void bind_paper(py::module_& m) {
  m.def(
      "builtin_file",
      [](const std::string& path) -> std::optional<std::string> {
        const auto text = builtin_file(path);
        if (!text) return std::nullopt;
        return std::string(*text);
      },
      "path"_a,
      "The text of a file built into the library by its path in the source tree "
      "(e.g. 'scenarios/paper/condition1.yaml', 'vehicles/paper-auv.yaml', "
      "'data/paper-tables.csv'), or None.");
  const auto condition_results =
      [](const std::vector<std::vector<std::shared_ptr<PyRun>>>& conditions) {
        ConditionResults all;
        for (const auto& runs : conditions) all.push_back(results_of(runs));
        return all;
      };
  m.def(
      "tables_csv",
      [condition_results](const std::vector<std::vector<std::shared_ptr<PyRun>>>& conditions) {
        return tables_csv(condition_results(conditions));
      },
      "conditions"_a,
      "tables.csv for the runs of conditions 1..3: "
      "table,condition,metric,dof,controller,ours,paper,status.");
  m.def(
      "tables_markdown",
      [condition_results](const std::vector<std::vector<std::shared_ptr<PyRun>>>& conditions) {
        return tables_markdown(condition_results(conditions));
      },
      "conditions"_a, "tables.md: Tables 1-3 in the paper's layout, ours beside the paper's.");
}

}  // namespace uuvtrack::python
