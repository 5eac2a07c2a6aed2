#pragma once
/// Conversions between numpy and the library's fixed-size Eigen types, with the checks the
/// Python API promises: a wrong shape, a non-numeric dtype or a non-finite value is a
/// ValueError that names the argument ("eta: expected shape (5,) (x, y, z, theta, psi), got
/// (4,)"). Vectors have the length N of the vehicle's DOF set (5 for the paper's vehicle, 6
/// for a 6-DOF one), matrices N x N.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cmath>
#include <string>

#include "uuvtrack/core/types.h"

namespace uuvtrack::python {

namespace py = pybind11;

/// An argument taken as it comes (any Python object) and checked by the helpers below, which
/// know its name for the message. The kinds differ only in how help() shows their type.
enum class ArgKind { ArrayLike, Real, OptionalArray, TauApplied };
template <ArgKind K>
struct Arg {
  py::handle obj;
  operator py::handle() const { return obj; }  // NOLINT: used where a handle is expected
  bool is_none() const { return obj.is_none(); }
  PyObject* ptr() const { return obj.ptr(); }
};
using ArrayLike = Arg<ArgKind::ArrayLike>;          ///< an (N,) vector, or a gain (1 or N numbers)
using Real = Arg<ArgKind::Real>;                    ///< a number
using OptionalArray = Arg<ArgKind::OptionalArray>;  ///< an (N,) vector or None
using TauApplied = Arg<ArgKind::TauApplied>;        ///< an (N,) vector, a callable or None

/// numpy's way of writing a shape: "(4,)", "(5, 5)", "()".
inline std::string shape_text(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    if (i > 0) out += ", ";
    out += std::to_string(a.shape(i));
  }
  if (a.ndim() == 1) out += ",";
  return out + ")";
}

inline std::string type_name(py::handle obj) {
  return py::str(py::type::handle_of(obj).attr("__name__")).cast<std::string>();
}

/// `obj` as a float64 numpy array (no copy when it already is one), or a ValueError. A list
/// is judged by the dtype numpy gives it, as an array is: strings are refused either way
/// (a list of strings used to be converted to numbers, a string array refused).
inline py::array_t<double> float_array(py::handle obj, const std::string& name) {
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) || obj.is_none())
    throw py::value_error(name + ": expected numbers, got " + type_name(obj));
  const py::array any = py::isinstance<py::array>(obj) ? py::reinterpret_borrow<py::array>(obj)
                                                       : py::array::ensure(obj);
  if (!any)
    throw py::value_error(name + ": expected numbers, got " + type_name(obj) +
                          " that numpy cannot read as float64");
  const char kind = any.dtype().kind();
  if (kind == 'c') throw py::value_error(name + ": expected real numbers, got a complex array");
  if (kind == 'U' || kind == 'S')
    throw py::value_error(name + ": expected numbers, got strings (" + type_name(obj) + " of " +
                          py::str(any.dtype()).cast<std::string>() + ")");
  // A list of number-like objects (e.g. Fraction) is an object array: numpy converts them.
  const bool object_list = kind == 'O' && !py::isinstance<py::array>(obj);
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b' && !object_list)
    throw py::value_error(name + ": expected an array of numbers, got dtype " +
                          py::str(any.dtype()).cast<std::string>());
  auto a = py::array_t<double, py::array::forcecast>::ensure(any);
  if (!a)
    throw py::value_error(name + ": expected numbers, got " + type_name(obj) +
                          " that numpy cannot read as float64");
  return a;
}

