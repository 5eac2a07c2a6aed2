// uuvtrack._uuvtrack: the pybind11 extension behind the Python package. It binds the public
// API of include/uuvtrack/ (no logic of its own beyond argument checks), so that Python and
// the CLI compute the same numbers. The Python-facing conveniences (run(), paper(), result
// objects) live in python/uuvtrack/core.py.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "arrays.h"
#include "python_controller.h"
#include "uuvtrack/io/atomic_file.h"
#include "uuvtrack/control/laws/bsmc.h"
#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/control/controller_factory.h"
#include "uuvtrack/control/laws/fdo.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/names.h"
#include "uuvtrack/control/laws/ntsmc.h"
#include "uuvtrack/io/output_folder.h"
#include "uuvtrack/paper/paper_tables.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/simulation/shared_inputs.h"
#include "uuvtrack/simulation/simulation.h"
#include "uuvtrack/control/tracking_error.h"
#include "uuvtrack/io/trajectory_loader.h"
#include "uuvtrack/study/tuner.h"
#include "uuvtrack/model/vehicle_model.h"
#include "uuvtrack/core/version.h"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace py::literals;

namespace uuvtrack::python {

namespace {

constexpr const char* kPaperVehicle = "vehicles/paper-auv.yaml";

// ---- vehicle ---------------------------------------------------------------------------

VehicleParameters paper_vehicle_parameters() {
  const std::optional<std::string_view> text = builtin_file(kPaperVehicle);
  if (!text) throw std::logic_error("the built-in paper vehicle is missing");
  return load_vehicle_text(std::string(*text), std::string("(built-in) ") + kPaperVehicle);
}

/// Map keys of a dict (recursively) must be strings: json.dumps would turn 1 into "1" (then
/// "unknown key 'simulation.1'") and fail on a tuple with a raw TypeError.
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

std::shared_ptr<VehicleModel> make_vehicle(py::object source) {
  if (source.is_none()) return std::make_shared<VehicleModel>(paper_vehicle_parameters());
  if (py::isinstance<py::dict>(source)) {
    check_string_keys(source, "<dict>", "");
    // A mapping of parameters: JSON is YAML, so the file loader validates it.
    // numpy values: arrays and scalars both have tolist().
    const py::cpp_function plain([](py::handle v) -> py::object {
      if (py::hasattr(v, "tolist")) return v.attr("tolist")();
      return py::str(v);
    });
    const std::string text = py::module_::import("json")
                                 .attr("dumps")(source, "indent"_a = 2, "default"_a = plain)
                                 .cast<std::string>();
    return std::make_shared<VehicleModel>(load_vehicle_text(text, "<dict>"));
  }
  const py::object fspath = py::module_::import("os").attr("fspath");
  const std::string path = fspath(source).cast<std::string>();
  return std::make_shared<VehicleModel>(load_vehicle_file(path));
}

/// The vehicle's physical parameters as VehicleParameters holds them (SI units, Fossen's
/// matrices: M_A, D_L positive semi-definite), in all six DOF whatever the DOF set.
py::dict parameters_dict(const VehicleParameters& p) {
  return py::dict("name"_a = p.name, "source"_a = p.source, "dofs"_a = dof_name_list(p.dofs),
                  "m"_a = p.m, "W"_a = p.W, "B"_a = p.B, "r_G"_a = full_array(p.r_G),
                  "r_B"_a = full_array(p.r_B), "I_o"_a = full_array(p.I_o),
                  "M_A"_a = full_array(p.M_A), "D_L"_a = full_array(p.D_L),
                  "D_quadratic"_a = full_array(p.D_quadratic));
}

/// A DOF set given as None (the paper's five), a VehicleModel (its set) or a list of pose
/// names in Fossen's order, e.g. ['x', 'y', 'z', 'phi', 'theta', 'psi'].
DofSet dofs_arg(py::handle obj, const std::string& name) {
  if (obj.is_none()) return DofSet::paper();
  if (py::isinstance<VehicleModel>(obj)) return obj.cast<const VehicleModel&>().dofs();
  const std::string expected =
      name +
      ": expected None, a VehicleModel or a list of DOF names in the order x, y, z, phi, "
      "theta, psi";
  if (py::isinstance<py::str>(obj) || !py::isinstance<py::sequence>(obj))
    throw py::value_error(expected + ", got " + type_name(obj));
  unsigned bits = 0;
  int last = -1;
  for (const py::handle item : py::reinterpret_borrow<py::sequence>(obj)) {
    const std::string text = py::isinstance<py::str>(item) ? item.cast<std::string>() : "";
    int dof = -1;
    for (int i = 0; i < kMaxDofs; ++i)
      if (kPoseNames[static_cast<size_t>(i)] == text) dof = i;
    if (dof <= last) throw py::value_error(expected + ", got " + py::repr(obj).cast<std::string>());
    bits |= 1u << dof;
    last = dof;
  }
  if (bits == 0) throw py::value_error(expected + ", got an empty list");
  return DofSet::from_bits(bits);
}

// ---- gains -----------------------------------------------------------------------------

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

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

// ---- error system and observer ---------------------------------------------------------

/// A geometric reference (immutable, so shared freely between threads and runs).
struct PyTrajectory {
  std::shared_ptr<const Trajectory> trajectory;
};

/// The observer with the DOF set it observes (its vectors' length in Python).
struct PyObserver {
  FiniteTimeDisturbanceObserver observer;
  DofSet dofs;
};

// ---- controllers -----------------------------------------------------------------------

/// A controller together with its own nominal model (the J, M and Theta it computes with),
/// the model that turns an Eq. 11 reference (eta_d, nu_d, tau_d) into eta_d and its
/// derivatives, and the control period it runs at, so that Python calls it with states (not
/// error systems) and the observer state stays inside.
class PyController {
 public:
  PyController(ControllerConfig config, std::shared_ptr<const VehicleModel> model, double period,
               std::shared_ptr<const VehicleModel> reference_model = nullptr)
      : config_(std::move(config)),
        model_(std::move(model)),
        reference_model_(reference_model ? std::move(reference_model) : model_),
        period_(period),
        controller_(make_controller(config_)) {}
  virtual ~PyController() = default;

