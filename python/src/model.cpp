// The model block in Python: uuvtrack.VehicleModel (Fossen's 6-DOF model in the vehicle's DOF
// set) and the submodule uuvtrack._uuvtrack.gnc, the MSS / PythonVehicleSimulator GNC
// functions of include/uuvtrack/model/gnc.h under the same names and argument orders as PVS's
// gnc.py, taking anything numpy reads as float64 and returning numpy arrays (re-exported by
// python/uuvtrack/gnc.py: `import uuvtrack.gnc`, `from uuvtrack import gnc`).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "arrays.h"
#include "bindings.h"
#include "input_args.h"
#include "uuvtrack/actuation/fin_fields.h"
#include "uuvtrack/actuation/propeller_fields.h"
#include "uuvtrack/core/names.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/model/auv_plant.h"
#include "uuvtrack/model/gnc.h"
#include "uuvtrack/model/torpedo_hull_fields.h"
#include "uuvtrack/model/vehicle_model.h"
#include "uuvtrack/paper/builtin.h"

namespace py = pybind11;
using namespace py::literals;

namespace uuvtrack::python {

namespace {

constexpr const char* kPaperVehicle = "vehicles/paper-auv.yaml";

// ---- VehicleModel ----------------------------------------------------------------------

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
  py::dict out("name"_a = p.name, "source"_a = p.source, "dofs"_a = dof_name_list(p.dofs));
  for (const VehicleField& f : kVehicleFields)
    out[py::str(f.name)] = std::visit(
        [&p](auto member) -> py::object {
          if constexpr (std::is_same_v<decltype(member), double VehicleParameters::*>)
            return py::float_(p.*member);
          else
            return full_array(p.*member);
        },
        f.member);
  return out;
}

/// {name: unit} of every physical parameter (kVehicleFields), for the report.
py::dict parameter_units() {
  py::dict out;
  for (const VehicleField& f : kVehicleFields) out[py::str(f.name)] = f.unit;
  return out;
}

// ---- a torpedo AUV's state derivative -------------------------------------------------

/// The actuator vector of a torpedo AUV (its fins' deflections in rad, then rpm), (n,).
AuvActuators actuator_arg(py::handle obj, const std::string& name, const AuvPlant& plant) {
  const py::array_t<double> a = float_array(obj, name);
  const int n = plant.actuator_count();
  std::string names;
  for (const std::string& s : plant.actuator_names()) names += (names.empty() ? "" : ", ") + s;
  if (a.ndim() != 1 || a.shape(0) != n)
    throw py::value_error(name + ": expected shape (" + std::to_string(n) + ",) (" + names +
                          "), got " + shape_text(a));
  AuvActuators out(n);
  for (int k = 0; k < n; ++k) out[k] = a.at(k);
  check_finite(out.data(), n, name);
  return out;
}

AuvPlant plant_of(const VehicleModel& v) {
  if (!v.parameters().hull)
    throw py::value_error("vehicle '" + v.parameters().name +
                          "' has no fins or propeller (no hull): actuator_rates is a torpedo "
                          "AUV's (e.g. vehicles/remus100.yaml)");
  return AuvPlant(v.parameters());
}

/// nu_dot for any vehicle: a torpedo AUV's from its actuator states (the hull, fins and
/// propeller of auv_plant.h), another's from the force tau (and delta), both in the current
/// V_c (m/s) towards beta_c (rad, NED; horizontal, as PVS's).
py::array_t<double> any_nu_dot(const VehicleModel& v, py::handle eta_in, py::handle nu_in,
                               py::handle input, py::handle delta_in, py::handle V_c_in,
                               py::handle beta_c_in) {
  const DofSet dofs = v.dofs();
  const Vec6 eta = dof_arg(eta_in, "eta", dofs), nu = dof_arg(nu_in, "nu", dofs);
  const double V = scalar_arg(V_c_in, "V_c"), beta = scalar_arg(beta_c_in, "beta_c");
  const Vec3 v_c(V * std::cos(beta), V * std::sin(beta), 0.0);
  if (v.parameters().hull) {
    if (!delta_in.is_none())
      throw py::value_error("delta: a torpedo AUV's nu_dot takes no disturbance (vehicle '" +
                            v.parameters().name + "'): expected None");
    const AuvPlant plant(v.parameters());
    AuvState x = plant.rest(eta);
    x.nu = nu;
    x.a = actuator_arg(input, "u_actual", plant);
    return to_array(plant.derivative(x, x.a, v_c).nu_dot, dofs);
  }
  const Vec6 tau = dof_arg(input, "tau", dofs);
  const Vec6 d = delta_in.is_none() ? Vec6::Zero() : dof_arg(delta_in, "delta", dofs);
  if (V == 0.0) return to_array(v.nu_dot(eta, nu, tau, d), dofs);
  const Attitude attitude(eta);
  Vec6 nu_c = Vec6::Zero();
  nu_c.head<3>() = gnc::Rzyx(eta[kPhi], eta[kTheta], eta[kPsi]).transpose() * v_c;
  return to_array(v.nu_dot(attitude, nu, nu - nu_c.cwiseProduct(dofs.mask()), tau, d), dofs);
}

/// A hull's, fin's or propeller's numbers as its table gives them (core/param_field.h):
/// key -> value (a float, an int, a bool, a (3,) array or a text).
template <class Params, size_t N>
py::dict fields_dict(const Params& p, const std::array<ParamField<Params>, N>& fields) {
  py::dict out;
  for (const ParamField<Params>& f : fields)
    out[py::str(f.key)] = std::visit(
        [&p](auto member) -> py::object {
          if constexpr (std::is_same_v<decltype(member), Vec3 Params::*>)
            return full_array(p.*member);
          else
            return py::cast(p.*member);
        },
        f.member);
  return out;
}

template <class Params, size_t N>
py::dict field_units(const std::array<ParamField<Params>, N>& fields) {
  py::dict out;
  for (const ParamField<Params>& f : fields) out[py::str(f.key)] = f.unit;
  return out;
}

py::object hull_dict(const VehicleModel& v) {
  const auto& hull = v.parameters().hull;
  return hull ? py::object(fields_dict(*hull, kTorpedoHullFields)) : py::none();
}

py::list fins_list(const VehicleModel& v) {
  py::list out;
  for (const FinParams& f : v.parameters().fins) out.append(fields_dict(f, kFinFields));
  return out;
}

py::object propeller_dict(const VehicleModel& v) {
  const auto& propeller = v.parameters().propeller;
  return propeller ? py::object(fields_dict(*propeller, kPropellerFields)) : py::none();
}

/// {"hull": {key: unit}, "fin": {...}, "propeller": {...}}.
py::dict auv_units() {
  return py::dict("hull"_a = field_units(kTorpedoHullFields), "fin"_a = field_units(kFinFields),
                  "propeller"_a = field_units(kPropellerFields));
}

using VehicleClass = py::class_<VehicleModel, std::shared_ptr<VehicleModel>>;

/// VehicleModel: its constructor, its parameters and its mass matrices.
VehicleClass bind_vehicle_class(py::module_& m) {
  VehicleClass vehicle(m, "VehicleModel", R"doc(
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
      .def_static("parameter_units", &parameter_units,
                  "The unit of each physical parameter of `parameters` (dict name -> unit, "
                  "UTF-8), as the report shows them.")
      .def_property_readonly(
          "hull", &hull_dict,
          "A torpedo AUV's hull as its vehicle file's `hull:` gives it (dict key -> value, SI "
          "units, docs/auv.md; the slopes and limits as the loader derives them), or None.")
      .def_property_readonly(
          "fins", &fins_list,
          "A torpedo AUV's fins, one dict each as the vehicle file's `fins:` gives them "
          "(max_deflection in rad), [] for a vehicle without fins.")
      .def_property_readonly(
          "propeller", &propeller_dict,
          "A torpedo AUV's propeller as the vehicle file's `propeller:` gives it (kt_slope, "
          "kq_slope as given or derived from kt_max, kq_max at j_max), or None.")
      .def_static("auv_units", &auv_units,
                  "The unit of each key of `hull`, of a fin and of `propeller` (dict "
                  "{'hull': {key: unit}, 'fin': {...}, 'propeller': {...}}, UTF-8, '' for a "
                  "pure number).")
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
                             "True when M and D_L are diagonal (the paper's vehicle).");
  return vehicle;
}

/// VehicleModel's functions of the state: C, D, g, J and the equations of motion.
void bind_vehicle_dynamics(VehicleClass& vehicle) {
  vehicle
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
             OptionalArray delta, py::object V_c, py::object beta_c) {
            return any_nu_dot(v, eta, nu, tau, delta, V_c, beta_c);
          },
          "eta"_a, "nu"_a, "tau"_a, "delta"_a = py::none(), "V_c"_a = 0.0, "beta_c"_a = 0.0,
          "Kinetics, (N,). A force-driven vehicle: nu_dot = M^-1 (tau + M J^-1 delta - C nu - D "
          "nu - g) (Eq. 5 for the paper's vehicle), delta the disturbance as an inertial-frame "
          "acceleration (m/s^2, rad/s^2; None: zero). A torpedo AUV (a vehicle with a hull, "
          "e.g. vehicles/remus100.yaml): the third argument is u_actual, the actuators' states "
          "in the file's order ([delta_r (rad), delta_s (rad), n (rpm)] for REMUS 100), and "
          "nu_dot is PythonVehicleSimulator's remus100.dynamics() (docs/auv.md). V_c (m/s) and "
          "beta_c (rad, the direction it flows towards, NED) give a horizontal current, "
          "constant in NED.")
      .def(
          "nu_dot",
          [](const VehicleModel& v, ArrayLike eta, ArrayLike nu, ArrayLike u_actual,
             py::object V_c, py::object beta_c) {
            return any_nu_dot(v, eta, nu, u_actual, py::none(), V_c, beta_c);
          },
          "eta"_a, "nu"_a, "u_actual"_a, "V_c"_a = 0.0, "beta_c"_a = 0.0,
          "The same, for a torpedo AUV, with u_actual by name.")
      .def(
          "actuator_rates",
          [](const VehicleModel& v, ArrayLike u_actual, ArrayLike u_command) {
            const AuvPlant plant = plant_of(v);
            const AuvActuators a = actuator_arg(u_actual, "u_actual", plant);
            const AuvActuators c = actuator_arg(u_command, "u_command", plant);
            AuvState x = plant.rest();
            x.a = a;
            const AuvActuators rate = plant.derivative(x, c, Vec3::Zero()).a_dot;
            py::array_t<double> out(static_cast<py::ssize_t>(rate.size()));
            for (Eigen::Index i = 0; i < rate.size(); ++i) out.mutable_at(i) = rate[i];
            return out;
          },
          "u_actual"_a, "u_command"_a,
          "A torpedo AUV's actuator rates d u_actual / dt, (n,) (rad/s, rpm/s): each state "
          "follows its command by its first-order lag, (sat(c) - sat(a)) / T (docs/auv.md). "
          "ValueError for a vehicle without a hull.")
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
}

