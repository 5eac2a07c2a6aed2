// Careless input on the command line (issue 24): a file with several mistakes gets one
// "error: file:line: ..." line for each in one run, from `validate` and from `run`, exit 2;
// a study whose runs all fail the same way says so once, not once per run.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;

namespace {

constexpr int kBadInput = 2;

/// The paper's vehicle with five independent mistakes.
std::string five_mistake_vehicle() {
  std::string text = read_text(kVehicle);
  text = replaced(text, "\nW: 1813", "\nW: 185");   // a mass where a force is due
  text = replaced(text, "\nB: 1813", "\nB: -4");    // a negative force
  text = std::regex_replace(text, std::regex("\nI_z:[^\n]*"), "\nI_z: heavy",
                            std::regex_constants::format_first_only);
  text = std::regex_replace(text, std::regex("\nX_u:[^\n]*"), "\nX_u: 70",
                            std::regex_constants::format_first_only);
  return text + "X_uuu: -3\n";
}

/// The stderr lines that start "error: <file>:<line>: ".
int located_errors(const std::string& err, const std::string& file) {
  int n = 0;
  std::stringstream in(err);
  for (std::string line; std::getline(in, line);)
    n += line.rfind("error: " + file + ":", 0) == 0 &&
         std::regex_search(line, std::regex("^error: [^:]+:[0-9]+: "));
  return n;
}

TEST(CliCarelessInput, FiveMistakesInAVehicleFileGiveFiveMessages) {
  TempDir dir;
  const fs::path vehicle = dir / "v.yaml";
  write_text(vehicle, five_mistake_vehicle());
  const CliResult v = run_cli({"validate", vehicle.string()});
  EXPECT_EQ(v.exit_code, kBadInput) << v.err;
  EXPECT_EQ(located_errors(v.err, vehicle.string()), 5) << v.err;

  const fs::path scenario = dir / "s.yaml";
  write_text(scenario, replaced(condition1_text(), "vehicle: " + kVehicle.string(),
                                "vehicle: " + vehicle.string()));
  const CliResult r = run_cli({"run", scenario.string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, kBadInput) << r.err;
  EXPECT_EQ(located_errors(r.err, vehicle.string()), 5) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliCarelessInput, AStudyWhoseRunsAllFailSaysSoOnce) {
  TempDir dir;
  write_text(dir / "s.yaml", condition1_text());
  write_text(dir / "study.yaml",
             "scenario: s.yaml\nruns: 4\nseed: 1\ncontrollers: [ntsmc]\n"
             "vary:\n  - {key: controllers.ntsmc.ntsmc.kappa, values: [-1, -2]}\n");
  const CliResult r = run_cli({"study", (dir / "study.yaml").string(), "--out",
                               (dir / "out").string(), "--jobs", "2"});
  EXPECT_EQ(r.exit_code, kBadInput) << r.err;
  std::stringstream in(r.err);
  int errors = 0;
  for (std::string line; std::getline(in, line);) errors += line.rfind("error: ", 0) == 0;
  EXPECT_EQ(errors, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("kappa"));
}

}  // namespace
