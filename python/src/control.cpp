// The control block in Python: the tracking error system (TrackingError, tracking_error(),
// reference_sample()), the finite-time disturbance observer, and the controllers: the base
// class Controller and one class per type of the controller registry (controller_registry.h),
// generated from the type's gains: FdoNtsmc, Ntsmc, Bsmc, Pid, ... Each class's constructor takes
// the type's gains as keywords, with the registry's defaults.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "arrays.h"
#include "bindings.h"
#include "controller_object.h"
#include "input_args.h"
#include "python_controller.h"
#include "uuvtrack/control/controller_factory.h"
#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/control/laws/fdo.h"
#include "uuvtrack/control/tracking_error.h"
#include "uuvtrack/core/names.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/model/vehicle_model.h"

namespace py = pybind11;
using namespace py::literals;

namespace uuvtrack::python {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// `text` as lines of at most `width` characters, the first starting with `first`, the others
/// with `rest` (words are never cut).
std::string wrapped(const std::string& text, const std::string& first, const std::string& rest,
                    size_t width = 92) {
  std::istringstream words(text);
  std::string out = first, line = first, word;
  bool line_empty = true;
  while (words >> word) {
    if (!line_empty && line.size() + 1 + word.size() > width) {
      out += "\n" + rest;
      line = rest;
      line_empty = true;
    }
    const std::string piece = (line_empty ? "" : " ") + word;
    out += piece;
    line += piece;
    line_empty = false;
  }
  return out;
}

/// A number as a person writes it in a signature: 5, 0.7, 0.001.
std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// ---- the error system and the observer -------------------------------------------------

/// The observer with the DOF set it observes (its vectors' length in Python).
struct PyObserver {
  FiniteTimeDisturbanceObserver observer;
  DofSet dofs;
};

template <size_t>
using GainArg = ArrayLike;  ///< one gain keyword (the index gives each its place)

/// "beta1=2.2, beta2=2.6, beta3=0.8, L=30": the observer's gain keywords, from kFdoGainFields.
std::string observer_gain_signature() {
  const FdoGains defaults;
  std::string out;
  for (const GainField<FdoGains>& f : kFdoGainFields)
    out +=
        (out.empty() ? "" : ", ") + std::string(f.key) + "=" + number_text((defaults.*f.member)[0]);
  return out;
}

/// "beta1, beta2, beta3, L".
std::string observer_gain_keys() {
  std::string out;
  for (const GainField<FdoGains>& f : kFdoGainFields)
    out += (out.empty() ? "" : ", ") + std::string(f.key);
  return out;
}

std::string observer_doc() {
  std::string doc = R"doc(
The finite-time disturbance observer, FDO (Eqs. 17-18): Levant's second-order robust exact
differentiator run on the velocity error. z0 estimates omega_e, z1 the disturbance delta,
z2 its derivative. Explicit Euler steps.

FiniteTimeDisturbanceObserver()doc";
  doc += observer_gain_signature();
  doc += R"doc(, *, dofs=None)
    dofs: the DOFs observed: None for the paper's five (x, y, z, theta, psi), a VehicleModel
    (its DOF set) or a list of pose names in Fossen's order (e.g. ['x', 'y', 'z', 'phi',
    'theta', 'psi']); its vectors have that length N. Each gain is one number for all N DOF
    or N numbers; all positive.)doc";
  return doc;
}

/// The observer's constructor: one keyword per row of kFdoGainFields (the fdo section's gains,
/// checked as a scenario's are), then dofs.
template <size_t... Is>
void define_observer_init(py::class_<PyObserver>& observer, std::index_sequence<Is...>) {
  const FdoGains defaults;
  observer.def(
      py::init([](GainArg<Is>... gains, py::object dofs) {
        py::dict given;
        ((given[py::str(kFdoGainFields[Is].key)] = gains.obj), ...);
        VehicleParameters observed;  // only its DOF set matters for the gains
        observed.dofs = dofs_arg(dofs, "dofs");
        return PyObserver{
            FiniteTimeDisturbanceObserver(fdo_gains(
                config_from_gains("fdo-ntsmc", given, "FiniteTimeDisturbanceObserver()", observed)
                    .gains)),
            observed.dofs};
      }),
      (py::arg(kFdoGainFields[Is].key) = (defaults.*kFdoGainFields[Is].member)[0])...,
      py::kw_only(), "dofs"_a = py::none(),
      "An observer with these gains, in the state z0 = z1 = z2 = 0.");
}

