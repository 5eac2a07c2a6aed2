#pragma once
// tests/data/pvs_remus100.json (see tests/data/README.md): PythonVehicleSimulator's REMUS 100
// model and hull functions, run unmodified, and the REMUS 100 hull of remus100.py in our terms.

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "uuvtrack/core/types.h"
#include "uuvtrack/model/torpedo_hull.h"

namespace uuvtrack::test {

inline const nlohmann::json& pvs_remus100_fixture() {
  static const nlohmann::json j = [] {
    const std::string path = std::string(UUVTRACK_SOURCE_DIR) + "/tests/data/pvs_remus100.json";
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    return nlohmann::json::parse(in);
  }();
  return j;
}

inline const nlohmann::json& pvs_remus100_cases(const std::string& section) {
  const nlohmann::json& c = pvs_remus100_fixture().at(section).at("cases");
  if (c.empty()) throw std::runtime_error("no cases in " + section);
  return c;
}

template <int N>
Eigen::Matrix<double, N, 1> json_vector(const nlohmann::json& j) {
  if (j.size() != static_cast<size_t>(N)) throw std::runtime_error("bad length: " + j.dump());
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = j.at(static_cast<size_t>(i)).get<double>();
  return v;
}

/// The fixture's current (V_c, beta_c) as a NED velocity, m/s.
inline Vec3 pvs_current(const nlohmann::json& c) {
  const double V = c.at("V_c").get<double>(), beta = c.at("beta_c").get<double>();
  return Vec3(V * std::cos(beta), V * std::sin(beta), 0);
}

/// remus100.py __init__'s hull (commit c717e07).
inline TorpedoHullParams pvs_remus100_hull() {
  TorpedoHullParams h;
  h.length = 1.6;
  h.diameter = 0.19;
  h.r_G = Vec3(0, 0, 0.02);
  h.r_B = Vec3(0, 0, 0);
  h.rho = 1026;
  h.g = 9.81;
  h.added_roll_inertia_ratio = 0.3;
  h.zero_munk_terms = true;
  h.T_surge = 20;
  h.T_sway = 20;
  h.T_heave = 20;
  h.zeta_roll = 0.3;
  h.zeta_pitch = 0.8;
  h.T_yaw = 1;
  h.linear_damping_fade = 3;
  h.wetted_area_ratio = 0.7;
  h.drag_coefficient = 0.42;
  return h;
}

/// max |actual - expected| <= rel max |expected| (the entries of a vector can cancel to near
/// zero: each is compared relative to the vector's largest).
template <typename A, typename B>
::testing::AssertionResult close_to_pvs(const A& actual, const B& expected, double rel) {
  const double scale = expected.cwiseAbs().maxCoeff();
  const double tol = rel * (scale > 0.0 ? scale : 1.0);
  const double err = (actual - expected).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |error| " << err << " > " << tol << "\nactual:   "
                                       << actual.transpose() << "\nexpected: "
                                       << expected.transpose();
}

}  // namespace uuvtrack::test