// ---- gnc -------------------------------------------------------------------------------

/// "(3,)" or "(6, 6)": the shape a fixed-size argument must have.
std::string expected_shape(int rows, int cols) {
  if (cols == 1) return "(" + std::to_string(rows) + ",)";
  return "(" + std::to_string(rows) + ", " + std::to_string(cols) + ")";
}

/// A (R,) argument (C == 1) or an (R, C) one: list, tuple or array of any real dtype, finite;
/// otherwise a ValueError naming the argument, the shape expected and the shape given.
template <int R, int C>
Eigen::Matrix<double, R, C> fixed_arg(py::handle obj, const std::string& name) {
  const py::array_t<double> a = float_array(obj, name);
  Eigen::Matrix<double, R, C> out;
  if constexpr (C == 1) {
    if (a.ndim() != 1 || a.shape(0) != R)
      throw py::value_error(name + ": expected shape " + expected_shape(R, 1) + ", got " +
                            shape_text(a));
    const auto r = a.unchecked<1>();
    for (int i = 0; i < R; ++i) out[i] = r(i);
  } else {
    if (a.ndim() != 2 || a.shape(0) != R || a.shape(1) != C)
      throw py::value_error(name + ": expected shape " + expected_shape(R, C) + ", got " +
                            shape_text(a));
    const auto r = a.unchecked<2>();
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) out(i, j) = r(i, j);
  }
  check_finite(out.data(), R * C, name);
  return out;
}