void bind_observer(py::module_& m) {
  py::class_<PyObserver> observer(m, "FiniteTimeDisturbanceObserver", observer_doc().c_str());
  define_observer_init(observer, std::make_index_sequence<kFdoGainFields.size()>{});
  observer
      .def_property_readonly(
          "dofs", [](const PyObserver& o) { return dof_name_list(o.dofs); },
          "The pose names of the DOFs it observes.")
      .def(
          "reset",
          [](PyObserver& o, ArrayLike omega_e) {
            o.observer.reset(dof_arg(omega_e, "omega_e", o.dofs), o.dofs);
          },
          "omega_e"_a,
          "Starts knowing the measured velocity error and nothing of the disturbance: z0 = "
          "omega_e, z1 = z2 = 0.")
      .def(
          "update",
          [](PyObserver& o, ArrayLike omega_e, ArrayLike input, Real dt) {
            o.observer.update(dof_arg(omega_e, "omega_e", o.dofs), dof_arg(input, "input", o.dofs),
                              positive_arg(dt, "dt"));
          },
          "omega_e"_a, "input"_a, "dt"_a,
          "One Euler step of Eq. 17 over dt (s). input is J(eta) M^-1 tau + Theta_e with tau the "
          "force "
          "actually applied (TrackingError.acceleration_of(tau) + TrackingError.Theta_e).")
      .def_property_readonly(
          "z0", [](const PyObserver& o) { return to_array(o.observer.z0(), o.dofs); },
          "Estimate of omega_e, (N,), m/s and rad/s.")
      .def_property_readonly(
          "z1", [](const PyObserver& o) { return to_array(o.observer.z1(), o.dofs); },
          "Estimate of the disturbance delta, (N,), m/s^2 and rad/s^2.")
      .def_property_readonly(
          "z2", [](const PyObserver& o) { return to_array(o.observer.z2(), o.dofs); },
          "Estimate of delta_dot, (N,).")
      .def_property_readonly(
          "gains",
          [](const PyObserver& o) {
            py::dict gains;
            for (const GainField<FdoGains>& f : kFdoGainFields)
              gains[py::str(f.key)] = to_array(o.observer.gains().*f.member, o.dofs);
            return gains;
          },
          ("The gains, each (N,): dict " + observer_gain_keys() + ".").c_str());
}