  void reset() {
    controller_->reset();
    pending_ = false;
    has_error_ = false;
  }

  DofSet dofs() const { return model_->dofs(); }

  /// The reference sample of an Eq. 11 reference state (eta_d, nu_d) driven by tau_d.
  ReferenceSample model_reference(const Vec6& eta_d, const Vec6& nu_d, const Vec6& tau_d) const {
    return model_reference_sample(*reference_model_, eta_d, Attitude(eta_d), nu_d, tau_d);
  }

  Vec6 compute(double t, const Vec6& eta, const Vec6& nu, const ReferenceSample& reference) {
    if (pending_)
      throw std::logic_error(
          "compute() called twice without applied(): call applied(tau) after each compute() "
          "(or use step(), which does both)");
    error_ = PyTrackingError{tracking_error(*model_, t, eta, nu, reference), model_};
    tau_ = controller_->compute(error_.e);
    t_ = t;
    pending_ = has_error_ = true;
    return tau_;
  }

  void applied(const std::optional<Vec6>& tau) {
    if (!pending_) throw std::logic_error("applied() needs a compute() before it");
    controller_->applied(error_.e, tau ? *tau : tau_, period_);
    pending_ = false;
  }

  const ControllerConfig& config() const { return config_; }
  const std::shared_ptr<const VehicleModel>& model() const { return model_; }
  const std::shared_ptr<const VehicleModel>& reference_model() const { return reference_model_; }
  double period() const { return period_; }
  double time() const { return t_; }
  bool pending() const { return pending_; }
  const Vec6& s() const { return controller_->s(); }
  const Vec6* z1() const { return controller_->disturbance_estimate(); }
  std::optional<PyTrackingError> last_error() const {
    return has_error_ ? std::optional<PyTrackingError>(error_) : std::nullopt;
  }

 private:
  ControllerConfig config_;
  std::shared_ptr<const VehicleModel> model_;
  std::shared_ptr<const VehicleModel> reference_model_;
  double period_;
  std::unique_ptr<Controller> controller_;
  PyTrackingError error_;
  Vec6 tau_ = Vec6::Zero();
  double t_ = 0;
  bool pending_ = false;
  bool has_error_ = false;
};

// One C++ type per Python class, so isinstance() and repr() say which controller it is.
class PyFdoNtsmc final : public PyController {
  using PyController::PyController;
};
class PyNtsmc final : public PyController {
  using PyController::PyController;
};
class PyBsmc final : public PyController {
  using PyController::PyController;
};

std::unique_ptr<PyController> make_py_controller(
    const ControllerConfig& config, std::shared_ptr<const VehicleModel> model, double period,
    std::shared_ptr<const VehicleModel> reference_model = nullptr) {
  if (config.type == "fdo-ntsmc")
    return std::make_unique<PyFdoNtsmc>(config, std::move(model), period,
                                        std::move(reference_model));
  if (config.type == "ntsmc")
    return std::make_unique<PyNtsmc>(config, std::move(model), period, std::move(reference_model));
  return std::make_unique<PyBsmc>(config, std::move(model), period, std::move(reference_model));
}

/// The controller's own model: a VehicleModel, or None for the paper's vehicle.
std::shared_ptr<const VehicleModel> model_arg(py::object model) {
  if (model.is_none()) return std::make_shared<VehicleModel>(paper_vehicle_parameters());
  if (!py::isinstance<VehicleModel>(model))
    throw py::value_error("model: expected a uuvtrack.VehicleModel or None, got " +
                          type_name(model));
  return model.cast<std::shared_ptr<VehicleModel>>();
}

/// A controller of `type` with `gains` for the model given as `model` (None: the paper's).
template <typename T>
std::unique_ptr<T> new_controller(const std::string& type, const py::dict& gains,
                                  const std::string& origin, py::object model, Real period) {
  std::shared_ptr<const VehicleModel> m = model_arg(std::move(model));
  ControllerConfig config = config_from_gains(type, gains, origin, m->parameters());
  return std::make_unique<T>(std::move(config), std::move(m),
                             positive_arg(period, "control_period"));
}

// ---- scenarios and runs ----------------------------------------------------------------

/// A loaded scenario. The lock serialises evaluation: user expressions (muParser) keep their
/// variable inside, so one scenario must not be evaluated from two threads at once.
struct PyScenario {
  std::shared_ptr<const Scenario> scenario;
  std::shared_ptr<VehicleModel> model;            ///< the plant
  std::shared_ptr<VehicleModel> reference_model;  ///< the model tau_d drives (Eq. 11)
  std::shared_ptr<std::mutex> lock = std::make_shared<std::mutex>();

