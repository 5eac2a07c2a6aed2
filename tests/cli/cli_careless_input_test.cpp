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

TEST(CliCarelessInput, AWeightFarFromMgIsAWarningOnStderrAndInMetricsJson) {
  TempDir dir;
  const fs::path vehicle = dir / "light.yaml";
  write_text(vehicle, replaced(read_text(kVehicle), "\nW: 1813", "\nW: 1500"));
  const fs::path scenario = dir / "s.yaml";
  write_text(scenario, replaced(replaced(condition1_text(), "vehicle: " + kVehicle.string(),
                                         "vehicle: " + vehicle.string()),
                                "horizon: 60", "horizon: 0.2"));
  const CliResult r = run_cli({"run", scenario.string(), "--out", (dir / "out").string(),
                               "--no-plots", "--controller", "bsmc"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: " + vehicle.string() + ":"));
  EXPECT_THAT(r.err, HasSubstr("key 'W'"));
  const std::string metrics = read_text(dir / "out" / "metrics.json");
  EXPECT_THAT(metrics, HasSubstr("\"warnings\": ["));
  EXPECT_THAT(metrics, HasSubstr("W_differs_from_mg"));
  // With the reason stated: no warning, and metrics.json has no `warnings` key.
  write_text(vehicle, replaced(read_text(kVehicle), "\nW: 1813",
                               "\nW: 1500\nW_differs_from_mg: \"a test\""));
  const CliResult quiet = run_cli({"run", scenario.string(), "--out", (dir / "out").string(),
                                   "--no-plots", "--controller", "bsmc"});
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("warning"), std::string::npos) << quiet.err;
  EXPECT_EQ(read_text(dir / "out" / "metrics.json").find("warnings"), std::string::npos);
}

TEST(CliCarelessInput, AControllerTheThrustersCannotServeExitsTwoNamingTheDofs) {
  TempDir dir;
  const fs::path vehicle = dir / "one-thruster.yaml";
  write_text(vehicle,
             "name: one-thruster\ndofs: [x, y, z, psi]\nm: 30\nW: 294.3\nB: 294.3\nI_z: 3.5\n"
             "X_udot: -1\nY_vdot: -35\nZ_wdot: -35\nN_rdot: -4\nX_u: -2\nY_v: -20\nZ_w: -20\n"
             "N_r: -3\nX_uu: -3\nY_vv: -130\nZ_ww: -130\nN_rr: -10\nthrusters:\n"
             "  - {name: stern, r: [-0.8, 0, 0], direction: [1, 0, 0], f_min: -50, f_max: 50}\n");
  const fs::path scenario = dir / "s.yaml";
  write_text(scenario, "vehicle: " + vehicle.string() +
                           "\nsimulation: {horizon: 1}\n"
                           "initial: {eta: [0, 0, 0, 0], eta_d: [0, 0, 0, 0]}\n"
                           "reference: {tau_d: [1, 0, 0, 0]}\ncontrollers: {ntsmc: {}}\n");
  for (const std::string command : {"validate", "run"}) {
    std::vector<std::string> args{command, scenario.string()};
    if (command == "run") args.insert(args.end(), {"--out", (dir / "out").string()});
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, kBadInput) << command << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("cannot reach y, z, psi")) << command;
    EXPECT_THAT(r.err, HasSubstr("act in: x")) << command;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