/// Checks every value is finite; the message says which one is not.
inline void check_finite(const double* v, py::ssize_t n, const std::string& name) {
  for (py::ssize_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw py::value_error(name + ": non-finite value " + std::to_string(v[i]) + " at index " +
                            std::to_string(i));
}

/// "x, y, z, theta, psi": the pose names of a DOF set.
inline std::string dof_names(DofSet dofs) {
  std::string out;
  for (int i : dofs)
    out += (out.empty() ? "" : ", ") + std::string(kPoseNames[static_cast<size_t>(i)]);
  return out;
}

/// The pose names of a DOF set as a Python list, e.g. ['x', 'y', 'z', 'theta', 'psi'].
inline py::list dof_name_list(DofSet dofs,
                              const std::array<std::string_view, kMaxDofs>& names = kPoseNames) {
  py::list out;
  for (int i : dofs) out.append(py::str(std::string(names[static_cast<size_t>(i)])));
  return out;
}

/// A vector argument of the DOF set's length N (list, tuple or array; any real dtype),
/// finite, as a 6-vector in Fossen's order (zero outside the set). A wrong shape is a
/// ValueError naming the argument and the DOFs: "eta: expected shape (5,) (x, y, z, theta,
/// psi), got (4,)".
inline Vec6 dof_arg(py::handle obj, const std::string& name, DofSet dofs) {
  const py::array_t<double> a = float_array(obj, name);
  const int n = dofs.size();
  if (a.ndim() != 1 || a.shape(0) != n)
    throw py::value_error(name + ": expected shape (" + std::to_string(n) + ",) (" +
                          dof_names(dofs) + "), got " + shape_text(a));
  const auto r = a.unchecked<1>();
  double v[kMaxDofs] = {};
  for (int k = 0; k < n; ++k) v[k] = r(k);
  check_finite(v, n, name);
  Vec6 out = Vec6::Zero();
  for (int k = 0; k < n; ++k) out[dofs[k]] = v[k];
  return out;
}

/// A finite scalar argument (a Python number or a 0-d array).
inline double scalar_arg(py::handle obj, const std::string& name) {
  const py::array_t<double> a = float_array(obj, name);
  if (a.ndim() != 0 && !(a.ndim() == 1 && a.shape(0) == 1))
    throw py::value_error(name + ": expected a number, got shape " + shape_text(a));
  const double v = *a.data();
  if (!std::isfinite(v))
    throw py::value_error(name + ": expected a finite number, got " + std::to_string(v));
  return v;
}

/// A finite, strictly positive scalar (a time step, a period).
inline double positive_arg(py::handle obj, const std::string& name) {
  const double v = scalar_arg(obj, name);
  if (!(v > 0))
    throw py::value_error(name + ": expected a positive number, got " + std::to_string(v));
  return v;
}

/// A new (N,) float64 array: the components of v on the DOF set, in order.
inline py::array_t<double> to_array(const Vec6& v, DofSet dofs) {
  py::array_t<double> a(dofs.size());
  double* p = a.mutable_data();
  for (int k = 0; k < dofs.size(); ++k) p[k] = v[dofs[k]];
  return a;
}

/// A new (N, N) float64 array, C order: the rows and columns of m on the DOF set.
inline py::array_t<double> to_array(const Mat6& m, DofSet dofs) {
  const py::ssize_t n = dofs.size();
  py::array_t<double> a({n, n});
  auto w = a.mutable_unchecked<2>();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) w(i, j) = m(dofs[i], dofs[j]);
  return a;
}

/// A new float64 array of a fixed-size Eigen vector (R,) or matrix (R, C), C order, all of
/// it (physical parameters: r_G (3,), I_o (3, 3), M_A (6, 6), ...).
template <int R, int C>
py::array_t<double> full_array(const Eigen::Matrix<double, R, C>& m) {
  if constexpr (C == 1) {
    py::array_t<double> a(R);
    for (int i = 0; i < R; ++i) a.mutable_data()[i] = m[i];
    return a;
  } else {
    py::array_t<double> a({R, C});
    auto w = a.mutable_unchecked<2>();
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) w(i, j) = m(i, j);
    return a;
  }
}

}  // namespace uuvtrack::python

namespace pybind11::detail {

template <uuvtrack::python::ArgKind K>
struct type_caster<uuvtrack::python::Arg<K>> {
  static constexpr auto type_name() {
    using uuvtrack::python::ArgKind;
    if constexpr (K == ArgKind::ArrayLike)
      return const_name("ArrayLike");
    else if constexpr (K == ArgKind::Real)
      return const_name("float");
    else if constexpr (K == ArgKind::OptionalArray)
      return const_name("Optional[ArrayLike]");
    else
      return const_name("Union[ArrayLike, Callable[[numpy.ndarray], ArrayLike], None]");
  }
  PYBIND11_TYPE_CASTER(uuvtrack::python::Arg<K>, type_name());
  bool load(handle src, bool) {
    value.obj = src;
    return true;
  }
  static handle cast(const uuvtrack::python::Arg<K>& src, return_value_policy, handle) {
    return src.obj.inc_ref();
  }
};

}  // namespace pybind11::detail
