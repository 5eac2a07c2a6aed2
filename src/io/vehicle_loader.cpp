#include "io/vehicle_loader.h"

#include <fmt/format.h>

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <filesystem>
#include <limits>
#include <map>
#include <tuple>
#include <variant>

#include "io/auv_vehicle_loader.h"
#include "io/plant_yaml.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

using namespace yaml_reading;

namespace {

/// Every field read under its own key is a number.
constexpr bool rules_are_on_numbers() {
  for (const VehicleField& f : kVehicleFields)
    if (f.rule != VehicleField::Rule::kNone &&
        !std::holds_alternative<double VehicleParameters::*>(f.member))
      return false;
  return true;
}
static_assert(rules_are_on_numbers(), "kVehicleFields: a rule on a field that is not a number");

// Per DOF (Fossen's order): the added-mass, linear and quadratic damping derivatives, and the
// moment of inertia of the rotational DOFs.
const std::array<const char*, kMaxDofs> kAddedMass{"X_udot", "Y_vdot", "Z_wdot",
                                                   "K_pdot", "M_qdot", "N_rdot"};
const std::array<const char*, kMaxDofs> kLinearDamping{"X_u", "Y_v", "Z_w", "K_p", "M_q", "N_r"};
const std::array<const char*, kMaxDofs> kQuadraticDamping{"X_uu", "Y_vv", "Z_ww",
                                                          "K_pp", "M_qq", "N_rr"};
const std::array<const char*, 3> kInertia{"I_x", "I_y", "I_z"};

const std::string kSee = "(see README, Vehicle files)";

/// Standard gravity for the checks of W against m g, m/s^2.

/// A square matrix of n x n numbers, row by row.
template <int N>
Eigen::Matrix<double, N, N> matrix(const Where& w, const YAML::Node& node,
                                   const std::string& unit) {
  const std::string expected =
      fmt::format("a {0}x{0} matrix: a list of {0} rows of {0} numbers ({1})", N, unit);
  if (!node.IsSequence() || node.size() != N) fail(w, node, expected);
  Eigen::Matrix<double, N, N> m;
  for (size_t r = 0; r < N; ++r) {
    if (!node[r].IsSequence() || node[r].size() != N) fail(w.index(r), node[r], expected);
    for (size_t c = 0; c < N; ++c)
      m(static_cast<int>(r), static_cast<int>(c)) = number(w.index(r).index(c), node[r][c]);
  }
  return m;
}

Vec3 vec3(const Where& w, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 3) fail(w, node, "a list of 3 numbers [x, y, z] in m");
  Vec3 v;
  for (size_t i = 0; i < 3; ++i) v[static_cast<int>(i)] = number(w.index(i), node[i]);
  return v;
}

DofSet dof_set(const Where& w, const YAML::Node& node) {
  const std::string expected =
      "a list of DOF names: [x, y, z, phi, theta, psi], [x, y, z, theta, psi], [x, y, z, psi] "
      "or [x, y, psi]";
  if (!node.IsSequence()) fail(w, node, expected);
  unsigned bits = 0;
  for (size_t k = 0; k < node.size(); ++k) {
    const std::string name = node[k].IsScalar() ? node[k].Scalar() : "";
    int dof = -1;
    for (int i = 0; i < kMaxDofs; ++i)
      if (kPoseNames[static_cast<size_t>(i)] == name) dof = i;
    if (dof < 0 || (bits >> dof) != 0) fail(w, node, expected + ", in order");
    bits |= 1u << dof;
  }
  const DofSet dofs = DofSet::from_bits(bits);
  if (!is_supported_dof_set(dofs)) fail(w, node, expected);
  return dofs;
}

bool mentions_roll(const YAML::Node& root) {
  for (const char* k : {"I_x", "K_pdot", "K_p", "K_pp", "inertia", "M_A", "D_L"})
    if (root[k]) return true;
  return false;
}