void bind_tracking_error(py::module_& m) {
  py::class_<PyTrackingError>(m, "TrackingError", R"doc(
The tracking error system of Eqs. 12-15 at one instant, what every controller works on,
generalised to any reference (eta_d and its first two derivatives) and computed in the
controller's own nominal model (`model`):
eta_e = eta - eta_d (angles wrapped to (-pi, pi]), omega_e = J(eta) nu - eta_d_dot,
omega_e_dot = J(eta) M^-1 tau + delta + Theta_e, Theta_e = Theta(eta, nu) - eta_d_ddot.
Made by tracking_error(model, eta, nu, eta_d, nu_d, tau_d) (the paper's Eq. 11 reference)
or tracking_error_reference(model, eta, nu, eta_d, eta_d_dot, eta_d_ddot). Vectors (N,) on
the model's DOF set (`dofs`).)doc")
      .def_property_readonly(
          "dofs", [](const PyTrackingError& e) { return dof_name_list(e.dofs()); },
          "The pose names of the DOFs controlled.")
      .def_property_readonly(
          "model",
          [](const PyTrackingError& e) { return std::const_pointer_cast<VehicleModel>(e.model); },
          "The VehicleModel it was computed in (the controller's nominal model).")
      .def_property_readonly(
          "t", [](const PyTrackingError& e) { return e.e.t; }, "Time, s.")
      .def_property_readonly(
          "eta", [](const PyTrackingError& e) { return to_array(e.e.eta, e.dofs()); },
          "The measured pose, (N,).")
      .def_property_readonly(
          "nu", [](const PyTrackingError& e) { return to_array(e.e.nu, e.dofs()); },
          "The measured body velocity, (N,).")
      .def_property_readonly(
          "eta_d", [](const PyTrackingError& e) { return to_array(e.e.reference.eta_d, e.dofs()); },
          "The desired pose, (N,).")
      .def_property_readonly(
          "eta_d_dot",
          [](const PyTrackingError& e) { return to_array(e.e.reference.eta_d_dot, e.dofs()); },
          "Its rate, (N,), m/s and rad/s.")
      .def_property_readonly(
          "eta_d_ddot",
          [](const PyTrackingError& e) { return to_array(e.e.reference.eta_d_ddot, e.dofs()); },
          "Its acceleration, (N,), m/s^2 and rad/s^2.")
      .def_property_readonly(
          "eta_e", [](const PyTrackingError& e) { return to_array(e.e.eta_e, e.dofs()); },
          "eta - eta_d, (N,), m and rad (angles wrapped to (-pi, pi]).")
      .def_property_readonly(
          "omega_e", [](const PyTrackingError& e) { return to_array(e.e.omega_e, e.dofs()); },
          "J(eta) nu - eta_d_dot, (N,), m/s and rad/s (Eq. 12).")
      .def_property_readonly(
          "Theta_e", [](const PyTrackingError& e) { return to_array(e.e.Theta_e, e.dofs()); },
          "The drift of Eq. 15, Theta(eta, nu) - eta_d_ddot, (N,), m/s^2 and rad/s^2.")
      .def(
          "acceleration_of",
          [](const PyTrackingError& e, ArrayLike tau) {
            return to_array(e.e.acceleration_of(dof_arg(tau, "tau", e.dofs())), e.dofs());
          },
          "tau"_a, "J(eta) M^-1 tau: the inertial acceleration a force tau produces, (N,).")
      .def(
          "force_for",
          [](const PyTrackingError& e, ArrayLike a) {
            return to_array(e.e.force_for(dof_arg(a, "a", e.dofs())), e.dofs());
          },
          "a"_a, "M J(eta)^-1 a: the force that produces inertial acceleration a, (N,).")
      .def(
          "omega_e_dot",
          [](const PyTrackingError& e, ArrayLike tau, ArrayLike delta) {
            return to_array(
                omega_e_dot(e.e, dof_arg(tau, "tau", e.dofs()), dof_arg(delta, "delta", e.dofs())),
                e.dofs());
          },
          "tau"_a, "delta"_a,
          "Right-hand side of Eq. 15 given the applied tau and the disturbance delta, (N,).")
      .def(
          "as_dict",
          [](const PyTrackingError& e) {
            const DofSet d = e.dofs();
            return py::dict("eta"_a = to_array(e.e.eta, d), "eta_e"_a = to_array(e.e.eta_e, d),
                            "omega_e"_a = to_array(e.e.omega_e, d),
                            "Theta_e"_a = to_array(e.e.Theta_e, d));
          },
          "eta, eta_e, omega_e and Theta_e as a dict of arrays.")
      .def("__repr__", [](const PyTrackingError& e) {
        return "TrackingError(eta_e=" +
               py::repr(to_array(e.e.eta_e, e.dofs())).cast<std::string>() +
               ", omega_e=" + py::repr(to_array(e.e.omega_e, e.dofs())).cast<std::string>() + ")";
      });
}

/// reference_sample(), tracking_error() and tracking_error_reference().
void bind_error_functions(py::module_& m) {
  m.def(
      "reference_sample",
      [](const VehicleModel& model, ArrayLike eta_d, ArrayLike nu_d, ArrayLike tau_d) {
        const DofSet dofs = model.dofs();
        const Vec6 e = dof_arg(eta_d, "eta_d", dofs);
        const ReferenceSample r = model_reference_sample(
            model, e, Attitude(e), dof_arg(nu_d, "nu_d", dofs), dof_arg(tau_d, "tau_d", dofs));
        return py::dict("eta_d"_a = to_array(r.eta_d, dofs),
                        "eta_d_dot"_a = to_array(r.eta_d_dot, dofs),
                        "eta_d_ddot"_a = to_array(r.eta_d_ddot, dofs));
      },
      "model"_a, "eta_d"_a, "nu_d"_a, "tau_d"_a,
      "The paper's Eq. 11 reference at one instant: the state (eta_d, nu_d) of `model` driven "
      "by tau_d, as a dict of (N,) arrays eta_d, eta_d_dot = J(eta_d) nu_d and eta_d_ddot = "
      "J(eta_d) M^-1 tau_d + Theta(eta_d, nu_d).");
  m.def(
      "tracking_error",
      [](std::shared_ptr<VehicleModel> model, ArrayLike eta, ArrayLike nu, ArrayLike eta_d,
         ArrayLike nu_d, ArrayLike tau_d, Real t) {
        const DofSet dofs = model->dofs();
        const Vec6 e_d = dof_arg(eta_d, "eta_d", dofs);
        const ReferenceSample r = model_reference_sample(
            *model, e_d, Attitude(e_d), dof_arg(nu_d, "nu_d", dofs), dof_arg(tau_d, "tau_d", dofs));
        return PyTrackingError{tracking_error(*model, scalar_arg(t, "t"), dof_arg(eta, "eta", dofs),
                                              dof_arg(nu, "nu", dofs), r),
                               model};
      },
      "model"_a, "eta"_a, "nu"_a, "eta_d"_a, "nu_d"_a, "tau_d"_a, py::kw_only(), "t"_a = 0.0,
      "Eqs. 12-15 (with the paper's J(eta_e) typo corrected to J(eta)) for the paper's Eq. 11 "
      "reference: the TrackingError of the measured state (eta, nu) against the desired state "
      "(eta_d, nu_d) of `model` driven by tau_d, in `model`: eta_d_dot = J(eta_d) nu_d, "
      "Theta_e = Theta(eta, nu) - J(eta_d) M^-1 tau_d - Theta(eta_d, nu_d). Vectors (N,).");
  m.def(
      "tracking_error_reference",
      [](std::shared_ptr<VehicleModel> model, ArrayLike eta, ArrayLike nu, ArrayLike eta_d,
         ArrayLike eta_d_dot, ArrayLike eta_d_ddot, Real t) {
        const DofSet dofs = model->dofs();
        ReferenceSample r;
        r.eta_d = dof_arg(eta_d, "eta_d", dofs);
        r.eta_d_dot = dof_arg(eta_d_dot, "eta_d_dot", dofs);
        r.eta_d_ddot = dof_arg(eta_d_ddot, "eta_d_ddot", dofs);
        return PyTrackingError{tracking_error(*model, scalar_arg(t, "t"), dof_arg(eta, "eta", dofs),
                                              dof_arg(nu, "nu", dofs), r),
                               model};
      },
      "model"_a, "eta"_a, "nu"_a, "eta_d"_a, "eta_d_dot"_a, "eta_d_ddot"_a, py::kw_only(),
      "t"_a = 0.0,
      "Eqs. 12-15 for a geometric reference (what a planner gives): the TrackingError of the "
      "measured state (eta, nu) against the desired pose eta_d, its rate eta_d_dot and its "
      "acceleration eta_d_ddot (inertial frame), in `model`: omega_e = J(eta) nu - eta_d_dot, "
      "Theta_e = Theta(eta, nu) - eta_d_ddot. Vectors (N,).");
}

// ---- the base class Controller ---------------------------------------------------------

/// The rest of a control instant after the reference is known: compute, then applied() with
/// what `tau_applied` says (None, an (N,) force, or a callable of tau); returns tau.
py::array_t<double> step_with(PyController& c, double t, const Vec6& eta, const Vec6& nu,
                              const ReferenceSample& reference, TauApplied tau_applied) {
  const DofSet d = c.dofs();
  const Vec6 tau = c.compute(t, eta, nu, reference);
  py::array_t<double> out = to_array(tau, d);
  std::optional<Vec6> applied;
  try {
    if (PyCallable_Check(tau_applied.ptr()))
      applied = dof_arg(tau_applied.obj(to_array(tau, d)), "tau_applied(tau)",
                        d);  // a copy: it may write
    else if (!tau_applied.is_none())
      applied = dof_arg(tau_applied, "tau_applied", d);
  } catch (...) {
    c.applied(std::nullopt);  // keep the controller consistent, then report
    throw;
  }
  c.applied(applied);
  return out;
}

/// The Python class name of a controller type: its name in CamelCase, e.g. "fdo-ntsmc" ->
/// "FdoNtsmc", "super-twisting" -> "SuperTwisting".
std::string class_name(const std::string& type) {
  std::string out;
  bool word_start = true;
  for (const char c : type) {
    if (c == '-' || c == '_' || c == ' ') {
      word_start = true;
      continue;
    }
    out += word_start ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    word_start = false;
  }
  return out;
}

/// Controller's docstring, naming the registered types and their classes.
std::string controller_doc() {
  std::vector<std::string> classes, types;
  for (const ControllerType& t : controller_registry()) {
    classes.push_back(class_name(t.name));
    types.push_back("'" + t.name + "'");
  }
  return "\n" +
         wrapped(
             "A tracking controller bound to its own nominal model of the vehicle and a "
             "control period, holding its own state (the FDO's, for FDO-NTSMC). Subclasses, "
             "one per controller type: " +
                 joined(classes) + ".",
             "", "") +
         "\n\nController(type, model=None, control_period=0.001, **gains)\n" +
         wrapped("type: one of controller_types(), " + joined(types) +
                     "; model: the controller's nominal model, the VehicleModel it computes "
                     "with (J, M, Theta; None: the paper's vehicle), which need not be the "
                     "plant's; its DOF set fixes the length N of every vector; control_period: "
                     "s, the dt of the observer's update; gains: as the subclass takes them, "
                     "each one number or N (per DOF).",
                 "    ", "    ") +
         "\n" + R"doc(
Use step() once per control instant (it computes tau and then tells the controller what was
applied), or compute() followed by applied() when something (a limit) changes tau between.
compute() and step() take the paper's Eq. 11 reference (eta_d, nu_d, tau_d);
compute_reference() and step_reference() a geometric one (eta_d, eta_d_dot, eta_d_ddot).)doc";
}

using ControllerClass = py::class_<PyController>;

/// Controller's constructor, and the calls of a control instant: compute, applied, step.
void bind_controller_commands(ControllerClass& controller) {
  controller
      .def(py::init([](const std::string& type, py::object model, Real control_period,
                       py::kwargs gains) -> std::unique_ptr<PyController> {
             const std::string origin =
                 "Controller(" + py::repr(py::str(type)).cast<std::string>() + ")";
             std::shared_ptr<const VehicleModel> nominal = model_arg(std::move(model));
             return make_py_controller(
                 config_from_gains(type, gains, origin, nominal->parameters()), nominal,
                 positive_arg(control_period, "control_period"));
           }),
           "type"_a, "model"_a = py::none(), "control_period"_a = 1e-3,
           "A controller of that type with the spec's default gains changed by **gains.")
      .def("reset", &PyController::reset,
           "Forgets all internal state (observer, first-call flag): the next step() starts a run.")
      .def(
          "compute",
          [](PyController& c, Real t, ArrayLike eta, ArrayLike nu, ArrayLike eta_d, ArrayLike nu_d,
             ArrayLike tau_d) {
            const double tt = scalar_arg(t, "t");
            const DofSet d = c.dofs();
            const Vec6 x = dof_arg(eta, "eta", d), v = dof_arg(nu, "nu", d);
            const ReferenceSample r = c.model_reference(
                dof_arg(eta_d, "eta_d", d), dof_arg(nu_d, "nu_d", d), dof_arg(tau_d, "tau_d", d));
            return to_array(c.compute(tt, x, v, r), d);
          },
          "t"_a, "eta"_a, "nu"_a, "eta_d"_a, "nu_d"_a, "tau_d"_a,
          "The force and moment tau to command at time t (s), (N,), N and N m, from the measured "
          "state (eta, nu) and the paper's Eq. 11 reference: the desired state (eta_d, nu_d) "
          "driven by the reference input tau_d through reference_model (eta_d_dot = J(eta_d) "
          "nu_d, eta_d_ddot = J(eta_d) M^-1 tau_d + Theta(eta_d, nu_d)). Must be followed by "
          "applied() before the next compute().")
      .def(
          "compute_reference",
          [](PyController& c, Real t, ArrayLike eta, ArrayLike nu, ArrayLike eta_d,
             ArrayLike eta_d_dot, ArrayLike eta_d_ddot) {
            const double tt = scalar_arg(t, "t");
            const DofSet d = c.dofs();
            const Vec6 x = dof_arg(eta, "eta", d), v = dof_arg(nu, "nu", d);
            ReferenceSample r;
            r.eta_d = dof_arg(eta_d, "eta_d", d);
            r.eta_d_dot = dof_arg(eta_d_dot, "eta_d_dot", d);
            r.eta_d_ddot = dof_arg(eta_d_ddot, "eta_d_ddot", d);
            return to_array(c.compute(tt, x, v, r), d);
          },
          "t"_a, "eta"_a, "nu"_a, "eta_d"_a, "eta_d_dot"_a, "eta_d_ddot"_a,
          "As compute(), for a geometric reference (what a planner gives): the desired pose "
          "eta_d, its rate eta_d_dot (m/s, rad/s) and acceleration eta_d_ddot (m/s^2, rad/s^2) "
          "in the inertial frame. Must be followed by applied().")
      .def(
          "applied",
          [](PyController& c, OptionalArray tau) {
            c.applied(tau.is_none() ? std::nullopt
                                    : std::optional<Vec6>(dof_arg(tau, "tau", c.dofs())));
          },
          "tau"_a = py::none(),
          "Tells the controller the force actually applied until the next control instant (after "
          "any "
          "limit; None: the computed tau). The observer updates here, over control_period.")
      .def(
          "step",
          [](PyController& c, Real t, ArrayLike eta, ArrayLike nu, ArrayLike eta_d, ArrayLike nu_d,
             ArrayLike tau_d, TauApplied tau_applied) {
            const double tt = scalar_arg(t, "t");
            const DofSet d = c.dofs();
            const Vec6 x = dof_arg(eta, "eta", d), v = dof_arg(nu, "nu", d);
            const ReferenceSample r = c.model_reference(
                dof_arg(eta_d, "eta_d", d), dof_arg(nu_d, "nu_d", d), dof_arg(tau_d, "tau_d", d));
            return step_with(c, tt, x, v, r, tau_applied);
          },
          "t"_a, "eta"_a, "nu"_a, "eta_d"_a, "nu_d"_a, "tau_d"_a, "tau_applied"_a = py::none(),
          R"doc(One control instant: tau = compute(t, eta, nu, eta_d, nu_d, tau_d), then
applied(tau_applied), and returns tau (the commanded force, (N,), N and N m).
tau_applied: None (the plant gets tau), the (N,) force the plant actually gets, or a
callable f(tau) -> applied force (e.g. lambda tau: numpy.clip(tau, -lim, lim)).
Arrays are float64 (N,) (lists accepted), N the length of the model's DOF set; a wrong shape
or a non-finite value is a ValueError naming the argument. When tau_applied fails (raises,
or returns a bad array), the controller is told the computed tau was applied and the error
propagates.)doc")
      .def(
          "step_reference",
          [](PyController& c, Real t, ArrayLike eta, ArrayLike nu, ArrayLike eta_d,
             ArrayLike eta_d_dot, ArrayLike eta_d_ddot, TauApplied tau_applied) {
            const double tt = scalar_arg(t, "t");
            const DofSet d = c.dofs();
            const Vec6 x = dof_arg(eta, "eta", d), v = dof_arg(nu, "nu", d);
            ReferenceSample r;
            r.eta_d = dof_arg(eta_d, "eta_d", d);
            r.eta_d_dot = dof_arg(eta_d_dot, "eta_d_dot", d);
            r.eta_d_ddot = dof_arg(eta_d_ddot, "eta_d_ddot", d);
            return step_with(c, tt, x, v, r, tau_applied);
          },
          "t"_a, "eta"_a, "nu"_a, "eta_d"_a, "eta_d_dot"_a, "eta_d_ddot"_a,
          "tau_applied"_a = py::none(),
          "One control instant for a geometric reference: compute_reference(t, eta, nu, eta_d, "
          "eta_d_dot, eta_d_ddot), then applied(tau_applied) as in step(); returns tau, (N,).");
}

/// Controller's properties: what it is, its models, and its state after the last compute().
void bind_controller_state(ControllerClass& controller) {
  controller
      .def_property_readonly(
          "type", [](const PyController& c) { return c.config().type; },
          "Its controller type, one of controller_types().")
      .def_property_readonly(
          "name", [](const PyController& c) { return c.config().name; },
          "The controller's name (its scenario name, or its type).")
      .def_property_readonly(
          "dofs", [](const PyController& c) { return dof_name_list(c.dofs()); },
          "The pose names of the DOFs it controls (its model's DOF set).")
      .def_property_readonly(
          "gains", [](const PyController& c) { return gains_dict(c.config(), c.dofs()); },
          "Its gains by name, each (N,).")
      .def_property_readonly(
          "model",
          [](const PyController& c) { return std::const_pointer_cast<VehicleModel>(c.model()); },
          "Its nominal model: the VehicleModel it computes with (J, M, Theta). A scenario's "
          "controller has the one its `model:` entry gives (by default the plant's vehicle "
          "as written); it need not be the plant.")
      .def_property_readonly(
          "model_description", [](const PyController& c) { return c.config().model_description; },
          "Where its nominal model comes from, e.g. \"the plant's vehicle\" or \"the plant's "
          "vehicle scaled (mass x0.8)\".")
      .def_property_readonly(
          "reference_model",
          [](const PyController& c) {
            return std::const_pointer_cast<VehicleModel>(c.reference_model());
          },
          "The VehicleModel compute() and step() drive an Eq. 11 reference with (eta_d_dot, "
          "eta_d_ddot from eta_d, nu_d, tau_d): a scenario's reference vehicle for "
          "Scenario.controller(), otherwise the controller's own model.")
      .def_property_readonly("control_period", &PyController::period, "The control period, s.")
      .def_property_readonly("t", &PyController::time, "The time of the last compute(), s.")
      .def_property_readonly(
          "s", [](const PyController& c) { return to_array(c.s(), c.dofs()); },
          "The sliding (NTSMC) or backstepping (BSMC) variable of the last compute(), (N,).")
      .def_property_readonly(
          "z1",
          [](const PyController& c) -> py::object {
            const Vec6* z = c.z1();
            return z ? py::object(to_array(*z, c.dofs())) : py::object(py::none());
          },
          "The FDO's disturbance estimate used by the last compute(), (N,), or None without an "
          "FDO.")
      .def_property_readonly("last_error", &PyController::last_error,
                             "The TrackingError of the last compute(), or None before the first.")
      .def("__repr__", [](const PyController& c) {
        return "<uuvtrack controller '" + c.config().name + "' (" + c.config().type +
               "), control period " + py::repr(py::float_(c.period())).cast<std::string>() +
               " s, DOFs " + dof_names(c.dofs()) + ">";
      });
}

// ---- one class per registered controller type -----------------------------------------

/// The C++ type of the I-th registered controller type's Python class: one C++ type per class,
/// so that a controller made in C++ (Scenario.controller) comes to Python as its class.
template <size_t I>
class PyControllerOf final : public PyController {
 public:
  using PyController::PyController;
};

/// How many controller types get a Python class (the registry has 8 built in), and the most
/// gains one class takes as keywords (FDO-NTSMC has 9): the sizes of the tables below.
constexpr size_t kMaxControllerClasses = 16;
constexpr size_t kMaxClassGains = 12;

/// What the I-th registered type's class needs from C++: the class itself, and a new object of
/// it (owned by the caller).
struct ClassSlot {
  py::object (*bind)(py::module_& m, const char* name, const char* doc);
  PyController* (*make)(const ControllerConfig& config, std::shared_ptr<const VehicleModel> model,
                        double period, std::shared_ptr<const VehicleModel> reference_model);
};

template <size_t I>
ClassSlot class_slot() {
  return {[](py::module_& m, const char* name, const char* doc) -> py::object {
            return py::class_<PyControllerOf<I>, PyController>(m, name, doc);
          },
          [](const ControllerConfig& config, std::shared_ptr<const VehicleModel> model,
             double period, std::shared_ptr<const VehicleModel> reference_model) -> PyController* {
            return new PyControllerOf<I>(config, std::move(model), period,
                                         std::move(reference_model));
          }};
}

template <size_t... Is>
std::array<ClassSlot, sizeof...(Is)> class_slots(std::index_sequence<Is...>) {
  return {class_slot<Is>()...};
}

const std::array<ClassSlot, kMaxControllerClasses>& slots() {
  static const auto table = class_slots(std::make_index_sequence<kMaxControllerClasses>{});
  return table;
}

/// What a generated class's constructor knows: its slot, its type, the name its errors give
/// ("FdoNtsmc()"), and its gain keywords in the registry's order with their defaults.
struct ClassSpec {
  size_t slot = 0;
  std::string type;
  std::string origin;
  std::vector<std::string> keys;
  std::vector<double> defaults;
};

/// The constructor's body: the gains given, checked by the library, make the object that
/// `self` holds.
void construct(py::detail::value_and_holder& self, const ClassSpec& spec, const py::dict& gains,
               py::object model, Real period) {
  std::shared_ptr<const VehicleModel> nominal = model_arg(std::move(model));
  ControllerConfig config = config_from_gains(spec.type, gains, spec.origin, nominal->parameters());
  PyController* object =
      slots()[spec.slot].make(config, nominal, positive_arg(period, "control_period"), nullptr);
  self.value_ptr() = dynamic_cast<void*>(object);  // the most-derived object: the class's type
}

/// Defines cls.__init__(model=None, control_period=0.001, *, gain=default, ...) with the N
/// gains of `spec`, as py::init would: one C++ signature per number of gains, so that help()
/// and pybind11's errors show the gains by name.
template <size_t... Is>
void define_init(py::object cls, std::shared_ptr<const ClassSpec> spec, const std::string& doc,
                 std::index_sequence<Is...>) {
  const ClassSpec& s = *spec;
  cls.attr("__init__") = py::cpp_function(
      [spec](py::detail::value_and_holder& self, py::object model, Real period,
             GainArg<Is>... gains) {
        py::dict given;
        ((given[py::str(spec->keys[Is])] = gains.obj), ...);
        construct(self, *spec, given, std::move(model), period);
      },
      py::name("__init__"), py::is_method(cls),
      py::sibling(py::getattr(cls, "__init__", py::none())), py::detail::is_new_style_constructor(),
      "model"_a = py::none(), "control_period"_a = 1e-3, py::kw_only(),
      (py::arg(s.keys[Is].c_str()) = s.defaults[Is])..., doc.c_str());
}

template <size_t N>
void define_init_with(py::object cls, std::shared_ptr<const ClassSpec> spec,
                      const std::string& doc) {
  define_init(std::move(cls), std::move(spec), doc, std::make_index_sequence<N>{});
}

template <size_t... Ns>
auto init_definers(std::index_sequence<Ns...>) {
  return std::array{&define_init_with<Ns>...};
}

/// The class's docstring: the type's summary, its constructor, and each gain's meaning, unit
/// and rule, from the registry.
std::string class_doc(const ControllerType& type, const std::string& name) {
  std::string summary = type.summary;
  if (!summary.empty())
    summary[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(summary[0])));
  std::string signature = "model=None, control_period=0.001, *";
  for (const GainSectionSpec& section : type.sections)
    for (const GainSpec& g : section.gains)
      signature += ", " + g.key + "=" + number_text(g.default_value);
  std::string doc = "\n";  // (appended piece by piece: GCC 12 warns wrongly on a + b + c)
  doc += wrapped(summary + ".", "", "");
  doc += "\n\n";
  doc += wrapped(name + "(" + signature + ")", "", std::string(name.size() + 1, ' '));
  doc += "\n";
  doc += wrapped(
      "model: the controller's nominal model (None: the paper's vehicle); control_period: s. "
      "Each gain is one number for all N DOF of the model or N numbers. The gains by section "
      "of a scenario's controller, with their units:",
      "    ", "    ");
  for (const GainSectionSpec& section : type.sections) {
    doc += "\n    ";
    doc += section.name;
    doc += ":";
    for (const GainSpec& g : section.gains) {
      doc += "\n";
      doc += wrapped(g.key + " (" + g.unit + "): " + g.description + "; " + g.expected_text() + ".",
                     "      ", "          ");
    }
  }
  return doc;
}

