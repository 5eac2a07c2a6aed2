// Careless input a new user makes: a mass written where a force is due, and a mistyped key
// (the message suggests the nearest one).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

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

}  // namespace
}  // namespace uuvtrack