/// The smallest eigenvalue of the symmetric part of m restricted to the DOF set.
double smallest_eigenvalue(const Mat6& m, DofSet dofs) {
  Eigen::MatrixXd r(dofs.size(), dofs.size());
  for (int a = 0; a < dofs.size(); ++a)
    for (int b = 0; b < dofs.size(); ++b)
      r(a, b) = 0.5 * (m(dofs[a], dofs[b]) + m(dofs[b], dofs[a]));
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(r, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}

/// An inertia tensor about the origin is physical: symmetric, positive definite, and its
/// principal moments A <= B <= C satisfy A + B >= C (no body has a moment larger than the sum of
/// the other two). Checked in full when the matrix is given or all three moments are; with a
/// moment left out (a DOF outside the set), the given ones are positive already.
void check_inertia(const Where& w, const YAML::Node& root, const Mat3& I, bool matrix_form) {
  const bool complete = matrix_form || (I(0, 0) > 0 && I(1, 1) > 0 && I(2, 2) > 0);
  if (!complete) return;
  // The key blamed: the matrix, else the moments' (and products') keys of the file.
  const std::string key = matrix_form ? "inertia" : "I_x";
  const YAML::Node node = matrix_form ? root["inertia"] : root["I_x"];
  const double scale = I.cwiseAbs().maxCoeff();
  if (matrix_form && !I.isApprox(I.transpose(), 1e-9))
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        if (I(a, b) != I(b, a))
          fail(w.child(key), node,
               fmt::format("a symmetric inertia matrix (its entries [{0}][{1}] = {2} and [{1}][{0}] "
                           "= {3} differ)",
                           a, b, I(a, b), I(b, a)));
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Mat3>(0.5 * (I + I.transpose()), Eigen::EigenvaluesOnly)
          .eigenvalues();  // ascending
  const std::string what = matrix_form ? "the inertia matrix" : "the inertia tensor of I_x, I_y, "
                                                                "I_z, I_xy, I_xz, I_yz";
  if (!(moments[0] > 0))
    fail(w.child(key), node,
         fmt::format("{} positive definite (its smallest principal moment is {:.6g} kg m^2)",
                     what, moments[0]));
  if (moments[0] + moments[1] < moments[2] * (1 - 1e-9) - 1e-12 * scale)
    fail(w.child(key), node,
         fmt::format("{} of a body: its principal moments {:.6g}, {:.6g}, {:.6g} kg m^2 break the "
                     "triangle inequality (the largest must be at most the sum of the other two)",
                     what, moments[0], moments[1], moments[2]));
}

}  // namespace

std::string dof_list(DofSet dofs, bool velocity) {
  std::string out;
  for (int i : dofs)
    out += (out.empty() ? "" : ", ") + std::string(velocity ? kVelocityNames[static_cast<size_t>(i)]
                                                            : kPoseNames[static_cast<size_t>(i)]);
  return out;
}

Vec6 dof_vector(const Where& w, const YAML::Node& node, DofSet dofs, const Check& ok,
                const std::string& expected, bool velocity) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != dofs.size())
    fail(w, node,
         fmt::format("a list of {} {} ({})", dofs.size(), expected, dof_list(dofs, velocity)));
  Vec6 v = Vec6::Zero();
  for (int k = 0; k < dofs.size(); ++k)
    v[dofs[k]] =
        checked_number(w.index(static_cast<size_t>(k)), node[static_cast<size_t>(k)], ok, expected);
  return v;
}

DofSet vehicle_dof_set(const YAML::Node& root, const std::string& origin) {
  const Where w{origin, ""};
  return root["dofs"] ? dof_set(w.child("dofs"), root["dofs"])
                      : (mentions_roll(root) ? DofSet::all() : DofSet::paper());
}

