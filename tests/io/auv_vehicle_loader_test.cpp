// The vehicle loader's `hull`, `fins` and `propeller` keys (src/io/auv_vehicle_loader.cpp): the
// shipped REMUS 100 file loads, and each kind of mistake is an InputError naming the file, the
// key, the value and what was expected.

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "uuvtrack/actuation/fin_fields.h"
#include "uuvtrack/actuation/propeller_fields.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/model/torpedo_hull_fields.h"

namespace uuvtrack {
namespace {

std::string remus100_text() {
  std::ifstream in(std::string(UUVTRACK_SOURCE_DIR) + "/vehicles/remus100.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The shipped file with `from` replaced by `to` (which must occur once).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = remus100_text();
  const size_t at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
    throw std::runtime_error("not once in remus100.yaml: " + from);
  return text.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    (void)load_vehicle_text(text, "remus.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AuvVehicleLoader, LoadsTheShippedFile) {
  const VehicleParameters v = load_vehicle_text(remus100_text(), "remus100.yaml");
  ASSERT_TRUE(v.hull.has_value());
  EXPECT_EQ(v.fins.size(), 2u);
  ASSERT_TRUE(v.propeller.has_value());
  EXPECT_NEAR(v.fins[0].max_deflection, 15 * kPi / 180, 1e-15);
  EXPECT_NEAR(v.propeller->kt_slope, (0.1798 - 0.4566) / 0.6632, 1e-15);
  EXPECT_NEAR(v.M_A(1, 1), 29.4376366157, 1e-9);
  EXPECT_TRUE(v.dofs == DofSet::all());
}

TEST(AuvVehicleLoader, MistakesNameFileKeyValueAndExpectation) {
  const struct {
    std::string from, to, key, expected;
  } cases[] = {
      {"  length: 1.6 ", "  lenght: 1.6 ", "hull.lenght", "did you mean 'length'"},
      {"  length: 1.6 ", "  length: -1.6 ", "hull.length", "> 0"},
      {"  diameter: 0.19 ", "  diameter: 2 ", "hull.diameter", "below the length"},
      {"  r_G: [0, 0, 0.02]", "  r_G: [0, 0, -0.02]", "hull.r_G", "CG below the CB"},
      {"  zero_munk_terms: true", "  zero_munk_terms: maybe", "hull.zero_munk_terms",
       "true or false"},
      {"    axis: [0, 0, -1]", "    axis: [1, 0, 0]", "fins[0].axis", "perpendicular"},
      {"    max_deflection_deg: 15  # deltaMax_r", "    max_deflection_deg: 95",
       "fins[0].max_deflection_deg", "below 90 deg"},
      {"  - name: stern_plane", "  - name: rudder", "fins[1].name", "no other fin"},
      {"  kt0: 0.4566 ", "  kt_slope: 1\n  kt0: 0.4566 ", "propeller.kt_slope", "not both"},
      {"  max_rpm: 1525 ", "  max_rpm: 0 ", "propeller.max_rpm", "> 0"},
      {"dofs: [x, y, z, phi, theta, psi]", "dofs: [x, y, z, theta, psi]", "dofs",
       "all six DOFs"},
  };
  for (const auto& c : cases) {
    const std::string message = error_of(edited(c.from, c.to));
    SCOPED_TRACE(c.to + " -> " + message);
    EXPECT_NE(message.find("remus.yaml:"), std::string::npos);
    EXPECT_NE(message.find("'" + c.key + "'"), std::string::npos);
    EXPECT_NE(message.find(c.expected), std::string::npos);
  }
}

TEST(AuvVehicleLoader, AMissingHullKeyIsNamed) {
  const std::string message = error_of(edited("  T_yaw: 1 ", "  # T_yaw: 1 "));
  EXPECT_NE(message.find("hull.T_yaw"), std::string::npos) << message;
  EXPECT_NE(message.find("missing"), std::string::npos) << message;
}

}  // namespace
}  // namespace uuvtrack

namespace uuvtrack {
namespace {

// A force controller must not run REMUS 100's rigid body with tau applied directly and call it
// "ok": the loader refuses it, naming the DOFs its actuators cannot reach
// (tests/simulation/auv_loop_test.cpp has the rest).
TEST(AuvVehicleLoader, AFullPoseControllerOnATorpedoAuvIsRefused) {
  const std::string scenario =
      "name: remus\nvehicle: vehicles/remus100.yaml\nsimulation: {horizon: 1}\n"
      "initial: {eta: [0, 0, 0, 0, 0, 0], nu: [0, 0, 0, 0, 0, 0]}\n"
      "reference: {setpoint: {depth: 5, heading_deg: 0, rpm: 1000}}\n"
      "controllers: {pid: {type: pid}}\n";
  try {
    (void)load_scenario_text(scenario, "remus-scenario.yaml", UUVTRACK_SOURCE_DIR);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("remus-scenario.yaml:6: key 'controllers.pid'"), std::string::npos) << m;
    EXPECT_NE(m.find("torpedo AUV"), std::string::npos) << m;
    EXPECT_NE(m.find("y, z and phi are unreachable"), std::string::npos) << m;
  }
}

/// Each positive number of a table (core/param_field.h) given as -1 in the shipped file, at
/// its key (indented by `indent` spaces) after the line `section`: the loader names the key
/// under `prefix` and says the table's expected text.
template <class Params, size_t N>
void expect_each_positive_row_checked(const std::array<ParamField<Params>, N>& fields,
                                      const std::string& section, const std::string& indent,
                                      const std::string& prefix) {
  int checked = 0;
  for (const ParamField<Params>& f : fields) {
    if (f.rule != FieldRule::kPositive) continue;
    const std::string line = "\n" + indent + f.key + ": ";
    std::string text = remus100_text();
    const size_t at = text.find(line, text.find("\n" + section));
    ASSERT_NE(at, std::string::npos) << f.key;
    const size_t end = text.find_first_of(" \n", at + line.size());
    text.replace(at + line.size(), end - at - line.size(), "-1");
    const std::string m = error_of(text);
    EXPECT_NE(m.find("key '" + prefix + f.key + "'"), std::string::npos) << m;
    EXPECT_NE(m.find(std::string("expected ") + f.expected), std::string::npos) << m;
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

TEST(AuvVehicleLoader, EachTableRowIsAKeyWithItsCheckAndMessage) {
  // The loader takes keys, checks and messages from the tables beside the structs.
  expect_each_positive_row_checked(kTorpedoHullFields, "hull:", "  ", "hull.");
  expect_each_positive_row_checked(kFinFields, "fins:", "    ", "fins[0].");
  expect_each_positive_row_checked(kPropellerFields, "propeller:", "  ", "propeller.");
  // An unknown key's message lists the table's keys in order (with the ones read its own way).
  const std::string m = error_of(edited("  kt0: 0.4566 ", "  kt00: 0.4566 "));
  EXPECT_NE(m.find("expected one of: diameter, kt0, kt_max, kt_slope, kq0, kq_max, kq_slope, "
                   "j_max, wake_fraction, thrust_deduction, roll_moment_factor, max_rpm, "
                   "time_constant"),
            std::string::npos)
      << m;
  // An optional row left out takes its table's default (the file has 0.056 and 0.1).
  std::string text = edited("  wake_fraction: 0.056 ", "  # wake_fraction: 0.056 ");
  text.insert(text.find("roll_moment_factor: 0.1 "), "# ");
  const VehicleParameters v = load_vehicle_text(text, "remus.yaml");
  EXPECT_EQ(v.propeller->wake_fraction, 0.0);
  EXPECT_EQ(v.propeller->roll_moment_factor, 1.0);
}

}  // namespace
}  // namespace uuvtrack
