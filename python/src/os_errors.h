#pragma once
/// File-system failures as the Python API documents them: OSError.

#include <pybind11/pybind11.h>

#include <exception>

#include "uuvtrack/core/input_error.h"

namespace uuvtrack::python {

/// Runs `f` turning library errors into the Python exceptions the API documents: InputError
/// and Python's own errors pass, any other failure (of the file system) is OSError.
template <typename F>
auto with_os_errors(F&& f) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const pybind11::error_already_set&) {
    throw;
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_OSError, e.what());
    throw pybind11::error_already_set();
  }
}

}  // namespace uuvtrack::python