/// The class of the `index`-th registered type, a subclass of Controller, added to `m`.
void bind_controller_class(py::module_& m, size_t index, const ControllerType& type) {
  const std::string name = class_name(type.name);
  if (py::hasattr(m, name.c_str()))
    throw std::logic_error("controller type '" + type.name + "': its Python class name '" + name +
                           "' is taken");
  auto spec = std::make_shared<ClassSpec>();
  spec->slot = index;
  spec->type = type.name;
  spec->origin = name + "()";
  for (const GainSectionSpec& section : type.sections)
    for (const GainSpec& g : section.gains) {
      spec->keys.push_back(g.key);
      spec->defaults.push_back(g.default_value);
    }
  static const auto definers = init_definers(std::make_index_sequence<kMaxClassGains + 1>{});
  if (spec->keys.size() >= definers.size())
    throw std::logic_error("controller type '" + type.name + "' has " +
                           std::to_string(spec->keys.size()) + " gains: its Python class takes " +
                           std::to_string(kMaxClassGains) +
                           " at most (kMaxClassGains in python/src/control.cpp)");
  const py::object cls = slots()[index].bind(m, name.c_str(), class_doc(type, name).c_str());
  definers[spec->keys.size()](cls, spec,
                              "A controller of type '" + type.name + "' in its reset state.");
}

