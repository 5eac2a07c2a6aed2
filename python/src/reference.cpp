// The reference block in Python: uuvtrack.Trajectory, a geometric reference (circle, helix,
// lemniscate, waypoints, a CSV of timed poses) made from a scenario's `reference:` section.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <string>

#include "arrays.h"
#include "bindings.h"
#include "input_args.h"
#include "scenario_objects.h"
#include "uuvtrack/io/trajectory_loader.h"
#include "uuvtrack/reference/trajectory.h"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace py::literals;

namespace uuvtrack::python {

void bind_reference(py::module_& m) {
  py::class_<PyTrajectory>(m, "Trajectory", R"doc(
A geometric reference, what a planner gives: the desired pose eta_d(t) and its first two time
derivatives, analytic (circle, helix, lemniscate) or interpolated (waypoints, a CSV of timed
poses), as docs/references.md describes. Make one with Trajectory.from_text() from the body
of a scenario's `reference:` section; evaluate it with at(t) and hand the sample to a
controller's step_reference().)doc")
      .def_static(
          "from_text",
          [](const std::string& text, const std::string& origin, const fs::path& base_dir) {
            std::shared_ptr<const Trajectory> t = load_trajectory_text(text, origin, base_dir);
            if (!t)
              throw py::value_error(origin +
                                    ": a tau_d reference is the paper's Eq. 11 (a model driven "
                                    "by tau_d), not a trajectory: see reference_sample()");
            return PyTrajectory{std::move(t)};
          },
          "text"_a, "origin"_a = "<string>", "base_dir"_a = fs::path("."),
          "A trajectory from the YAML (or JSON) text of a `reference:` section's body, e.g. "
          "'helix: {center: [0, 0, 5], radius: 2, period: 40, vertical_speed: 0.02}'; a CSV's "
          "path is relative to base_dir. InputError (a ValueError) names the key, as for a "
          "scenario file.")
      .def(
          "at",
          [](const PyTrajectory& tr, Real t, py::object dofs) {
            const double tt = scalar_arg(t, "t");
            if (!(tt >= 0))
              throw py::value_error("t: expected a time >= 0 (s), got " + std::to_string(tt));
            const DofSet d = dofs.is_none() ? DofSet::all() : dofs_arg(dofs, "dofs");
            const ReferenceSample r = tr.trajectory->at(tt);
            return py::dict("eta_d"_a = to_array(r.eta_d, d),
                            "eta_d_dot"_a = to_array(r.eta_d_dot, d),
                            "eta_d_ddot"_a = to_array(r.eta_d_ddot, d));
          },
          "t"_a, "dofs"_a = py::none(),
          "The sample at time t (s, >= 0): a dict of eta_d (m, rad), eta_d_dot (m/s, rad/s) and "
          "eta_d_ddot (m/s^2, rad/s^2), inertial frame, each (6,) in x y z phi theta psi, or "
          "restricted to `dofs` (a VehicleModel, or a list of pose names) for a vehicle's "
          "controller: ctrl.step_reference(t, eta, nu, **traj.at(t, ctrl.model)).")
      .def(
          "describe", [](const PyTrajectory& tr) { return tr.trajectory->describe(); },
          "One line for reports, e.g. 'helix: radius 2 m, ...'.")
      .def("__repr__",
           [](const PyTrajectory& tr) { return "<Trajectory " + tr.trajectory->describe() + ">"; });
}

}  // namespace uuvtrack::python
