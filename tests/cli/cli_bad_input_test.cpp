// Bad input to the CLI: every case exits 2, names the file, the line, the key, the value and
// what was expected, and writes nothing into --out. `validate` says the same as `run`.
// Each bad file is condition1.yaml (or the paper's vehicle) with one textual edit.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;

namespace {


enum class Edit { Scenario, Vehicle };  // which file the edit is made in

struct BadCase {
  const char* name;
  Edit in;
  const char* from;
  const char* to;
  int line;              // line the message must name
  const char* key;       // dotted key the message must name ('' for none)
  const char* value;     // the value as the message shows it ('' for none)
  const char* expected;  // what the message says was expected
};

const BadCase kCases[] = {
    // name                         file            from                          to line key value
    // expected
    {"yaml_syntax_error", Edit::Scenario, "eta: [15, 7.2, 2.7, 0, 0]", "eta: [15, 7.2, 2.7, 0, 0]]",
     16, "", "", "YAML syntax error"},
    {"unknown_top_level_key", Edit::Scenario, "name: condition1", "nmae: condition1", 4, "nmae", "",
     "expected one of: name, description"},
    {"unknown_nested_key", Edit::Scenario, "plant_step: 0.001", "plantstep: 0.001", 10,
     "simulation.plantstep", "", "expected one of: horizon, plant_step"},
    {"key_not_a_string", Edit::Scenario, "name: condition1", "[a]: condition1", 4, "", "[a]",
     "expected one of: name, description"},
    {"name_a_list", Edit::Scenario, "name: condition1", "name: [1, 2]", 4, "name", "[1, 2]",
     "expected "},
    {"description_a_map", Edit::Scenario, "description: time-varying", "description: {a: 1} #", 5,
     "description", "{a: 1}", "expected "},
    {"controller_type_a_list", Edit::Scenario, "  ntsmc:\n    ntsmc:",
     "  ntsmc:\n    type: [a]\n    ntsmc:", 45, "controllers.ntsmc.type", "[a]", "expected "},
    {"horizon_not_a_number", Edit::Scenario, "horizon: 60", "horizon: abc", 9, "simulation.horizon",
     "'abc'", "expected a number"},
    {"eta_a_string", Edit::Scenario, "eta: [15, 7.2, 2.7, 0, 0]", "eta: \"hello\"", 16,
     "initial.eta", "'hello'", "expected a list of 5 numbers"},
    {"eta_4_entries", Edit::Scenario, "eta: [15, 7.2, 2.7, 0, 0]", "eta: [15, 7.2, 2.7, 0]", 16,
     "initial.eta", "[15, 7.2, 2.7, 0]", "expected a list of 5 numbers"},
    {"tau_max_6_entries", Edit::Scenario,
     "\ncontrollers:", "\nactuator: {tau_max: [9, 9, 9, 9, 9, 9]}\ncontrollers:", 40,
     "actuator.tau_max", "[9, 9, 9, 9, 9, 9]", "expected a list of 5 positive limits"},
    {"horizon_inf", Edit::Scenario, "horizon: 60", "horizon: .inf", 9, "simulation.horizon",
     "'.inf'", "expected a finite number"},
    {"horizon_nan", Edit::Scenario, "horizon: 60", "horizon: .nan", 9, "simulation.horizon",
     "'.nan'", "expected a finite number"},
    {"horizon_1e999", Edit::Scenario, "horizon: 60", "horizon: 1e999", 9, "simulation.horizon",
     "'1e999'", "expected a finite number"},
    {"eta_entry_minus_inf", Edit::Scenario, "eta: [15, 7.2", "eta: [15, -.inf", 16,
     "initial.eta[1]", "'-.inf'", "expected a finite number"},
    {"mass_zero", Edit::Vehicle, "m: 185", "m: 0", 13, "m", "'0'", "expected a positive mass"},
    {"mass_negative", Edit::Vehicle, "m: 185", "m: -185", 13, "m", "'-185'",
     "expected a positive mass"},
    {"inertia_zero", Edit::Vehicle, "I_y: 50", "I_y: 0", 14, "I_y", "'0'",
     "expected a positive moment of inertia"},
    {"inertia_negative", Edit::Vehicle, "I_z: 50", "I_z: -50", 15, "I_z", "'-50'",
     "expected a positive moment of inertia"},
    {"linear_damping_positive", Edit::Vehicle, "X_u: -70", "X_u: 70", 21, "X_u", "'70'",
     "expected a damping derivative <= 0"},
    {"quadratic_damping_positive", Edit::Vehicle, "M_qq: -100", "M_qq: 100", 29, "M_qq", "'100'",
     "expected a damping derivative <= 0"},
    {"p_even", Edit::Scenario, "p: 5", "p: 4", 42, "controllers.fdo-ntsmc.ntsmc.p", "'4'",
     "expected an odd positive integer"},
    {"q_even", Edit::Scenario, "q: 7", "q: 8", 42, "controllers.fdo-ntsmc.ntsmc.q", "'8'",
     "expected an odd positive integer"},
    {"q_over_p_above_2", Edit::Scenario, "q: 7", "q: 11", 42, "controllers.fdo-ntsmc.ntsmc.q",
     "'11'", "expected q/p in (1, 2)"},
    {"q_over_p_below_1", Edit::Scenario, "q: 7", "q: 3", 42, "controllers.fdo-ntsmc.ntsmc.q", "'3'",
     "expected q/p in (1, 2)"},
    {"alpha_1", Edit::Scenario, "alpha: 0.7", "alpha: 1.0", 42, "controllers.fdo-ntsmc.ntsmc.alpha",
     "'1.0'", "expected a number in (0, 1)"},
    {"alpha_0", Edit::Scenario, "alpha: 0.7", "alpha: 0", 42, "controllers.fdo-ntsmc.ntsmc.alpha",
     "'0'", "expected a number in (0, 1)"},
    {"kappa_negative", Edit::Scenario, "kappa: 3.6", "kappa: -1", 42,
     "controllers.fdo-ntsmc.ntsmc.kappa", "'-1'", "expected a positive gain"},
    {"L_negative", Edit::Scenario, "L: 30", "L: -30", 43, "controllers.fdo-ntsmc.fdo.L", "'-30'",
     "expected a positive gain"},
    {"c1_negative", Edit::Scenario, "c1: 1", "c1: -1", 47, "controllers.bsmc.bsmc.c1", "'-1'",
     "expected a positive gain"},
    {"eps_negative", Edit::Scenario, "eps: 1", "eps: -1", 47, "controllers.bsmc.bsmc.eps", "'-1'",
     "expected a gain >= 0"},
    {"plant_step_zero", Edit::Scenario, "plant_step: 0.001", "plant_step: 0", 10,
     "simulation.plant_step", "'0'", "expected a positive step"},
    {"plant_step_negative", Edit::Scenario, "plant_step: 0.001", "plant_step: -0.001", 10,
     "simulation.plant_step", "'-0.001'", "expected a positive step"},
    {"control_period_not_multiple", Edit::Scenario, "control_period: 0.001",
     "control_period: 0.0015", 11, "simulation.control_period", "'0.0015'",
     "expected a whole multiple of plant_step"},
    {"horizon_zero", Edit::Scenario, "horizon: 60", "horizon: 0", 9, "simulation.horizon", "'0'",
     "expected a positive time"},
    {"horizon_negative", Edit::Scenario, "horizon: 60", "horizon: -5", 9, "simulation.horizon",
     "'-5'", "expected a positive time"},
    {"unknown_controller", Edit::Scenario, "controllers:\n", "controllers:\n  foo: {}\n", 41,
     "controllers.foo", "'foo'",
     "expected one of: fdo-ntsmc, ntsmc, bsmc, pid, computed-torque, ismc, super-twisting, adrc"},
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

std::string fmt_line(const fs::path& file, int line) {
  return file.string() + ":" + std::to_string(line) + ":";
}

/// The message names `file:line:`, the key, the value and what was expected.
void expect_message(const std::string& err, const fs::path& file, const BadCase& c) {
  EXPECT_THAT(err, HasSubstr(fmt_line(file, c.line)));
  if (*c.key) {
    EXPECT_THAT(err, HasSubstr(std::string("'") + c.key + "'"));
  }
  if (*c.value) {
    EXPECT_THAT(err, HasSubstr(c.value));
  }
  EXPECT_THAT(err, HasSubstr(c.expected));
}

TEST_P(BadInput, ExitsTwoNamesFileLineKeyValueAndWritesNothing) {
  const BadCase& c = GetParam();
  TempDir tmp;
  fs::path scenario, bad_file;
  if (c.in == Edit::Scenario) {
    scenario = bad_file = tmp.condition1_variant("bad.yaml", c.from, c.to);
  } else {
    bad_file = tmp.write("vehicle.yaml", replaced(read_text(kVehicle), c.from, c.to));
    scenario = tmp.condition1_variant("bad.yaml", "vehicle: " + kVehicle.string(),
                                      "vehicle: " + bad_file.string());
  }
  const fs::path out = tmp / "out";

  const CliResult run = run_cli({"run", scenario, "--out", out, "--no-plots"});
  EXPECT_EQ(run.exit_code, kBadInput) << run.err;
  expect_message(run.err, bad_file, c);
  if (c.in == Edit::Vehicle) {
    EXPECT_THAT(run.err, HasSubstr("(vehicle of " + scenario.string() + ":6)"));
  }
  EXPECT_EQ(files_in(out), std::vector<std::string>{});

  const CliResult validate = run_cli({"validate", scenario});
  EXPECT_EQ(validate.exit_code, kBadInput);
  EXPECT_EQ(validate.err, run.err);

  if (c.in == Edit::Vehicle) {
    const CliResult vehicle = run_cli({"validate", bad_file});
    EXPECT_EQ(vehicle.exit_code, kBadInput);
    expect_message(vehicle.err, bad_file, c);
  }
}

std::string case_name(const ::testing::TestParamInfo<BadCase>& c) { return c.param.name; }
INSTANTIATE_TEST_SUITE_P(Cli, BadInput, ::testing::ValuesIn(kCases), case_name);

TEST(CliBadInput, MissingScenarioFile) {
  TempDir tmp;
  const fs::path missing = tmp / "no-such.yaml";
  const CliResult run = run_cli({"run", missing, "--out", tmp / "out", "--no-plots"});
  EXPECT_EQ(run.exit_code, kBadInput);
  EXPECT_THAT(run.err,
              HasSubstr(missing.string() + ": cannot read the scenario file: no such file"));
  EXPECT_FALSE(fs::exists(tmp / "out"));
  const CliResult validate = run_cli({"validate", missing});
  EXPECT_EQ(validate.exit_code, kBadInput);
  EXPECT_THAT(validate.err, HasSubstr(missing.string() + ": cannot read the file: no such file"));
}

TEST(CliBadInput, MissingVehicleFile) {
  TempDir tmp;
  const fs::path missing = tmp / "no-such-vehicle.yaml";
  const fs::path scenario = tmp.condition1_variant("s.yaml", kVehicle.string(), missing.string());
  const CliResult run = run_cli({"run", scenario, "--out", tmp / "out", "--no-plots"});
  EXPECT_EQ(run.exit_code, kBadInput);
  EXPECT_THAT(run.err,
              HasSubstr(missing.string() + ": cannot read the vehicle file: no such file"));
  EXPECT_THAT(run.err, HasSubstr("(vehicle of " + scenario.string() + ":6)"));
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

TEST(CliBadInput, ScenarioIsADirectory) {
  TempDir tmp;
  const CliResult run = run_cli({"run", tmp.path(), "--out", tmp / "out", "--no-plots"});
  EXPECT_EQ(run.exit_code, kBadInput);
  EXPECT_THAT(run.err, HasSubstr(tmp.path().string() +
                                 ": cannot read the scenario file: it is a directory"));
  EXPECT_FALSE(fs::exists(tmp / "out"));
  const CliResult validate = run_cli({"validate", tmp.path()});
  EXPECT_EQ(validate.exit_code, kBadInput);
  EXPECT_THAT(validate.err,
              HasSubstr(tmp.path().string() + ": cannot read the file: it is a directory"));
}

TEST(CliBadInput, UnreadableScenarioFile) {
  if (geteuid() == 0) GTEST_SKIP() << "running as root: chmod 000 does not stop reading";
  TempDir tmp;
  const fs::path file = tmp.write("locked.yaml", condition1_text());
  ASSERT_EQ(chmod(file.c_str(), 0), 0);
  const CliResult run = run_cli({"run", file, "--out", tmp / "out", "--no-plots"});
  EXPECT_EQ(run.exit_code, kBadInput);
  EXPECT_THAT(run.err,
              HasSubstr(file.string() + ": cannot read the scenario file: permission denied"));
  EXPECT_FALSE(fs::exists(tmp / "out"));
  EXPECT_EQ(run_cli({"validate", file}).exit_code, kBadInput);
}

TEST(CliBadInput, OutIsAFile) {
  TempDir tmp;
  const fs::path file = tmp.write("file", "");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", kCondition1.string()}, std::vector<std::string>{"paper"}}) {
    std::vector<std::string> all = args;
    all.insert(all.end(), {"--out", file.string(), "--no-plots"});
    const CliResult run = run_cli(all);
    EXPECT_EQ(run.exit_code, kBadInput);
    EXPECT_THAT(run.err,
                HasSubstr("error: --out " + file.string() + ": exists and is not a directory"));
  }
}

TEST(CliBadInput, UnknownControllerOnTheCommandLine) {
  TempDir tmp;
  const CliResult run =
      run_cli({"run", kCondition1, "--out", tmp / "out", "--no-plots", "--controller", "foo"});
  EXPECT_EQ(run.exit_code, kBadInput);
  EXPECT_THAT(run.err, HasSubstr("--controller 'foo'"));
  EXPECT_THAT(run.err, HasSubstr(kCondition1.string()));
  // The scenario's controllers, and the registered types that could be added instead.
  EXPECT_THAT(run.err, HasSubstr("(fdo-ntsmc, ntsmc, bsmc)"));
  EXPECT_THAT(run.err, HasSubstr("no registered type 'foo'"));
  EXPECT_THAT(run.err, HasSubstr("pid, computed-torque, ismc, super-twisting, adrc"));
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

TEST(CliValidate, GoodFilesAreOk) {
  for (const char* name : {"scenarios/paper/condition1.yaml", "scenarios/paper/condition2.yaml",
                           "scenarios/paper/condition3.yaml", "vehicles/paper-auv.yaml"}) {
    const fs::path file = kSourceDir / name;
    const CliResult r = run_cli({"validate", file});
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_THAT(r.out, HasSubstr(file.string() + ": ok"));
  }
}

TEST(CliValidate, OneBadFileAmongGoodOnesExitsTwoAndStillChecksTheRest) {
  TempDir tmp;
  const fs::path bad = tmp.condition1_variant("bad.yaml", "horizon: 60", "horizon: -5");
  const CliResult r = run_cli({"validate", bad, kVehicle});
  EXPECT_EQ(r.exit_code, kBadInput);
  EXPECT_THAT(r.err, HasSubstr(bad.string() + ":9: key 'simulation.horizon'"));
  EXPECT_THAT(r.out, HasSubstr(kVehicle.string() + ": ok"));
}

TEST(CliUsage, HelpExitsZero) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--help"}, {"run", "--help"}, {"paper", "--help"}, {"validate", "--help"}}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << args[0];
    EXPECT_THAT(r.out, HasSubstr("Usage:"));
  }
}

TEST(CliUsage, MissingRequiredOptionExitsTwo) {
  const std::string scenario = kCondition1.string();
  for (const auto& [args, says] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"run", scenario}, "--out is required"},
           {{"run", "--out", "/tmp/unused"}, "scenario is required"},
           {{"paper"}, "--out is required"},
           {{"validate"}, "files is required"},
           {{}, "A subcommand is required"}}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, kBadInput) << says;
    EXPECT_THAT(r.err, HasSubstr(says));
  }
}

}  // namespace
