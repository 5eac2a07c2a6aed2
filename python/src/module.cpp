// uuvtrack._uuvtrack: the pybind11 extension behind the Python package. It binds the public
// API of include/uuvtrack/ (no logic of its own beyond argument checks), so that Python and
// the CLI compute the same numbers, one part per block of the library (bindings.h). The
// Python-facing conveniences (run(), paper(), result objects) live in python/uuvtrack/core.py.

#include <pybind11/pybind11.h>

#include "bindings.h"

PYBIND11_MODULE(_uuvtrack, m) {
  m.doc() =
      "uuvtrack's C++ core, bound with pybind11. Use the package (``import uuvtrack``), which "
      "re-exports these classes and adds run() and paper(). All vectors are numpy float64 "
      "arrays of shape (N,), N the size of the vehicle's DOF set, in Fossen's order restricted "
      "to it: 5 for the paper's vehicle, x, y, z, theta, psi (pose) or u, v, w, q, r "
      "(velocity); 6 for a 6-DOF vehicle, x, y, z, phi, theta, psi or u, v, w, p, q, r. "
      "Matrices (N, N). SI units, angles in rad.";
  // The blocks in their dependency order (README.md, section Layout).
  using namespace uuvtrack::python;
  bind_core(m);
  bind_model(m);
  bind_reference(m);
  bind_control(m);
  bind_simulation(m);
  bind_io(m);
  bind_paper(m);
  bind_study(m);
}
