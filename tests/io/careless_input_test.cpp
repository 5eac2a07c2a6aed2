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

std::string error_of(const std::string& text) {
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
    const std::string e = error_of(with_line("W", w));
    EXPECT_NE(e.find("key 'W'"), std::string::npos) << e;
    EXPECT_NE(e.find("m = 185 kg"), std::string::npos) << e;
    EXPECT_NE(e.find("1815 N"), std::string::npos) << e;
  }
  const std::string b = error_of(with_line("B", "B: 180"));
  EXPECT_NE(b.find("key 'B'"), std::string::npos) << b;
  // Outside 5 %: a light, positively buoyant vehicle is not refused.
  EXPECT_NO_THROW(load_vehicle_text(with_line("B", "B: 170"), "v.yaml"));
}

TEST(CarelessInput, AnUnknownKeySuggestsTheNearestKnownOne) {
  const std::string e = error_of(with_line("X_uu", "X_uuu: -100"));
  EXPECT_NE(e.find("unknown key 'X_uuu': did you mean 'X_uu'?"), std::string::npos) << e;
  // Nothing near: no suggestion, the list as before.
  const std::string far = error_of(paper_vehicle() + "colour: yellow\n");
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
  const std::vector<std::string> lines = lines_of(error_of(five_mistakes()));
  ASSERT_EQ(lines.size(), 5u) << error_of(five_mistakes());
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
  const std::vector<std::string> lines = lines_of(error_of(text));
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

}  // namespace
}  // namespace uuvtrack
