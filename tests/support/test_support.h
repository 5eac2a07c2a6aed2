#pragma once
// Small helpers shared by the tests.

#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>

#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/io/scenario_loader.h"

namespace uuvtrack::test {

/// The source tree (scenarios/, vehicles/, studies/), as CMake gives it.
inline const std::string kSource = UUVTRACK_SOURCE_DIR;

/// True when two Eigen vectors of one size hold the same bits (not only equal values: -0 and 0
/// differ, a NaN equals itself).
template <typename Vector>
bool same_bits(const Vector& a, const Vector& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(),
                     sizeof(typename Vector::Scalar) * static_cast<std::size_t>(a.size())) == 0;
}

/// The paper's vehicle (vehicles/paper-auv.yaml, built in).
inline VehicleParameters paper_vehicle() {
  return load_vehicle_text(std::string(*builtin_file("vehicles/paper-auv.yaml")), "paper-auv.yaml");
}

/// A vehicle with everything Fossen's model has: r_G off the origin, products of inertia, a
/// full symmetric added mass, a full dissipative linear damping, buoyancy above gravity.
inline VehicleParameters full_vehicle() {
  VehicleParameters p;
  p.name = "full";
  p.dofs = DofSet::all();
  p.m = 30;
  p.r_G = Vec3(0.02, -0.01, 0.05);
  p.r_B = Vec3(0.01, 0.0, -0.03);
  p.I_o << 1.2, -0.05, 0.02, -0.05, 1.6, -0.03, 0.02, -0.03, 1.9;
  Mat6 a, d;  // fixed "random" entries in [-1, 1]
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      a(i, j) = std::sin(1.0 + 7.0 * i + 3.0 * j);
      d(i, j) = std::cos(2.0 + 5.0 * i + 11.0 * j);
    }
  p.M_A = 2.0 * Mat6::Identity() + 0.1 * a * a.transpose();
  p.D_L = 5.0 * Mat6::Identity() + 0.5 * (d - d.transpose());  // symmetric part 5 I
  p.D_quadratic << 20, 30, 30, 1, 2, 2;
  p.W = 294.0;
  p.B = 300.0;
  return p;
}

/// A built-in paper scenario with one line of its text replaced (the text must occur).
inline Scenario paper_scenario_with(int condition, const std::string& from, const std::string& to) {
  const std::string path = "scenarios/paper/condition" + std::to_string(condition) + ".yaml";
  std::string text(*builtin_file(path));
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test edit not found: " + from);
  text.replace(at, from.size(), to);
  return load_scenario_text(text, "edited " + path, "scenarios/paper", builtin_file_reader());
}

}  // namespace uuvtrack::test