Vec3 vec3_arg(py::handle obj, const std::string& name) { return fixed_arg<3, 1>(obj, name); }
Vec6 vec6_arg(py::handle obj, const std::string& name) { return fixed_arg<6, 1>(obj, name); }

/// A new float64 array of shape (R,) for a vector, (R, C) for a matrix, C order.
template <int R, int C>
py::array_t<double> numpy(const Eigen::Matrix<double, R, C>& m) {
  if constexpr (C == 1) {
    py::array_t<double> a(R);
    auto w = a.mutable_unchecked<1>();
    for (int i = 0; i < R; ++i) w(i) = m[i];
    return a;
  } else {
    py::array_t<double> a({R, C});
    auto w = a.mutable_unchecked<2>();
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) w(i, j) = m(i, j);
    return a;
  }
}

/// ssa of a number (a float back) or element-wise of an array (an array of its shape back),
/// as PVS's ssa works on both.
py::object ssa_of(py::handle obj) {
  const py::array_t<double> in = float_array(obj, "angle");
  if (in.ndim() == 0) return py::float_(gnc::ssa(scalar_arg(obj, "angle")));
  const auto c = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(in);
  check_finite(c.data(), c.size(), "angle");
  py::array_t<double> out(std::vector<py::ssize_t>(c.shape(), c.shape() + c.ndim()));
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < c.size(); ++i) o[i] = gnc::ssa(c.data()[i]);
  return out;
}