  explicit PyScenario(Scenario s)
      : scenario(std::make_shared<const Scenario>(std::move(s))),
        model(std::make_shared<VehicleModel>(scenario->vehicle)),
        reference_model(std::make_shared<VehicleModel>(scenario->reference.model)) {}

  DofSet dofs() const { return scenario->dofs(); }

  /// The lock, taken with the GIL held; when another thread has it (running this scenario),
  /// waits with the GIL released so other Python threads go on.
  std::unique_lock<std::mutex> acquire() const {
    std::unique_lock<std::mutex> held(*lock, std::try_to_lock);
    if (!held.owns_lock()) {
      py::gil_scoped_release release;
      held.lock();
    }
    return held;
  }
};

/// One controller's run, with the scenario it ran (for writing it out).
struct PyRun {
  std::shared_ptr<const Scenario> scenario;
  RunResult result;
};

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

std::vector<RunResult> results_of(const std::vector<std::shared_ptr<PyRun>>& runs) {
  std::vector<RunResult> out;
  out.reserve(runs.size());
  for (const auto& r : runs) out.push_back(r->result);
  return out;
}

/// The log of a run as numpy arrays: t (n,) and (n, N) for every vector column, N the run's
/// DOF set's size (columns in the order of its DOFs).
py::dict log_arrays(const RunResult& r) {
  const py::ssize_t n = static_cast<py::ssize_t>(r.log.size());
  const DofSet dofs = r.dofs;
  const int width = dofs.size();
  py::array_t<double> t(n);
  double* tp = t.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) tp[i] = r.log[static_cast<size_t>(i)].t;
  py::dict out;
  out["t"] = t;
  const std::vector<std::pair<const char*, Vec6 LogRow::*>> fields{
      {"eta", &LogRow::eta},     {"eta_d", &LogRow::eta_d},
      {"nu", &LogRow::nu},       {"nu_d", &LogRow::nu_d},
      {"eta_e", &LogRow::eta_e}, {"omega_e", &LogRow::omega_e},
      {"tau", &LogRow::tau},     {"tau_cmd", &LogRow::tau_cmd},
      {"delta", &LogRow::delta}, {"z1", &LogRow::z1},
      {"s", &LogRow::s}};
  for (const auto& [name, member] : fields) {
    py::array_t<double> a({n, static_cast<py::ssize_t>(width)});
    double* p = a.mutable_data();
    for (py::ssize_t i = 0; i < n; ++i) {
      const Vec6& v = r.log[static_cast<size_t>(i)].*member;
      for (int k = 0; k < width; ++k) p[i * width + k] = v[dofs[k]];
    }
    out[name] = a;
  }
  return out;
}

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

/// The scenario the runs ran in: the one that lists Python controllers too, when the runs
/// were made with some (Scenario.simulate), else `s`'s.
const Scenario& scenario_of(const PyScenario& s, const std::vector<std::shared_ptr<PyRun>>& runs) {
  for (const std::shared_ptr<PyRun>& r : runs)
    if (r->scenario->controllers.size() > s.scenario->controllers.size()) return *r->scenario;
  return *s.scenario;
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

/// Runs `f` turning library errors into the Python exceptions the API documents:
/// file-system failures are OSError.
template <typename F>
auto with_os_errors(F&& f) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_OSError, e.what());
    throw py::error_already_set();
  }
}

}  // namespace

}  // namespace uuvtrack::python

