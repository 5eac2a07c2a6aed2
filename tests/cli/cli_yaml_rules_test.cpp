// YAML that YAML forbids, or that no uuvtrack file needs (issue 8, class 5): a key given twice
// is an error naming both lines; deep nesting is "nested too deeply" at a fixed depth; an alias
// bomb is refused; text that is not UTF-8 is refused at load time (validate says so, and run
// writes nothing).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;

namespace {


/// `run` and `validate` both exit 2 with `says` on stderr, and nothing is written.
void expect_refused(const TempDir& tmp, const fs::path& scenario, const std::string& says) {
  const fs::path out = tmp / "out";
  const CliResult run = run_cli({"run", scenario, "--out", out, "--no-plots"});
  EXPECT_EQ(run.exit_code, kBadInput) << run.err;
  EXPECT_THAT(run.err, HasSubstr(says));
  EXPECT_FALSE(fs::exists(out));
  const CliResult validate = run_cli({"validate", scenario});
  EXPECT_EQ(validate.exit_code, kBadInput) << validate.out;
  EXPECT_THAT(validate.err, HasSubstr(says));
}

TEST(CliYamlRules, AKeyTwiceInOneMapNamesBothLines) {
  TempDir tmp;
  // horizon at line 9, then again at line 10 (the first occurrence used to win silently).
  const fs::path s = tmp.condition1_variant("dup.yaml", "horizon: 60", "horizon: 1\n  horizon: 2");
  expect_refused(tmp, s, s.string() + ":10: key 'simulation.horizon' appears twice in one map (lines 9 and 10)");
}

TEST(CliYamlRules, TwoControllersOfOneNameAreRefused) {
  TempDir tmp;
  // Both used to run, the second overwriting the first one's files.
  const fs::path s = tmp.condition1_variant("dup.yaml", "  bsmc:\n", "  bsmc:\n    bsmc: {c1: 2}\n  bsmc:\n");
  expect_refused(tmp, s, "key 'controllers.bsmc' appears twice in one map (lines 46 and 48)");
}

TEST(CliYamlRules, ATopLevelKeyTwiceIsRefused) {
  TempDir tmp;
  const fs::path s = tmp.condition1_variant("dup.yaml", "name: condition1", "name: a\nname: b");
  expect_refused(tmp, s, s.string() + ":5: key 'name' appears twice in one map (lines 4 and 5)");
}

TEST(CliYamlRules, DeepNestingIsNestedTooDeeply) {
  TempDir tmp;
  for (const int depth : {40, 100000}) {
    const std::string deep = std::string(static_cast<size_t>(depth), '[') + std::string(static_cast<size_t>(depth), ']');
    const fs::path s = tmp.condition1_variant("deep.yaml", "description: time-varying disturbance delta(t)",
                                              "description: " + deep);
    expect_refused(tmp, s, s.string() + ":5: nested too deeply: at most 32 levels of lists and maps");
  }
}

TEST(CliYamlRules, AnAliasBombIsRefused) {
  TempDir tmp;
  // Nine levels of ten aliases each: 10^9 values once expanded.
  // (Appended piece by piece: GCC 12 warns falsely, -Wrestrict, on chains of +.)
  std::string bomb = condition1_text();
  bomb += "bombs:\n  a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    bomb += fmt::format("  a{}: &a{} [", i, i);
    for (int j = 0; j < 10; ++j) bomb += fmt::format("{}*a{}", j ? ", " : "", i - 1);
    bomb += "]\n";
  }
  const fs::path s = tmp.write("bomb.yaml", bomb);
  expect_refused(tmp, s, "more than 100000 values");
}

TEST(CliYamlRules, TextThatIsNotUtf8IsRefusedAtLoadTime) {
  TempDir tmp;
  // validate used to say ok; run then simulated and died in the JSON writer.
  const fs::path name = tmp.condition1_variant("latin1.yaml", "description: time-varying", "description: caf\xe9");
  expect_refused(tmp, name, name.string() + ":5: value under 'description' is not valid UTF-8 text");
  const fs::path key = tmp.condition1_variant("key.yaml", "name: condition1", "n\xff: condition1");
  expect_refused(tmp, key, key.string() + ":4: key under '(top level)' is not valid UTF-8 text");
  // Valid UTF-8 beyond ASCII is fine.
  const fs::path ok = tmp.condition1_variant("utf8.yaml", "description: time-varying", "description: caf\xc3\xa9 \xe2\x88\x86");
  EXPECT_EQ(run_cli({"validate", ok}).exit_code, 0);
}

}  // namespace