/// m2c for a (6, 6) M and (6,) nu, or a (3, 3) M and nu = [u, v, r].
py::array_t<double> m2c_of(py::handle M_obj, py::handle nu_obj) {
  const py::array_t<double> M = float_array(M_obj, "M");
  if (M.ndim() == 2 && M.shape(0) == 6 && M.shape(1) == 6) {
    const py::array_t<double> nu = float_array(nu_obj, "nu");
    if (nu.ndim() != 1 || nu.shape(0) != 6)
      throw py::value_error("nu: expected shape (6,) with a (6, 6) M, got " + shape_text(nu));
    return numpy(gnc::m2c(fixed_arg<6, 6>(M_obj, "M"), vec6_arg(nu_obj, "nu")));
  }
  if (M.ndim() == 2 && M.shape(0) == 3 && M.shape(1) == 3) {
    const py::array_t<double> nu = float_array(nu_obj, "nu");
    if (nu.ndim() != 1 || nu.shape(0) != 3)
      throw py::value_error("nu: expected shape (3,) = [u, v, r] with a (3, 3) M, got " +
                            shape_text(nu));
    return numpy(gnc::m2c(fixed_arg<3, 3>(M_obj, "M"), vec3_arg(nu_obj, "nu")));
  }
  throw py::value_error("M: expected shape (6, 6) (6 DOF) or (3, 3) (surge, sway, yaw), got " +
                        shape_text(M));
}

