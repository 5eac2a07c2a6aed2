// `uuvtrack tune` and `uuvtrack compare` as programs: their files, their exit codes and their
// messages for bad flags.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli_helpers.h"

namespace cli_test {
namespace {

using ::testing::HasSubstr;

TEST(CliTune, WritesTheSnippetTheHistoryAndTheReport) {
  TempDir tmp;
  const CliResult r =
      run_cli({"tune", kCondition1.string(), "--controller", "bsmc", "--horizon", "2", "--budget",
               "6", "--seed", "3", "--out", (tmp / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_in(tmp / "out"),
            (std::vector<std::string>{".uuvtrack-output", "history.csv", "report.md",
                                      "tuned.yaml"}));
  EXPECT_EQ(csv_lines(tmp / "out/history.csv").size(), 7u);  // header + 6 evaluations
  EXPECT_THAT(read_text(tmp / "out/tuned.yaml"),
              HasSubstr("controllers:\n  bsmc:\n    type: bsmc\n"));
  EXPECT_THAT(read_text(tmp / "out/report.md"), HasSubstr("GN_ISRES"));
  EXPECT_THAT(r.out, HasSubstr("in 6 simulations"));
}

TEST(CliTune, BadFlagsAreExitTwoWithTheFlagNamed) {
  TempDir tmp;
  const std::string out = (tmp / "out").string();
  CliResult r = run_cli({"tune", kCondition1.string(), "--controller", "bsmc", "--weights", "1,1",
                         "--budget", "4", "--out", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err,
              HasSubstr("--weights '1,1': expected 5 weights, one per DOF (x y z theta psi)"));
  r = run_cli({"tune", kCondition1.string(), "--controller", "pid", "--out", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--controller 'pid': no such controller in"));
  r = run_cli(
      {"tune", kCondition1.string(), "--controller", "bsmc", "--objective", "MSE", "--out", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--objective 'MSE': expected one of: IAE, ITAE, ISE"));
  r = run_cli({"tune", kCondition1.string(), "--controller", "bsmc", "--penalty", "effort:1",
               "--out", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--penalty 'effort:1': expected effort=W and/or chattering=W"));
  EXPECT_FALSE(fs::exists(tmp / "out"));  // nothing written on bad input
}

// Both write a staging folder and swap it in whole: a folder that is not uuvtrack's is never
// touched, and a rerun replaces the earlier output as a whole.
TEST(CliTune, TuneAndCompareReplaceOnlyTheirOwnFoldersAndWhole) {
  TempDir tmp;
  const fs::path home = tmp / "home";
  fs::create_directories(home);
  write_text(home / "notes.txt", "precious\n");
  for (const std::string command : {"tune", "compare"}) {
    std::vector<std::string> args{command, kCondition1.string(), "--horizon", "0.5", "--budget",
                                  "2", "--out", home.string()};
    if (command == "tune") args.insert(args.end(), {"--controller", "bsmc"});
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_THAT(r.err, HasSubstr("is not a uuvtrack output folder")) << command;
    EXPECT_EQ(files_in(home), (std::vector<std::string>{"notes.txt"})) << command;
  }
  const fs::path out = tmp / "out";
  const auto tune = [&] {
    return run_cli({"tune", kCondition1.string(), "--controller", "bsmc", "--horizon", "0.5",
                    "--budget", "2", "--out", out.string()});
  };
  ASSERT_EQ(tune().exit_code, 0);
  write_text(out / "stale.txt", "from an earlier run\n");
  ASSERT_EQ(tune().exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_TRUE(fs::exists(out / "tuned.yaml"));
  EXPECT_EQ(files_in(tmp.path()), (std::vector<std::string>{"home", "out"}));  // no staging left
}

TEST(CliCompare, WritesDefaultAndTunedRunFoldersAndTheTable) {
  TempDir tmp;
  const fs::path scenario =
      tmp.write("two.yaml", condition1_text().substr(0, condition1_text().find("controllers:")) +
                                "controllers:\n  pid: {}\n  adrc: {}\n");
  const CliResult r = run_cli({"compare", scenario.string(), "--horizon", "2", "--budget", "4",
                               "--out", (tmp / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* dir : {"default", "tuned"})
    EXPECT_EQ(files_in(tmp / "out" / dir),
              (std::vector<std::string>{".uuvtrack-output", "adrc.csv", "metrics.json",
                                        "metrics.md", "pid.csv", "scenario.yaml"}))
        << dir;
  EXPECT_EQ(files_in(tmp / "out/tune"), (std::vector<std::string>{"adrc", "pid"}));
  const std::string table = read_text(tmp / "out/comparison.md");
  EXPECT_THAT(table, HasSubstr("| pid |"));
  EXPECT_THAT(table, HasSubstr("| adrc |"));
  // The tuned folder's scenario is the tuned one, and valid.
  const CliResult v = run_cli({"validate", (tmp / "out/tuned/scenario.yaml").string()});
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_THAT(read_text(tmp / "out/tuned/scenario.yaml"),
              HasSubstr("# uuvtrack compare: the tuned gains"));
}

TEST(CliCompare, PaperAllTypesDoesTheThreeConditionsWithEveryType) {
  TempDir tmp;
  const CliResult r = run_cli({"compare", "--paper", "--all-types", "--horizon", "0.5", "--budget",
                               "2", "--out", (tmp / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* condition : {"condition1", "condition2", "condition3"}) {
    const std::vector<std::string> csv = files_in(tmp / "out" / condition / "tuned");
    // 8 CSVs, metrics.json, metrics.md, scenario.yaml and the output marker
    EXPECT_EQ(csv.size(), 8u + 4u) << condition;
    EXPECT_EQ(files_in(tmp / "out" / condition / "tune").size(), 8u) << condition;
  }
  EXPECT_THAT(read_text(tmp / "out/comparison.md"), HasSubstr("## condition3"));
  const CliResult both =
      run_cli({"compare", kCondition1.string(), "--paper", "--out", (tmp / "out2").string()});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_THAT(both.err, HasSubstr("--paper: give either a scenario file or --paper, not both"));
}

}  // namespace
}  // namespace cli_test
