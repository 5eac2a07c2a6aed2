// The core block in Python: InputError (the library's bad-input error), the version, and the
// check that a dict's keys are strings before it is read as a configuration.

#include <pybind11/pybind11.h>

#include <string>

#include "bindings.h"
#include "input_args.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/version.h"

namespace py = pybind11;
using namespace py::literals;

namespace uuvtrack::python {

void check_string_keys(py::handle value, const std::string& origin, const std::string& path) {
  if (py::isinstance<py::dict>(value)) {
    for (const auto& item : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(item.first))
        throw InputError(origin + ": key " + py::repr(item.first).cast<std::string>() + " under '" +
                         (path.empty() ? "(top level)" : path) + "': keys must be strings");
      const std::string key = item.first.cast<std::string>();
      check_string_keys(item.second, origin, path.empty() ? key : path + "." + key);
    }
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    size_t i = 0;
    for (const py::handle item : value)
      check_string_keys(item, origin, path + "[" + std::to_string(i++) + "]");
  }
}

void bind_core(py::module_& m) {
  auto& input_error = py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad configuration (scenario or vehicle file, text or dict): the message names the file, "
      "the key (and line), the value found and what was expected; it is exactly what the CLI "
      "prints after 'error: '. A subclass of ValueError.";

  m.def(
      "version", [] { return std::string(version()); }, "The library version, e.g. '0.1.0'.");
  m.def(
      "git_commit", [] { return std::string(git_commit()); },
      "The short git commit the library was built from, or '' when unknown.");
  m.def(
      "check_string_keys",
      [](py::handle value, const std::string& origin) { check_string_keys(value, origin, ""); },
      "value"_a, "origin"_a,
      "InputError '<origin>: key K under PATH: keys must be strings' for the first dict key (at "
      "any depth) that is not a str.");
}

}  // namespace uuvtrack::python