/// Adds the submodule `gnc` to the extension module `m`.
void bind_gnc(py::module_& m) {
  py::module_ g = m.def_submodule(
      "gnc",
      "Fossen's GNC functions under their MSS / PythonVehicleSimulator names and argument "
      "orders (Fossen 2021, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd "
      "ed.). eta = [x, y, z, phi, theta, psi] (m, rad), nu = [u, v, w, p, q, r] (m/s, rad/s); "
      "SI units. Arguments: anything numpy reads as float64, finite; results: new numpy "
      "float64 arrays. A wrong shape or a non-number is a ValueError naming the argument. "
      "See docs/gnc.md.");

  g.def(
      "Smtrx", [](ArrayLike a) { return numpy(gnc::Smtrx(vec3_arg(a, "a"))); }, "a"_a,
      "S(a): the (3, 3) skew-symmetric matrix with S(a) @ b = cross(a, b) (Fossen 2021, "
      "Sec. 2.1). MSS/PVS Smtrx.");
  g.def(
      "Hmtrx", [](ArrayLike r) { return numpy(gnc::Hmtrx(vec3_arg(r, "r"))); }, "r"_a,
      "H(r) = [[I3, S(r).T], [0, I3]], (6, 6): the system transformation matrix for a point r "
      "(m, body frame) relative to CO; M_CO = H.T @ M_CG @ H for r = r_bg (Fossen 2021, Ch. 3). "
      "MSS/PVS Hmtrx.");
  g.def("ssa", &ssa_of, "angle"_a,
        "The smallest signed angle: angle (rad, a number or an array) mapped to [-pi, pi), as "
        "(angle + pi) % (2 pi) - pi. MSS/PVS ssa (radians only).");
  g.def(
      "Rzyx",
      [](Real phi, Real theta, Real psi) {
        return numpy(
            gnc::Rzyx(scalar_arg(phi, "phi"), scalar_arg(theta, "theta"), scalar_arg(psi, "psi")));
      },
      "phi"_a, "theta"_a, "psi"_a,
      "R = Rz(psi) Ry(theta) Rx(phi), (3, 3): the zyx rotation from BODY to NED, angles in rad "
      "(Fossen 2021, Sec. 2.2.1). MSS/PVS Rzyx.");
  g.def(
      "Tzyx",
      [](Real phi, Real theta) {
        return numpy(gnc::Tzyx(scalar_arg(phi, "phi"), scalar_arg(theta, "theta")));
      },
      "phi"_a, "theta"_a,
      "T, (3, 3), with [phi_dot, theta_dot, psi_dot] = T @ [p, q, r]; angles in rad; singular "
      "at theta = +-pi/2 (Fossen 2021, Sec. 2.2.1). MSS/PVS Tzyx.");
  g.def(
      "Tzyx_inv",
      [](Real phi, Real theta) {
        return numpy(gnc::Tzyx_inv(scalar_arg(phi, "phi"), scalar_arg(theta, "theta")));
      },
      "phi"_a, "theta"_a,
      "The inverse of Tzyx in closed form, (3, 3): [p, q, r] = T^-1 @ Euler-angle rates; "
      "defined at every angle (rad).");
  g.def(
      "eulerang",
      [](Real phi, Real theta, Real psi) {
        return numpy(gnc::eulerang(scalar_arg(phi, "phi"), scalar_arg(theta, "theta"),
                                   scalar_arg(psi, "psi")));
      },
      "phi"_a, "theta"_a, "psi"_a,
      "J = blockdiag(Rzyx, Tzyx), (6, 6), with eta_dot = J @ nu; angles in rad (Fossen 2021, "
      "Sec. 2.2.1). MSS eulerang returns [J, J11, J22]; this returns J only.");
  g.def(
      "eulerang_inv",
      [](Real phi, Real theta, Real psi) {
        return numpy(gnc::eulerang_inv(scalar_arg(phi, "phi"), scalar_arg(theta, "theta"),
                                       scalar_arg(psi, "psi")));
      },
      "phi"_a, "theta"_a, "psi"_a,
      "J^-1 = blockdiag(Rzyx.T, Tzyx_inv), (6, 6), in closed form: nu = J^-1 @ eta_dot.");
  g.def(
      "J_dot",
      [](ArrayLike eta, ArrayLike eta_dot) {
        return numpy(gnc::J_dot(vec6_arg(eta, "eta"), vec6_arg(eta_dot, "eta_dot")));
      },
      "eta"_a, "eta_dot"_a,
      "dJ/dt, (6, 6), analytic, at pose eta (6,) (m, rad) moving with eta_dot (6,) (m/s, "
      "rad/s); only the attitude parts enter. For eta_ddot = J @ nu_dot + J_dot @ nu.");
  g.def(
      "attitudeEuler",
      [](ArrayLike eta, ArrayLike nu, Real sampleTime) {
        return numpy(gnc::attitudeEuler(vec6_arg(eta, "eta"), vec6_arg(nu, "nu"),
                                        positive_arg(sampleTime, "sampleTime")));
      },
      "eta"_a, "nu"_a, "sampleTime"_a,
      "One forward-Euler step of eta_dot = J(eta) nu over sampleTime (s, > 0), as PVS "
      "attitudeEuler; returns the new eta (6,) and, unlike PVS, leaves the argument unchanged.");
  g.def("m2c", &m2c_of, "M"_a, "nu"_a,
        "C(nu), the Coriolis-centripetal matrix of an inertia matrix M (symmetrized first): "
        "(6, 6) for a (6, 6) M and nu = [u, v, w, p, q, r], or (3, 3) for a (3, 3) M and "
        "nu = [u, v, r] (Fossen 2021, Theorem 3.2). MSS/PVS m2c.");
  g.def(
      "gvect",
      [](Real W, Real B, Real theta, Real phi, ArrayLike r_bg, ArrayLike r_bb) {
        return numpy(gnc::gvect(scalar_arg(W, "W"), scalar_arg(B, "B"), scalar_arg(theta, "theta"),
                                scalar_arg(phi, "phi"), vec3_arg(r_bg, "r_bg"),
                                vec3_arg(r_bb, "r_bb")));
      },
      "W"_a, "B"_a, "theta"_a, "phi"_a, "r_bg"_a, "r_bb"_a,
      "g(eta), (6,): restoring forces and moments about CO (N, N m) of a submerged body of "
      "weight W and buoyancy B (N), at pitch theta and roll phi (rad; pitch BEFORE roll, as "
      "MSS/PVS), CG at r_bg and CB at r_bb (m, from CO, body frame) (Fossen 2021, Sec. 4.1). "
      "MSS/PVS gvect.");
}

}  // namespace

VehicleParameters paper_vehicle_parameters() {
  const std::optional<std::string_view> text = builtin_file(kPaperVehicle);
  if (!text) throw std::logic_error("the built-in paper vehicle is missing");
  return load_vehicle_text(std::string(*text), std::string("(built-in) ") + kPaperVehicle);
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

/// The controller's own model: a VehicleModel, or None for the paper's vehicle.
std::shared_ptr<const VehicleModel> model_arg(py::object model) {
  if (model.is_none()) return std::make_shared<VehicleModel>(paper_vehicle_parameters());
  if (!py::isinstance<VehicleModel>(model))
    throw py::value_error("model: expected a uuvtrack.VehicleModel or None, got " +
                          type_name(model));
  return model.cast<std::shared_ptr<VehicleModel>>();
}

void bind_model(py::module_& m) {
  VehicleClass vehicle = bind_vehicle_class(m);
  bind_vehicle_dynamics(vehicle);
  bind_gnc(m);  // uuvtrack._uuvtrack.gnc
}

}  // namespace uuvtrack::python
