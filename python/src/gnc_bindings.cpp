// uuvtrack._uuvtrack.gnc: the MSS / PythonVehicleSimulator GNC functions of
// include/uuvtrack/model/gnc.h, under the same names and argument orders as PVS's gnc.py, taking
// anything numpy reads as float64 and returning numpy arrays. Re-exported by
// python/uuvtrack/gnc.py (`import uuvtrack.gnc`, `from uuvtrack import gnc`).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "arrays.h"
#include "uuvtrack/model/gnc.h"

namespace uuvtrack::python {

namespace {

using namespace pybind11::literals;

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

}  // namespace

}  // namespace uuvtrack::python

/// Adds the submodule `gnc` to the extension module `m` (called from bindings.cpp).
void bind_gnc(pybind11::module_& m) {
  using namespace uuvtrack;
  using namespace uuvtrack::python;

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