VehicleParameters vehicle_from_node(const YAML::Node& root, const std::string& origin,
                                    std::vector<std::string>* warnings) {
  if (is_auv_vehicle(root)) return auv_vehicle_from_node(root, origin);  // docs/auv.md
  const Where w{origin, ""};
  std::vector<std::string> allowed{"name", "source", "dofs"};
  for (const VehicleField& f : kVehicleFields)
    if (f.rule != VehicleField::Rule::kNone) allowed.push_back(f.name);
  allowed.insert(allowed.end(), {"r_G", "r_B", "z_B", "inertia", "I_xy", "I_xz", "I_yz", "M_A",
                                 "D_L", "tau_max", "thrusters", "W_differs_from_mg"});
  for (const auto* list : {&kAddedMass, &kLinearDamping, &kQuadraticDamping})
    allowed.insert(allowed.end(), list->begin(), list->end());
  allowed.insert(allowed.end(), kInertia.begin(), kInertia.end());
  // Every independent check (unknown keys, each key's type and range) runs, and their errors
  // are reported together at the end (ErrorList); a check that needs earlier values (the
  // inertia tensor, M positive definite) runs only when those values were read.
  ErrorList errors;
  errors.check([&] { check_keys(w, root, allowed); });

  VehicleParameters p;
  errors.check([&] {
    p.name = root["name"] ? text_value(w.child("name"), root["name"])
                          : std::filesystem::path(origin).stem().string();
  });
  errors.check([&] { p.source = root["source"] ? text_value(w.child("source"), root["source"]) : ""; });
  if (!errors.check([&] { p.dofs = vehicle_dof_set(root, origin); })) errors.throw_if_any();
  const DofSet dofs = p.dofs;
  const std::string for_dofs = fmt::format("for the DOF set [{}]", dof_list(dofs));

  const auto required = [&](const std::string& k, const Check& ok, const std::string& expected) {
    double v = 0;
    errors.check([&] {
      if (!root[k]) fail_missing(w, root, k, expected + " " + kSee);
      v = checked_number(w.child(k), root[k], ok, expected);
    });
    return v;
  };
  const auto optional = [&](const std::string& k, const Check& ok, const std::string& expected) {
    double v = 0;
    errors.check([&] { v = root[k] ? checked_number(w.child(k), root[k], ok, expected) : 0.0; });
    return v;
  };
  // Whether the key was read without an error (so that checks between keys can use it).
  const auto read = [&](double& out, const std::string& k, const Check& ok,
                        const std::string& expected) {
    const size_t before = errors.size();
    out = required(k, ok, expected);
    return errors.size() == before;
  };
  // The numbers under their own keys, as kVehicleFields says (m, W, B), and whether each was read.
  std::map<std::string, bool, std::less<>> was_read;
  for (const VehicleField& f : kVehicleFields)
    if (f.rule != VehicleField::Rule::kNone)
      was_read[f.name] =
          read(p.*std::get<double VehicleParameters::*>(f.member), f.name,
               f.rule == VehicleField::Rule::kPositive ? kPositive : kNonNegative, f.expected);
  const bool m_read = was_read["m"], W_read = was_read["W"], B_read = was_read["B"];
  // A force within 5 % of the mass's number is a mass in kg written where newtons are due
  // (W = 11.5 for a 11.5 kg vehicle whose weight is 112.8 N).
  // (Named copies, not structured bindings: clang 14, the fuzzers' compiler, cannot capture those.)
  for (const auto& entry : {std::tuple{"W", p.W, W_read}, std::tuple{"B", p.B, B_read}}) {
    const char* key = std::get<0>(entry);
    const double force = std::get<1>(entry);
    if (m_read && std::get<2>(entry) && std::abs(force - p.m) <= 0.05 * p.m)
      errors.check([&] {
        fail(w.child(key), root[key],
             fmt::format("a force in N, not a mass: {} = {:g} is within 5 % of m = {:g} kg; the "
                         "weight m g is {:.4g} N (g = 9.81 m/s^2)",
                         key, force, p.m, p.m * 9.81));
      });
  }
  // W is m g; a W far from it (a typo, another vehicle's weight, a g of 1) changes the
  // restoring forces silently, so it is a warning unless the file says why.
  std::string weight_reason;
  errors.check([&] {
    if (!root["W_differs_from_mg"]) return;
    weight_reason = text_value(w.child("W_differs_from_mg"), root["W_differs_from_mg"]);
    if (weight_reason.find_first_not_of(" \t") == std::string::npos)
      fail(w.child("W_differs_from_mg"), root["W_differs_from_mg"],
           "a text saying why W is not m g (e.g. \"m includes the entrained water\")");
  });
  if (m_read && W_read && warnings && weight_reason.empty()) {
    const double mg = p.m * kGravity;
    const double ratio = p.W / mg;
    if (std::abs(ratio - 1) > kWeightTolerance)
      warnings->push_back(fmt::format(
          "{}: key 'W': W = {:g} N is {:.3g} times m g = {:.4g} N (m = {:g} kg, g = {} m/s^2), "
          "more than {:g} % away: check W, or state the reason with W_differs_from_mg: \"...\"",
          location(w.child("W"), root["W"]), p.W, ratio, mg, p.m, kGravity,
          100 * kWeightTolerance));
  }
  errors.check([&] {
    if (root["r_G"]) p.r_G = vec3(w.child("r_G"), root["r_G"]);
  });
  errors.check([&] {
    if (root["r_B"] && root["z_B"])
      fail(w.child("z_B"), root["z_B"], "either r_B [x, y, z] or z_B (the older form), not both");
    if (root["r_B"]) p.r_B = vec3(w.child("r_B"), root["r_B"]);
    if (root["z_B"]) p.r_B = Vec3(0, 0, number(w.child("z_B"), root["z_B"]));
  });

  // Inertia about the origin: a matrix, or the moments (and optional products) of inertia.
  const size_t before_inertia = errors.size();
  if (root["inertia"]) {
    for (const char* k : {"I_x", "I_y", "I_z", "I_xy", "I_xz", "I_yz"})
      if (root[k])
        errors.check([&] {
          fail(w.child(k), root[k], "either the inertia matrix or I_x, I_y, I_z, not both");
        });
    errors.check([&] {
      p.I_o = matrix<3>(w.child("inertia"), root["inertia"], "kg m^2, about the body origin");
    });
  } else {
    for (int i = 0; i < 3; ++i) {
      const std::string k = kInertia[static_cast<size_t>(i)];
      p.I_o(i, i) =
          dofs.contains(kPhi + i)
              ? required(k, kPositive, "a positive moment of inertia in kg m^2 " + for_dofs)
              : optional(k, kPositive, "a positive moment of inertia in kg m^2");
    }
    // Fossen's I_o = [I_x -I_xy -I_xz; -I_xy I_y -I_yz; -I_xz -I_yz I_z]
    const double ixy = optional("I_xy", kAny, "a number"), ixz = optional("I_xz", kAny, "a number"),
                 iyz = optional("I_yz", kAny, "a number");
    p.I_o(0, 1) = p.I_o(1, 0) = -ixy;
    p.I_o(0, 2) = p.I_o(2, 0) = -ixz;
    p.I_o(1, 2) = p.I_o(2, 1) = -iyz;
  }
  if (errors.size() == before_inertia)
    errors.check([&] { check_inertia(w, root, p.I_o, static_cast<bool>(root["inertia"])); });

  // Added mass and linear damping: a full matrix, or the diagonal derivatives.
  const Check non_positive = [](double v) { return v <= 0; };
  const std::string derivative = "a damping derivative <= 0 (Fossen's sign convention)";
  const auto diagonal_or_matrix =
      [&](const char* matrix_key, const std::array<const char*, kMaxDofs>& keys, const Check& ok,
          const std::string& expected, const std::string& unit) {
        Mat6 out = Mat6::Zero();
        if (root[matrix_key]) {
          errors.check([&] {
            for (const char* k : keys)
              if (root[k])
                fail(w.child(k), root[k],
                     fmt::format("either the matrix {} or the derivatives {}, ..., not both",
                                 matrix_key, keys[0]));
            out = matrix<6>(w.child(matrix_key), root[matrix_key], unit);
            if (!out.isApprox(out.transpose(), 1e-9) && std::string(matrix_key) == "M_A")
              fail(w.child(matrix_key), root[matrix_key], "a symmetric matrix");
          });
          return out;
        }
        for (int i = 0; i < kMaxDofs; ++i) {
          const std::string k = keys[static_cast<size_t>(i)];
          out(i, i) = -(dofs.contains(i) ? required(k, ok, expected + " " + for_dofs)
                                         : optional(k, ok, expected));
        }
        return out;
      };
  p.M_A = diagonal_or_matrix("M_A", kAddedMass, kAny, "an added-mass derivative (usually <= 0)",
                             "Fossen's M_A: kg, kg m, kg m^2");
  p.D_L = diagonal_or_matrix("D_L", kLinearDamping, non_positive, derivative,
                             "Fossen's D: N s/m, N s, N m s/rad");
  for (int i = 0; i < kMaxDofs; ++i) {
    const std::string k = kQuadraticDamping[static_cast<size_t>(i)];
    p.D_quadratic[i] = -(dofs.contains(i) ? required(k, non_positive, derivative + " " + for_dofs)
                                          : optional(k, non_positive, derivative));
  }

  errors.check([&] {
    if (!root["tau_max"]) return;
    Vec6 limits = dof_vector(w.child("tau_max"), root["tau_max"], dofs, kPositive,
                             "positive limits (N, N m)");
    for (int i = 0; i < kMaxDofs; ++i)
      if (!dofs.contains(i)) limits[i] = std::numeric_limits<double>::infinity();
    p.tau_max = limits;
  });
  errors.check([&] { p.thrusters = plant_yaml::thrusters(w.child("thrusters"), root["thrusters"]); });
  errors.throw_if_any();  // the checks below need every value

  // M must be symmetric positive definite and the damping dissipative, on the DOF set.
  const VehicleModel model(p);
  const Mat6 M_full = model.M_RB() + p.M_A;
  if (const double low = smallest_eigenvalue(M_full, dofs); low <= 0) {
    std::string key = root["M_A"] ? "M_A" : "m";
    for (int i : dofs)
      if (M_full(i, i) <= 0 && !root["M_A"]) key = kAddedMass[static_cast<size_t>(i)];
    fail(w.child(key), root[key],
         fmt::format("parameters that keep M = M_RB + M_A positive definite {} (its smallest "
                     "eigenvalue is {:.6g})",
                     for_dofs, low));
  }
  if (const double low = smallest_eigenvalue(p.D_L, dofs); low < -1e-12 * (1 + p.D_L.norm())) {
    const std::string key = root["D_L"] ? "D_L" : "X_u";
    fail(w.child(key), root[key],
         fmt::format("a dissipative linear damping (D_L + D_L^T positive semi-definite {}; its "
                     "smallest eigenvalue is {:.6g})",
                     for_dofs, low));
  }
  return p;
}

}  // namespace uuvtrack