/// Controller, then one subclass per registered type.
void bind_controllers(py::module_& m) {
  ControllerClass controller(m, "Controller", controller_doc().c_str());
  bind_controller_commands(controller);
  bind_controller_state(controller);
  const auto& registry = controller_registry();
  if (registry.size() > kMaxControllerClasses)
    throw std::logic_error(std::to_string(registry.size()) +
                           " controller types: " + std::to_string(kMaxControllerClasses) +
                           " at most get a Python class (kMaxControllerClasses in "
                           "python/src/control.cpp)");
  for (size_t i = 0; i < registry.size(); ++i) bind_controller_class(m, i, registry[i]);
}

}  // namespace

/// A controller config of `type` with the spec's defaults, changed by `gains` (name -> number
/// or N numbers; None keeps the default), for a controller whose own model is `model` (its
/// DOF set gives N). The gains are written as the JSON body of a scenario's controller, each
/// in its section (ntsmc, fdo, bsmc), and checked by the library as a scenario's controllers
/// are: one set of rules, InputError (a ValueError) naming `origin` and the key. Here only
/// the keyword names and that the values are numbers.
ControllerConfig config_from_gains(const std::string& type, const py::dict& gains,
                                   const std::string& origin, const VehicleParameters& model) {
  const std::vector<ControllerGainSection> sections = controller_gain_sections(type);
  py::dict body;
  body["type"] = type;
  if (!sections.empty()) {  // an unknown type: the library says which are known
    std::vector<std::string> allowed;
    for (const ControllerGainSection& section : sections)
      allowed.insert(allowed.end(), section.keys.begin(), section.keys.end());
    for (const auto& item : gains) {
      const std::string key = py::str(item.first).cast<std::string>();
      const auto section =
          std::find_if(sections.begin(), sections.end(), [&](const ControllerGainSection& s) {
            return std::find(s.keys.begin(), s.keys.end(), key) != s.keys.end();
          });
      if (section == sections.end())
        throw py::value_error("unknown gain '" + key + "' for a " + type +
                              " controller: expected one of: " + joined(allowed));
      if (item.second.is_none()) continue;
      if (!body.contains(section->name)) body[py::str(section->name)] = py::dict();
      // numbers (a list of them for an array): tolist() of float64 gives Python floats
      body[py::str(section->name)][py::str(key)] = float_array(item.second, key).attr("tolist")();
    }
  }
  const std::string text = py::module_::import("json").attr("dumps")(body).cast<std::string>();
  return load_controller_config_text(type, text, origin, model);
}

