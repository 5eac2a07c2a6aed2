// Results that are not results (issue 8, class 2): step sizes, their ratio and the counts of a
// run are checked at load time in exact integer arithmetic with sane bounds, and the work and
// memory a run needs are estimated before it starts. Each refusal is exit 2 naming the keys;
// no internal exception text (std::, bad_alloc) reaches the user.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {


struct BoundCase {
  const char* name;
  const char* from;
  const char* to;
  const char* says;
  const char* from2 = nullptr;  // a second edit, when the case needs one
  const char* to2 = nullptr;
};

const BoundCase kCases[] = {
    // Used to give exit 0, status ok and perfect metrics with no simulation at all.
    {"denormal_plant_step", "plant_step: 0.001", "plant_step: 1e-320", ":10: key 'simulation.plant_step': value '1e-320': expected a step of at least 1e-09 s"},
    {"substeps_overflow_int", "control_period: 0.001", "control_period: 4.294967296", ":11: key 'simulation.control_period': value '4.294967296': expected at most 1000000 plant steps per control period", "plant_step: 0.001", "plant_step: 1e-9"},
    {"billion_substeps", "plant_step: 0.001", "plant_step: 1e-12", "key 'simulation.plant_step': value '1e-12': expected a step of at least 1e-09 s"},
    {"million_and_one_substeps", "control_period: 0.001", "control_period: 1.000001", "expected at most 1000000 plant steps per control period", "plant_step: 0.001", "plant_step: 0.000001"},
    // Used to end in "error: std::bad_alloc".
    {"horizon_1e9", "horizon: 60", "horizon: 1e9", ":9: keys 'simulation.horizon', 'simulation.plant_step': a run of 1e+09 s in plant steps of 0.001 s is 1e+12 steps per controller, more than the limit of 1e+10"},
    // Used to run, then die of bad_alloc leaving an empty folder. 3000001 samples of
    // 3 x 448 bytes (LogRow) + 1400 bytes (a CSV line) = 7.67 GiB.
    {"log_too_large", "log_decimation: 10", "log_decimation: 1", ":12: keys 'simulation.horizon', 'simulation.log_decimation': the log would hold 3000001 samples for each of 3 controller(s), about 13.6 GiB in memory, more than the limit of 2.0 GiB", "horizon: 60", "horizon: 3000"},
    // Used to be refused with "a whole number >= 1", which 1e12 is.
    {"decimation_1e12", "log_decimation: 10", "log_decimation: 1e12", ":12: key 'simulation.log_decimation': value '1e12': expected a whole number from 1 to 2147483647"},
    {"decimation_fraction", "log_decimation: 10", "log_decimation: 2.5", "expected a whole number from 1 to 2147483647"},
};

void PrintTo(const BoundCase& c, std::ostream* os) { *os << c.name; }

class Bound : public ::testing::TestWithParam<BoundCase> {};

TEST_P(Bound, IsRefusedAtLoadTimeNamingTheKeys) {
  const BoundCase& c = GetParam();
  TempDir tmp;
  std::string text = replaced(condition1_text(), c.from, c.to);
  if (c.from2) text = replaced(text, c.from2, c.to2);
  const fs::path scenario = tmp.write("s.yaml", text);
  const CliResult run = run_cli({"run", scenario, "--out", tmp / "out", "--no-plots"});
  EXPECT_EQ(run.exit_code, kBadInput) << run.err;
  EXPECT_THAT(run.err, HasSubstr(c.says));
  EXPECT_THAT(run.err, HasSubstr(scenario.string() + ":"));
  EXPECT_THAT(run.err, Not(HasSubstr("std::")));
  EXPECT_THAT(run.err, Not(HasSubstr("bad_alloc")));
  EXPECT_FALSE(fs::exists(tmp / "out"));
  const CliResult validate = run_cli({"validate", scenario});
  EXPECT_EQ(validate.exit_code, kBadInput) << validate.out;
  EXPECT_EQ(validate.err, run.err);
}

std::string case_name(const ::testing::TestParamInfo<BoundCase>& c) { return c.param.name; }
INSTANTIATE_TEST_SUITE_P(Cli, Bound, ::testing::ValuesIn(kCases), case_name);

TEST(CliSimulationBounds, TheLargestDecimationLogsTheFirstAndTheLastSample) {
  TempDir tmp;
  std::string text = replaced(condition1_text(), "horizon: 60", "horizon: 0.5");
  text = replaced(text, "log_decimation: 10", "log_decimation: 2147483647");
  text = replaced(text, "  ntsmc:\n    ntsmc: {p: 5, q: 7, k: 2, alpha: 0.7, kappa: 3.6}\n", "");
  const fs::path scenario = tmp.write("s.yaml", text);
  const CliResult r = run_cli({"run", scenario, "--out", tmp / "out", "--no-plots", "--controller", "bsmc"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = csv_lines(tmp / "out/bsmc.csv");
  ASSERT_EQ(lines.size(), 3u);  // the header, t = 0 and t = 0.5
  EXPECT_EQ(split(lines[1]).at(0), "0");
  EXPECT_EQ(split(lines[2]).at(0), "0.5");
}

TEST(CliSimulationBounds, ManySubstepsWithinTheBoundsRunWholly) {
  TempDir tmp;
  // 1000 plant steps per control period, 50 periods: the run does the work it says.
  std::string text = replaced(condition1_text(), "horizon: 60", "horizon: 0.5");
  text = replaced(text, "plant_step: 0.001", "plant_step: 0.00001");
  text = replaced(text, "control_period: 0.001", "control_period: 0.01");
  text = replaced(text, "log_decimation: 10", "log_decimation: 1");
  const CliResult r = run_cli({"run", tmp.write("s.yaml", text), "--out", tmp / "out", "--no-plots", "--controller", "bsmc"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(csv_lines(tmp / "out/bsmc.csv").size(), 1u + 50u + 1u);
}

}  // namespace
