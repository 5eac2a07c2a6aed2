// `uuvtrack tune` and `compare` never present a failure as a result (issue 20): a search whose
// best evaluation diverged exits 3 and says so, its tuned.yaml is marked as no result, the
// objective is named as it is, comparison.md marks diverged entries; --horizon is checked as a
// scenario's horizon is.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli_helpers.h"

namespace cli_test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

/// Condition 1 for 1 s with a reference input that turns nan at t = 0.5 s: every run diverges,
/// whatever the gains.
fs::path always_diverging(const TempDir& tmp) {
  std::string text = replaced(condition1_text(), "horizon: 60", "horizon: 1");
  return tmp.write("nan.yaml", replaced(text, "    - cos2: {a: -12, w: 0.1*pi}", "    - sqrt(0.5-t)"));
}

TEST(CliTuneHostile, ATuneWhoseEveryEvaluationDivergedExitsThreeAndSaysSo) {
  TempDir tmp;
  const CliResult r = run_cli({"tune", always_diverging(tmp).string(), "--controller", "bsmc",
                               "--budget", "4", "--out", (tmp / "out").string()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("the best evaluation diverged (4 of 4 did)"));
  EXPECT_THAT(r.out, HasSubstr("divergence penalty"));
  EXPECT_THAT(r.out, Not(HasSubstr("ITAE")));
  const std::string yaml = read_text(tmp / "out/tuned.yaml");
  EXPECT_THAT(yaml, HasSubstr("NOT a result"));
  EXPECT_THAT(yaml, Not(HasSubstr("the best gains found")));
}

TEST(CliTuneHostile, ComparisonMarksDivergedEntries) {
  TempDir tmp;
  const CliResult r = run_cli({"compare", always_diverging(tmp).string(), "--budget", "3",
                               "--out", (tmp / "out").string()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const std::string md = read_text(tmp / "out/comparison.md");
  EXPECT_THAT(md, HasSubstr("| bsmc | diverged (penalty "));
  EXPECT_THAT(md, HasSubstr("diverged at 0.50"));
  EXPECT_THAT(md, Not(HasSubstr("| 0.0000 |")));
}

TEST(CliTuneHostile, TheObjectiveIsNamedWithItsPenalty) {
  TempDir tmp;
  const CliResult r =
      run_cli({"tune", kCondition1.string(), "--controller", "bsmc", "--horizon", "0.5",
               "--budget", "3", "--penalty", "effort=1e-3", "--out", (tmp / "out").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(": ITAE + 0.001 x effort "));
  EXPECT_THAT(r.out, Not(HasSubstr("penalty")));  // "ITAE + penalty" named no weight
}

TEST(CliTuneHostile, HorizonIsCheckedAsAScenariosHorizon) {
  TempDir tmp;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"nan", "expected a finite number"},
      {"1e308", "more than the limit of 1e+10"},
      {"1e12", "more than the limit of 1e+10"},
      {"-1", "expected a positive time in s"},
      {"0", "expected a positive time in s"}};
  for (const auto& [value, why] : cases) {
    const CliResult r = run_cli({"tune", kCondition1.string(), "--controller", "bsmc",
                                 "--horizon", value, "--budget", "2", "--out",
                                 (tmp / "out").string()});
    EXPECT_EQ(r.exit_code, 2) << value << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("--horizon " + value + ": ")) << value;
    EXPECT_THAT(r.err, HasSubstr(why)) << value;
    EXPECT_FALSE(fs::exists(tmp / "out")) << value;
  }
}

}  // namespace
}  // namespace cli_test
