// Delays bounded before a run starts, with their limit stated (issue 20): a delay longer than
// the horizon is refused naming its key and the memory it would hold; the limit of 1e7 control
// periods is said as such, not as "not a whole multiple of the control period".

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli_helpers.h"

namespace cli_test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

/// Condition 1 for 0.5 s with `extra` (top-level YAML) appended.
fs::path short_condition1_with(const TempDir& tmp, const std::string& extra) {
  return tmp.write("s.yaml", replaced(condition1_text(), "horizon: 60", "horizon: 0.5") + extra);
}

TEST(CliDelayLimits, ADelayLongerThanTheHorizonIsRefusedNamingKeyAndMemory) {
  TempDir tmp;
  const CliResult r = run_cli(
      {"validate", short_condition1_with(tmp, "sensors:\n  pose:\n    delay: 1e4\n").string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("key 'sensors.pose.delay'"));
  EXPECT_THAT(r.err, HasSubstr("a delay of at most the horizon (0.5 s)"));
  EXPECT_THAT(r.err, HasSubstr("MB"));
  const CliResult a = run_cli(
      {"validate", short_condition1_with(tmp, "actuator:\n  delay: 1e4\n").string()});
  EXPECT_EQ(a.exit_code, 2) << a.out;
  EXPECT_THAT(a.err, HasSubstr("key 'actuator.delay'"));
}

TEST(CliDelayLimits, TheLimitInPeriodsIsStated) {
  TempDir tmp;
  const CliResult r = run_cli(
      {"validate", short_condition1_with(tmp, "sensors:\n  pose:\n    delay: 1e6\n").string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("at most 10000000 control periods"));
  EXPECT_THAT(r.err, Not(HasSubstr("whole multiple")));
}

TEST(CliDelayLimits, ADelayWithinTheHorizonStillRuns) {
  TempDir tmp;
  const CliResult r = run_cli(
      {"validate", short_condition1_with(tmp, "sensors:\n  pose:\n    delay: 0.5\n").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace cli_test