py::dict gains_dict(const ControllerConfig& c, DofSet dofs) {
  py::dict d;  // the registry's gains of the type, in its order (keys are unique per type)
  for (const GainValues::Entry& entry : c.gains.entries())
    d[py::str(entry.key)] = to_array(entry.value, dofs);
  return d;
}

std::unique_ptr<PyController> make_py_controller(
    const ControllerConfig& config, std::shared_ptr<const VehicleModel> model, double period,
    std::shared_ptr<const VehicleModel> reference_model) {
  const auto& registry = controller_registry();
  for (size_t i = 0; i < registry.size() && i < kMaxControllerClasses; ++i)
    if (registry[i].name == config.type)
      return std::unique_ptr<PyController>(
          slots()[i].make(config, std::move(model), period, std::move(reference_model)));
  // A type registered after the import, beyond the classes: the base class serves it.
  return std::make_unique<PyController>(config, std::move(model), period,
                                        std::move(reference_model));
}

void bind_control(py::module_& m) {
  std::vector<std::string> types;
  for (const ControllerType& t : controller_registry()) types.push_back("'" + t.name + "'");
  m.def(
      "controller_types", [] { return std::vector<std::string>(controller_types()); },
      ("The controller types the library knows, in the registry's order: [" + joined(types) + "].")
          .c_str());
  bind_observer(m);
  bind_tracking_error(m);
  bind_error_functions(m);
  bind_controllers(m);
}

}  // namespace uuvtrack::python