void bind_gnc(pybind11::module_& m);  // python/src/gnc_bindings.cpp: uuvtrack._uuvtrack.gnc
namespace uuvtrack::python {
void bind_study(py::module_& m);  // python/src/study_bindings.cpp
}  // namespace uuvtrack::python

using namespace uuvtrack;
using namespace uuvtrack::python;

PYBIND11_MODULE(_uuvtrack, m) {
  m.doc() =
      "uuvtrack's C++ core, bound with pybind11. Use the package (``import uuvtrack``), which "
      "re-exports these classes and adds run() and paper(). All vectors are numpy float64 "
      "arrays of shape (N,), N the size of the vehicle's DOF set, in Fossen's order restricted "
      "to it: 5 for the paper's vehicle, x, y, z, theta, psi (pose) or u, v, w, q, r "
      "(velocity); 6 for a 6-DOF vehicle, x, y, z, phi, theta, psi or u, v, w, p, q, r. "
      "Matrices (N, N). SI units, angles in rad.";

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
  m.def("controller_types", &controller_types,
        "The controller types the library knows: ['fdo-ntsmc', 'ntsmc', 'bsmc'].");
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
  m.def(
      "check_string_keys",
      [](py::handle value, const std::string& origin) { check_string_keys(value, origin, ""); },
      "value"_a, "origin"_a,
      "InputError '<origin>: key K under PATH: keys must be strings' for the first dict key (at "
      "any depth) that is not a str.");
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

  // ---- VehicleModel ----
  py::class_<VehicleModel, std::shared_ptr<VehicleModel>> vehicle(m, "VehicleModel", R"doc(
Fossen's 6-DOF model of an underwater vehicle (docs/model.md section 7), in the vehicle's
DOF set: M = M_RB + M_A, C(nu) = C_RB(nu) + C_A(nu), D(nu) = D_L + D_NL(|nu|), g(eta) from
W, B, r_G, r_B, and J(eta) with ZYX Euler angles. The paper's vehicle (Eqs. 5-10) moves in
five DOF, x y z theta psi (roll removed); a 6-DOF vehicle in x y z phi theta psi. Const: it
holds parameters only, state is always passed in.

VehicleModel(source=None)
    source: None for the paper's vehicle (the built-in vehicles/paper-auv.yaml), a path
    (str or os.PathLike) to a vehicle YAML file, or a dict with the keys of such a file
    (m, W, B, I_y, X_udot, ..., or r_G, r_B, inertia, M_A, D_L, dofs; optional name,
    source), validated like a file.

Every vector has the length N of the DOF set (`dofs`), every matrix is N x N: pose eta
(NED inertial frame, z down; m and rad), body velocity nu (m/s and rad/s), force tau
(N and N m), all in Fossen's order restricted to the set; for the paper's vehicle
eta = [x, y, z, theta, psi], nu = [u, v, w, q, r], tau = [X, Y, Z, M, N].)doc");
  vehicle
      .def(py::init(&make_vehicle), "source"_a = py::none(),
           "Loads a vehicle: None (the paper's), a YAML file path, or a dict of its file's keys.")
      .def_property_readonly(
          "name", [](const VehicleModel& v) { return v.parameters().name; }, "The vehicle's name.")
      .def_property_readonly(
          "source", [](const VehicleModel& v) { return v.parameters().source; },
          "Where its numbers come from (citation).")
      .def_property_readonly(
          "dofs", [](const VehicleModel& v) { return dof_name_list(v.dofs()); },
          "The pose names of its DOF set, in order: the meaning of every vector's components, "
          "e.g. ['x', 'y', 'z', 'theta', 'psi'].")
      .def_property_readonly(
          "velocity_dofs",
          [](const VehicleModel& v) { return dof_name_list(v.dofs(), kVelocityNames); },
          "The body-velocity names of its DOF set, e.g. ['u', 'v', 'w', 'q', 'r'].")
      .def_property_readonly(
          "force_dofs", [](const VehicleModel& v) { return dof_name_list(v.dofs(), kForceNames); },
          "The force names of its DOF set, e.g. ['X', 'Y', 'Z', 'M', 'N'].")
      .def_property_readonly(
          "parameters", [](const VehicleModel& v) { return parameters_dict(v.parameters()); },
          "Its physical parameters, SI units, as the library holds them, in all six DOF "
          "whatever the DOF set (dict): name, source, dofs (pose names), m (kg), W and B (N), "
          "r_G and r_B (3,) (m, body frame), I_o (3, 3) (kg m^2, about the body origin), M_A "
          "(6, 6) added mass and D_L (6, 6) linear damping (Fossen's matrices, positive "
          "semi-definite, so X_udot = -M_A[0, 0]), D_quadratic (6,) (D_NL = "
          "diag(D_quadratic) |nu|).")
      .def_property_readonly(
          "M", [](const VehicleModel& v) { return to_array(v.M(), v.dofs()); },
          "M = M_RB + M_A on the DOF set, (N, N) (kg, kg m, kg m^2); symmetric positive "
          "definite, diagonal for the paper's vehicle (Eq. 6).")
      .def_property_readonly(
          "M_inv", [](const VehicleModel& v) { return to_array(v.M_inv(), v.dofs()); },
          "The inverse of M on the DOF set, (N, N).")
      .def_property_readonly(
          "M_RB", [](const VehicleModel& v) { return to_array(v.M_RB(), v.dofs()); },
          "The rigid-body part of M (Fossen 2021, eq. 3.44) on the DOF set, (N, N).")
      .def_property_readonly(
          "M_diagonal",
          [](const VehicleModel& v) { return to_array(Vec6(v.M().diagonal()), v.dofs()); },
          "The diagonal of M, (N,) (M itself need not be diagonal: see M).")
      .def_property_readonly("is_diagonal", &VehicleModel::is_diagonal,
                             "True when M and D_L are diagonal (the paper's vehicle).")
      .def(
          "C",
          [](const VehicleModel& v, ArrayLike nu) {
            return to_array(v.C(dof_arg(nu, "nu", v.dofs())), v.dofs());
          },
          "nu"_a,
          "C(nu) = C_RB(nu) + C_A(nu), (N, N): the Coriolis-centripetal matrix (Fossen's m2c; "
          "Eq. 7 for the paper's vehicle), skew-symmetric.")
      .def(
          "D",
          [](const VehicleModel& v, ArrayLike nu) {
            return to_array(v.D(dof_arg(nu, "nu", v.dofs())), v.dofs());
          },
          "nu"_a,
          "D(nu) = D_L + diag(D_quadratic) |nu|, (N, N): the damping matrix (Eq. 8 for the "
          "paper's vehicle), dissipative.")
      .def(
          "g",
          [](const VehicleModel& v, ArrayLike eta) {
            return to_array(v.g(dof_arg(eta, "eta", v.dofs())), v.dofs());
          },
          "eta"_a, "Restoring forces g(eta) (Fossen's gvect; Eq. 9), (N,), N and N m.")
      .def(
          "J",
          [](const VehicleModel& v, ArrayLike eta) {
            return to_array(v.J(dof_arg(eta, "eta", v.dofs())), v.dofs());
          },
          "eta"_a,
          "The kinematic matrix J(eta) = blockdiag(R_zyx, T_zyx) on the DOF set, (N, N): "
          "eta_dot = J(eta) nu (Eq. 10). Singular at theta = +-pi/2.")
      .def(
          "J_inv",
          [](const VehicleModel& v, ArrayLike eta) {
            return to_array(v.J_inv(dof_arg(eta, "eta", v.dofs())), v.dofs());
          },
          "eta"_a, "The analytic inverse of J(eta) on the DOF set: blockdiag(R^T, T^-1), (N, N).")
      .def(
          "J_dot",
          [](const VehicleModel& v, ArrayLike eta, ArrayLike eta_dot) {
            return to_array(
                v.J_dot(dof_arg(eta, "eta", v.dofs()), dof_arg(eta_dot, "eta_dot", v.dofs())),
                v.dofs());
          },
          "eta"_a, "eta_dot"_a,
          "dJ/dt along a motion with pose rate eta_dot (only the Euler angle rates matter), "
          "(N, N).")
      .def(
          "coriolis_damping_force",
          [](const VehicleModel& v, ArrayLike nu) {
            return to_array(v.coriolis_damping_force(dof_arg(nu, "nu", v.dofs())), v.dofs());
          },
          "nu"_a, "C(nu) nu + D(nu) nu, (N,), N and N m.")
      .def(
          "eta_dot",
          [](const VehicleModel& v, ArrayLike eta, ArrayLike nu) {
            const Vec6 e = dof_arg(eta, "eta", v.dofs());
            return to_array(v.J_times(Attitude(e), dof_arg(nu, "nu", v.dofs())), v.dofs());
          },
          "eta"_a, "nu"_a,
          "Kinematics: eta_dot = J(eta) nu, (N,) (computed as the simulator does).")
      .def(
          "nu_dot",
          [](const VehicleModel& v, ArrayLike eta, ArrayLike nu, ArrayLike tau,
             OptionalArray delta) {
            const DofSet dofs = v.dofs();
            const Vec6 d = delta.is_none() ? Vec6::Zero() : dof_arg(delta, "delta", dofs);
            return to_array(v.nu_dot(dof_arg(eta, "eta", dofs), dof_arg(nu, "nu", dofs),
                                     dof_arg(tau, "tau", dofs), d),
                            dofs);
          },
          "eta"_a, "nu"_a, "tau"_a, "delta"_a = py::none(),
          "Kinetics: nu_dot = M^-1 (tau + M J^-1 delta - C nu - D nu - g), (N,) (Eq. 5 for the "
          "paper's vehicle). delta is the disturbance as an inertial-frame acceleration (m/s^2, "
          "rad/s^2); None means zero.")
      .def(
          "dynamics",
          [](const VehicleModel& v, ArrayLike eta, ArrayLike nu, ArrayLike tau,
             OptionalArray delta) {
            const DofSet dofs = v.dofs();
            const Vec6 d = delta.is_none() ? Vec6::Zero() : dof_arg(delta, "delta", dofs);
            return to_array(v.nu_dot(dof_arg(eta, "eta", dofs), dof_arg(nu, "nu", dofs),
                                     dof_arg(tau, "tau", dofs), d),
                            dofs);
          },
          "eta"_a, "nu"_a, "tau"_a, "delta"_a = py::none(), "The same as nu_dot().")
      .def(
          "Theta",
          [](const VehicleModel& v, ArrayLike eta, ArrayLike nu) {
            return to_array(v.Theta(dof_arg(eta, "eta", v.dofs()), dof_arg(nu, "nu", v.dofs())),
                            v.dofs());
          },
          "eta"_a, "nu"_a,
          "Eq. 13: Theta(eta, nu) = -J M^-1 [(C + D) nu + g] + J_dot nu, (N,): the inertial "
          "acceleration without force and disturbance.")
      .def("__repr__", [](const VehicleModel& v) {
        return "VehicleModel('" + v.parameters().name +
               "', m = " + py::repr(py::float_(v.parameters().m)).cast<std::string>() +
               " kg, DOFs " + dof_names(v.dofs()) + ")";
      });

  // ---- FiniteTimeDisturbanceObserver ----
  py::class_<PyObserver>(m, "FiniteTimeDisturbanceObserver", R"doc(
The finite-time disturbance observer, FDO (Eqs. 17-18): Levant's second-order robust exact
differentiator run on the velocity error. z0 estimates omega_e, z1 the disturbance delta,
z2 its derivative. Explicit Euler steps.

FiniteTimeDisturbanceObserver(beta1=2.2, beta2=2.6, beta3=0.8, L=30, *, dofs=None)
    dofs: the DOFs observed: None for the paper's five (x, y, z, theta, psi), a VehicleModel
    (its DOF set) or a list of pose names in Fossen's order (e.g. ['x', 'y', 'z', 'phi',
    'theta', 'psi']); its vectors have that length N. Each gain is one number for all N DOF
    or N numbers; all positive.)doc")
      .def(py::init([](ArrayLike beta1, ArrayLike beta2, ArrayLike beta3, ArrayLike L,
                       py::object dofs) {
             const py::dict g("beta1"_a = beta1, "beta2"_a = beta2, "beta3"_a = beta3, "L"_a = L);
             VehicleParameters observed;  // only its DOF set matters for the gains
             observed.dofs = dofs_arg(dofs, "dofs");
             return PyObserver{
                 FiniteTimeDisturbanceObserver(fdo_gains(
                     config_from_gains("fdo-ntsmc", g, "FiniteTimeDisturbanceObserver()", observed)
                         .gains)),
                 observed.dofs};
           }),
           "beta1"_a = FdoGains{}.beta1[0], "beta2"_a = FdoGains{}.beta2[0],
           "beta3"_a = FdoGains{}.beta3[0], "L"_a = FdoGains{}.L[0], py::kw_only(),
           "dofs"_a = py::none(), "An observer with these gains, in the state z0 = z1 = z2 = 0.")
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
            const FdoGains& g = o.observer.gains();
            return py::dict("beta1"_a = to_array(g.beta1, o.dofs),
                            "beta2"_a = to_array(g.beta2, o.dofs),
                            "beta3"_a = to_array(g.beta3, o.dofs), "L"_a = to_array(g.L, o.dofs));
          },
          "The gains, each (N,): dict beta1, beta2, beta3, L.");

  // ---- TrackingError ----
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

  // ---- Trajectory ----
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

  // ---- controllers ----
  py::class_<PyController> controller(m, "Controller", R"doc(
A tracking controller bound to its own nominal model of the vehicle and a control period,
holding its own state (the FDO's, for FDO-NTSMC). Subclasses: FdoNtsmc, Ntsmc, Bsmc.

Controller(type, model=None, control_period=0.001, **gains)
    type: 'fdo-ntsmc', 'ntsmc' or 'bsmc'; model: the controller's nominal model, the
    VehicleModel it computes with (J, M, Theta; None: the paper's vehicle), which need not be
    the plant's; its DOF set fixes the length N of every vector; control_period: s, the dt
    of the observer's update; gains: as the subclass takes them, each one number or N (per
    DOF).

Use step() once per control instant (it computes tau and then tells the controller what was
applied), or compute() followed by applied() when something (a limit) changes tau between.
compute() and step() take the paper's Eq. 11 reference (eta_d, nu_d, tau_d);
compute_reference() and step_reference() a geometric one (eta_d, eta_d_dot, eta_d_ddot).)doc");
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
          "eta_d_dot, eta_d_ddot), then applied(tau_applied) as in step(); returns tau, (N,).")
      .def_property_readonly(
          "type", [](const PyController& c) { return c.config().type; },
          "'fdo-ntsmc', 'ntsmc' or 'bsmc'.")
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

  const NtsmcGains nd;
  const FdoGains fd;
  const BsmcGains bd;
  py::class_<PyFdoNtsmc, PyController>(m, "FdoNtsmc", R"doc(
FDO-NTSMC, the paper's method: nonsingular terminal sliding mode control (Eqs. 19-23) with
the finite-time disturbance observer's estimate z1 in the equivalent control.

FdoNtsmc(model=None, control_period=0.001, *, p=5, q=7, k=2, alpha=0.7, kappa=3.6,
         beta1=2.2, beta2=2.6, beta3=0.8, L=30)
    model: the controller's nominal model (None: the paper's vehicle). p, q odd positive
    integers with 1 < q/p < 2; 0 < alpha < 1; the rest positive. Each gain is one number for
    all N DOF of the model or N numbers.)doc")
      .def(py::init([](py::object model, Real period, ArrayLike p, ArrayLike q, ArrayLike k,
                       ArrayLike alpha, ArrayLike kappa, ArrayLike beta1, ArrayLike beta2,
                       ArrayLike beta3, ArrayLike L) {
             const py::dict g("p"_a = p, "q"_a = q, "k"_a = k, "alpha"_a = alpha, "kappa"_a = kappa,
                              "beta1"_a = beta1, "beta2"_a = beta2, "beta3"_a = beta3, "L"_a = L);
             return new_controller<PyFdoNtsmc>("fdo-ntsmc", g, "FdoNtsmc()", std::move(model),
                                               period);
           }),
           "model"_a = py::none(), "control_period"_a = 1e-3, py::kw_only(), "p"_a = nd.p[0],
           "q"_a = nd.q[0], "k"_a = nd.k[0], "alpha"_a = nd.alpha[0], "kappa"_a = nd.kappa[0],
           "beta1"_a = fd.beta1[0], "beta2"_a = fd.beta2[0], "beta3"_a = fd.beta3[0],
           "L"_a = fd.L[0], "An FDO-NTSMC controller in its reset state.");
  py::class_<PyNtsmc, PyController>(m, "Ntsmc", R"doc(
NTSMC, the paper's first baseline: the FDO-NTSMC law without the observer (z1 = 0).

Ntsmc(model=None, control_period=0.001, *, p=5, q=7, k=2, alpha=0.7, kappa=3.6)
    model: the controller's nominal model (None: the paper's vehicle).)doc")
      .def(py::init([](py::object model, Real period, ArrayLike p, ArrayLike q, ArrayLike k,
                       ArrayLike alpha, ArrayLike kappa) {
             const py::dict g("p"_a = p, "q"_a = q, "k"_a = k, "alpha"_a = alpha,
                              "kappa"_a = kappa);
             return new_controller<PyNtsmc>("ntsmc", g, "Ntsmc()", std::move(model), period);
           }),
           "model"_a = py::none(), "control_period"_a = 1e-3, py::kw_only(), "p"_a = nd.p[0],
           "q"_a = nd.q[0], "k"_a = nd.k[0], "alpha"_a = nd.alpha[0], "kappa"_a = nd.kappa[0],
           "An NTSMC controller in its reset state.");
  py::class_<PyBsmc, PyController>(m, "Bsmc", R"doc(
BSMC, the paper's second baseline (backstepping sliding mode control, docs/model.md
section 5): J M^-1 tau = -Theta_e - c1 omega_e - z1 - c2 z2 - eps sign(z2), z1 = eta_e,
z2 = omega_e + c1 z1 (sign replaced by sat(z2/phi) when phi > 0).

