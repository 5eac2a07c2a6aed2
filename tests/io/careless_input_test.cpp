// Careless input a new user makes: a mass written where a force is due, a mistyped key (the
// message suggests the nearest one), and a file with several mistakes (all are reported).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "uuvtrack/core/input_error.h"
#include "support/cli_helpers.h"
#include "uuvtrack/io/scenario_loader.h"

namespace uuvtrack {
namespace {

std::string paper_vehicle() {
  std::ifstream in(std::filesystem::path(UUVTRACK_SOURCE_DIR) / "vehicles/paper-auv.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The paper's vehicle with the line starting `key:` replaced by `line`.
std::string with_line(const std::string& key, const std::string& line) {
  const std::string text = paper_vehicle();
  const std::regex pattern("(^|\n)" + key + ":[^\n]*");
  EXPECT_TRUE(std::regex_search(text, pattern)) << key;
  return std::regex_replace(text, pattern, "$1" + line, std::regex_constants::format_first_only);
}

std::string vehicle_error_of(const std::string& text) {
  try {
    load_vehicle_text(text, "v.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(CarelessInput, TheFileAsShippedLoads) { EXPECT_NO_THROW(load_vehicle_text(paper_vehicle(), "v.yaml")); }

TEST(CarelessInput, AWeightWrittenInKilogramsIsRefusedNamingBoth) {
  // m = 185 kg: W = 185 (or 190, within 5 %) is a mass; the weight is 1815 N.
  for (const std::string w : {"W: 185", "W: 190"}) {
    const std::string e = vehicle_error_of(with_line("W", w));
    EXPECT_NE(e.find("key 'W'"), std::string::npos) << e;
    EXPECT_NE(e.find("m = 185 kg"), std::string::npos) << e;
    EXPECT_NE(e.find("1815 N"), std::string::npos) << e;
  }
  const std::string b = vehicle_error_of(with_line("B", "B: 180"));
  EXPECT_NE(b.find("key 'B'"), std::string::npos) << b;
  // Outside 5 %: a light, positively buoyant vehicle is not refused.
  EXPECT_NO_THROW(load_vehicle_text(with_line("B", "B: 170"), "v.yaml"));
}

TEST(CarelessInput, AnUnknownKeySuggestsTheNearestKnownOne) {
  const std::string e = vehicle_error_of(with_line("X_uu", "X_uuu: -100"));
  EXPECT_NE(e.find("unknown key 'X_uuu': did you mean 'X_uu'?"), std::string::npos) << e;
  // Nothing near: no suggestion, the list as before.
  const std::string far = vehicle_error_of(paper_vehicle() + "colour: yellow\n");
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(far.find("unknown key 'colour': expected one of:"), std::string::npos) << far;
}

/// The lines of a message.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// The paper's vehicle with five independent mistakes, on lines 13, 31, 32, and two more.
std::string five_mistakes() {
  std::string text = with_line("W", "W: 185");      // a mass where a force is due
  text = std::regex_replace(text, std::regex("\nB:[^\n]*"), "\nB: -4",
                            std::regex_constants::format_first_only);  // a negative force
  text = std::regex_replace(text, std::regex("\nI_z:[^\n]*"), "\nI_z: heavy",
                            std::regex_constants::format_first_only);  // not a number
  text = std::regex_replace(text, std::regex("\nX_u:[^\n]*"), "\nX_u: 70",
                            std::regex_constants::format_first_only);  // the wrong sign
  return text + "X_uuu: -3\n";                                        // a typo
}

TEST(CarelessInput, AFileWithFiveMistakesGetsFiveMessagesInOneLoad) {
  const std::vector<std::string> lines = lines_of(vehicle_error_of(five_mistakes()));
  ASSERT_EQ(lines.size(), 5u) << vehicle_error_of(five_mistakes());
  const std::vector<std::string> keys{"key 'W'", "key 'B'", "key 'I_z'", "key 'X_u'",
                                      "unknown key 'X_uuu'"};
  for (const std::string& key : keys) {
    const auto it = std::find_if(lines.begin(), lines.end(), [&](const std::string& l) {
      return l.find(key) != std::string::npos;
    });
    ASSERT_NE(it, lines.end()) << key;
    EXPECT_TRUE(std::regex_search(*it, std::regex("^v\\.yaml:[0-9]+: "))) << *it;
  }
  // In the file's order of lines.
  long last = 0;
  for (const std::string& l : lines) {
    const long line = std::stol(l.substr(std::string("v.yaml:").size()));
    EXPECT_GT(line, last) << l;
    last = line;
  }
}

TEST(CarelessInput, AtMostTwentyErrorsAreListedAndTheRestCounted) {
  std::string text = paper_vehicle();
  for (int i = 0; i < 25; ++i) text += "colour" + std::to_string(i) + ": red\n";
  const std::vector<std::string> lines = lines_of(vehicle_error_of(text));
  ASSERT_EQ(lines.size(), 21u);
  EXPECT_EQ(lines.back(), "... and 5 more errors");
  EXPECT_NE(lines[0].find("unknown key 'colour0'"), std::string::npos) << lines[0];
}

TEST(CarelessInput, AScenarioReportsTheMistakesOfEverySection) {
  const std::string scenario =
      "vehicle: " + (std::filesystem::path(UUVTRACK_SOURCE_DIR) / "vehicles/paper-auv.yaml").string() +
      "\n"
      "simulation: {horizon: -1}\n"
      "initial: {eta: [0, 0, 0, 0, 0], eta_d: [0, 0, 0, 0, 0]}\n"
      "reference: {tau_d: [0, 0, 0, 0, 0]}\n"
      "seed: -3\n"
      "controllers:\n"
      "  ntsmc: {ntsmc: {kappa: -1, kapa: 2}}\n"
      "  bsmc: {bsmc: {c1: -1}}\n";
  std::string message;
  try {
    load_scenario_text(scenario, "s.yaml", ".");
  } catch (const InputError& e) {
    message = e.what();
  }
  const std::vector<std::string> lines = lines_of(message);
  ASSERT_EQ(lines.size(), 5u) << message;
  for (const std::string key : {"simulation.horizon", "'seed'", "ntsmc.ntsmc.kappa'",
                                "ntsmc.ntsmc.kapa'", "bsmc.bsmc.c1"})
    EXPECT_NE(message.find(key), std::string::npos) << key << "\n" << message;
}

TEST(CarelessInput, AGainSectionThatIsNotAMapIsAnInputErrorNamingIt) {
  // Found by scripts/fuzz: `bsmc: 3` made yaml-cpp throw BadSubscript past the loader, which
  // aborted the fuzzer and gave the CLI a message without the file's name.
  for (const std::string body : {"3", "[1, 2]", "RK4 step"}) {
    const std::string scenario =
        "vehicle: " + (std::filesystem::path(UUVTRACK_SOURCE_DIR) / "vehicles/paper-auv.yaml").string() +
        "\n"
        "initial: {eta: [0, 0, 0, 0, 0], eta_d: [0, 0, 0, 0, 0]}\n"
        "reference: {tau_d: [0, 0, 0, 0, 0]}\n"
        "controllers:\n"
        "  bsmc: {bsmc: " + body + "}\n";
    std::string message;
    try {
      load_scenario_text(scenario, "s.yaml", ".");
    } catch (const InputError& e) {
      message = e.what();
    }
    EXPECT_NE(message.find("s.yaml"), std::string::npos) << body << "\n" << message;
    EXPECT_NE(message.find("bsmc.bsmc"), std::string::npos) << body << "\n" << message;
    EXPECT_NE(message.find("map"), std::string::npos) << body << "\n" << message;
  }
}

TEST(CarelessInput, AWeightFarFromMgWarnsUnlessTheFileSaysWhy) {
  std::vector<std::string> warnings;
  load_vehicle_text(paper_vehicle(), "v.yaml", &warnings);  // W = 1813 N, m g = 1815 N
  EXPECT_TRUE(warnings.empty());
  load_vehicle_text(with_line("W", "W: 1500"), "v.yaml", &warnings);  // 0.83 m g
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(std::regex_search(warnings[0], std::regex("^v\\.yaml:[0-9]+: key 'W': ")))
      << warnings[0];
  EXPECT_NE(warnings[0].find("W_differs_from_mg"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("1815"), std::string::npos) << warnings[0];
  warnings.clear();
  load_vehicle_text(with_line("W", "W: 1500\nW_differs_from_mg: \"a test of the reason\""),
                    "v.yaml", &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings[0];
  // An empty reason is no reason.
  EXPECT_NE(vehicle_error_of(with_line("W", "W: 1500\nW_differs_from_mg: \" \"")).find("W_differs_from_mg"),
            std::string::npos);
}

TEST(CarelessInput, AScenarioCarriesItsVehiclesWarnings) {
  cli_test::TempDir dir;
  const std::string vehicle = (dir / "v.yaml").string();
  cli_test::write_text(vehicle, with_line("W", "W: 2500"));
  const Scenario s = load_scenario_text(
      "vehicle: " + vehicle + "\ninitial: {eta: [0, 0, 0, 0, 0], eta_d: [0, 0, 0, 0, 0]}\n"
      "reference: {tau_d: [0, 0, 0, 0, 0]}\ncontrollers: {ntsmc: {}}\n",
      "s.yaml", ".");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("key 'W'"), std::string::npos) << s.warnings[0];
}

/// A small REMUS-like vehicle, 4-DOF [x, y, z, psi], with `thrusters` (YAML list items).
std::string four_dof_vehicle(const std::string& thrusters) {
  return "name: one-thruster\ndofs: [x, y, z, psi]\nm: 30\nW: 294.3\nB: 294.3\nI_z: 3.5\n"
         "X_udot: -1\nY_vdot: -35\nZ_wdot: -35\nN_rdot: -4\n"
         "X_u: -2\nY_v: -20\nZ_w: -20\nN_r: -3\nX_uu: -3\nY_vv: -130\nZ_ww: -130\nN_rr: -10\n"
         "thrusters:\n" + thrusters;
}

std::string reach_error(const std::string& vehicle_text) {
  cli_test::TempDir dir;
  const std::string vehicle = (dir / "v.yaml").string();
  cli_test::write_text(vehicle, vehicle_text);
  try {
    load_scenario_text("vehicle: " + vehicle +
                           "\ninitial: {eta: [0, 0, 0, 0], eta_d: [0, 0, 0, 0]}\n"
                           "reference: {tau_d: [0, 0, 0, 0]}\ncontrollers: {ntsmc: {}}\n",
                       "s.yaml", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CarelessInput, ControllerDofsTheThrustersCannotReachAreRefused) {
  // One stern thruster along x: y, z and psi are out of reach.
  const std::string stern = reach_error(four_dof_vehicle(
      "  - {name: stern, r: [-0.8, 0, 0], direction: [1, 0, 0], f_min: -50, f_max: 50}\n"));
  EXPECT_NE(stern.find("s.yaml:4: key 'controllers'"), std::string::npos) << stern;
  EXPECT_NE(stern.find("cannot reach y, z, psi"), std::string::npos) << stern;
  EXPECT_NE(stern.find("act in: x"), std::string::npos) << stern;
  // Two thrusters reach x and psi (a differential pair) but not y or z.
  const std::string pair = reach_error(four_dof_vehicle(
      "  - {name: port, r: [-0.8, -0.2, 0], direction: [1, 0, 0], f_min: -50, f_max: 50}\n"
      "  - {name: starboard, r: [-0.8, 0.2, 0], direction: [1, 0, 0], f_min: -50, f_max: 50}\n"));
  EXPECT_NE(pair.find("cannot reach y, z:"), std::string::npos) << pair;
  // A lateral thruster off the centre gives y and psi together only (rank 1 in {y, psi}): both
  // are named, and z; x is reached by the stern thruster.
  const std::string coupled = reach_error(four_dof_vehicle(
      "  - {name: stern, r: [-0.8, 0, 0], direction: [1, 0, 0], f_min: -50, f_max: 50}\n"
      "  - {name: bow, r: [0.5, 0, 0], direction: [0, 1, 0], f_min: -50, f_max: 50}\n"));
  EXPECT_NE(coupled.find("cannot reach y, z, psi"), std::string::npos) << coupled;
  // A full layout reaches all four: it loads.
  EXPECT_EQ(reach_error(four_dof_vehicle(
                "  - {name: port, r: [-0.8, -0.2, 0], direction: [1, 0, 0], f_min: -50, f_max: 50}\n"
                "  - {name: starboard, r: [-0.8, 0.2, 0], direction: [1, 0, 0], f_min: -50, f_max: 50}\n"
                "  - {name: lateral, r: [0, 0, 0], direction: [0, 1, 0], f_min: -50, f_max: 50}\n"
                "  - {name: vertical, r: [0, 0, 0], direction: [0, 0, 1], f_min: -50, f_max: 50}\n")),
            "");
}

}  // namespace
}  // namespace uuvtrack