Bsmc(model=None, control_period=0.001, *, c1=1, c2=2, eps=1, phi=0)
    model: the controller's nominal model (None: the paper's vehicle).)doc")
      .def(py::init([](py::object model, Real period, ArrayLike c1, ArrayLike c2, ArrayLike eps,
                       ArrayLike phi) {
             const py::dict g("c1"_a = c1, "c2"_a = c2, "eps"_a = eps, "phi"_a = phi);
             return new_controller<PyBsmc>("bsmc", g, "Bsmc()", std::move(model), period);
           }),
           "model"_a = py::none(), "control_period"_a = 1e-3, py::kw_only(), "c1"_a = bd.c1[0],
           "c2"_a = bd.c2[0], "eps"_a = bd.eps[0], "phi"_a = bd.phi[0],
           "A BSMC controller in its reset state.");

  // ---- scenarios and runs ----
  py::class_<PyScenario>(m, "Scenario", R"doc(
A loaded, validated scenario: vehicle, time steps, initial states, reference input tau_d(t),
disturbance delta(t), actuator limits and the controllers to compare. Make one with
uuvtrack.load_scenario() (a path, YAML text or a dict) or Scenario.paper(n). Vectors have the
length N of its vehicle's DOF set (`dofs`).)doc")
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
          "(tau_d driving reference_vehicle from eta_d0, nu_d0).")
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
          "The names of its controllers, in order.")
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
          "A new controller object (FdoNtsmc, Ntsmc or Bsmc) with this scenario controller's "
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
      .def(
          "simulate",
          [](const PyScenario& s, const std::optional<std::vector<std::string>>& names,
             const std::vector<std::pair<std::string, py::object>>& custom) {
            std::vector<ControllerConfig> configs =
                names || custom.empty() ? selected_controllers(*s.scenario, names)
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
                c.model_description = "the plant's vehicle (a Python controller: " +
                                      type_name(object) + ")";
                extended->controllers.push_back(c);
              }
              scenario = extended;
            }
            std::vector<std::shared_ptr<PyRun>> runs;
            {
              py::gil_scoped_release release;
              const std::lock_guard<std::mutex> lock(*s.lock);
              // The reference and disturbance once for all controllers (shared_inputs.h)
              const SharedInputs shared = configs.size() + custom.size() > 1
                                              ? make_shared_inputs(*scenario)
                                              : SharedInputs{};
              for (const ControllerConfig& c : configs)
                runs.push_back(std::make_shared<PyRun>(
                    PyRun{scenario, simulate_interruptibly(*scenario, c, shared)}));
              for (const auto& [name, object] : custom) {
                const ControllerConfig& c = *scenario->find_controller(name);
                std::unique_ptr<Controller> law;
                {
                  py::gil_scoped_acquire gil;
                  law = std::make_unique<PythonObjectController>(
                      object, name, std::make_shared<VehicleModel>(c.model));
                }
                runs.push_back(std::make_shared<PyRun>(
                    PyRun{scenario, simulate_interruptibly(*scenario, c, shared, std::move(law))}));
              }
            }
            return runs;
          },
          "controllers"_a = py::none(), "custom"_a = std::vector<std::pair<std::string, py::object>>{},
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
      .def(
          "log", [](const PyRun& r) { return log_arrays(r.result); },
          "The logged samples as numpy arrays: t (n,) and eta, eta_d, nu, nu_d, eta_e, omega_e, "
          "tau, tau_cmd, delta, z1, s (n, N), N the DOF set's size (columns as in dofs).");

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
      "tune",
      [](const PyScenario& s, const std::string& name, const std::string& objective,
         std::optional<std::vector<double>> weights, double effort, double chattering, int budget,
         unsigned seed, bool per_dof) {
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
          history.append(py::dict("index"_a = e.index, "stage"_a = e.stage,
                                  "objective"_a = e.objective, "diverged"_a = e.diverged,
                                  "values"_a = e.values));
        py::list parameters;
        for (const TuneParameter& p : r.parameters) parameters.append(p.name());
        return py::dict(
            "controller"_a = r.controller, "type"_a = r.best.type,
            "start_gains"_a = gains_dict(r.start, dofs), "best_gains"_a = gains_dict(r.best, dofs),
            "start_objective"_a = r.start_objective, "best_objective"_a = r.best_objective,
            "parameters"_a = parameters, "history"_a = history,
            "methods"_a = py::make_tuple(r.global_method, r.local_method),
            "snippet"_a = tuned_gains_yaml(r, dofs), "history_csv"_a = tune_history_csv(r),
            "report"_a = tune_report_markdown(*s.scenario, r, start_run, best_run));
      },
      "scenario"_a, "controller"_a, "objective"_a = "ITAE", "weights"_a = py::none(),
      "effort"_a = 0.0, "chattering"_a = 0.0, "budget"_a = 100, "seed"_a = 1,
      "per_dof"_a = false,
      "Tunes one controller's gains as `uuvtrack tune` does (NLopt GN_ISRES then LN_BOBYQA); "
      "returns a dict (see uuvtrack.tune). The GIL is released while it runs; Ctrl-C stops it "
      "between simulations.");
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
  bind_gnc(m);  // uuvtrack._uuvtrack.gnc
  bind_study(m);
}
