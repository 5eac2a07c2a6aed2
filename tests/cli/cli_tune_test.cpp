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


/// A study of condition 1 over 1 s: 6 draws of the plant's mass and a disturbance phase.
fs::path small_study(const TempDir& tmp, const std::string& extra_vary = "") {
  const fs::path file = tmp / (extra_vary.empty() ? "small-study.yaml" : "grid-study.yaml");
  write_text(file, "scenario: " + kCondition1.string() +
                       "\ncontrollers: [bsmc, ntsmc]\nruns: 6\nseed: 2\nvary:\n"
                       "  - {key: \"disturbance.delta[0].cos.phi\", uniform: [-pi, pi]}\n"
                       "  - {key: vehicle.m, uniform: [0.8, 1.2], relative: true}\n" +
                       extra_vary);
  return file;
}

TEST(CliTuneStudy, TunesOnTrainingDrawsAndScoresOnHeldOutOnes) {
  TempDir tmp;
  const fs::path study = small_study(tmp);
  const CliResult r = run_cli({"tune", "--study", study.string(), "--controller", "bsmc",
                               "--train", "2", "--test", "3", "--horizon", "1", "--budget", "5",
                               "--aggregate", "p90", "--jobs", "2", "--out",
                               (tmp / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_in(tmp / "out"),
            (std::vector<std::string>{".uuvtrack-output", "held-out.csv", "history.csv",
                                      "report.md", "tuned.yaml"}));
  const std::vector<std::string> rows = csv_lines(tmp / "out/held-out.csv");
  ASSERT_EQ(rows.size(), 4u);  // header + runs 2, 3, 4
  EXPECT_EQ(rows[1].substr(0, 2), "2,");
  EXPECT_EQ(rows[3].substr(0, 2), "4,");
  EXPECT_THAT(r.out, HasSubstr("objective: p90 over the draws of ITAE"));
  EXPECT_THAT(r.out, HasSubstr("training draws (in sample), runs 0-1: default "));
  EXPECT_THAT(r.out, HasSubstr("held-out draws, runs 2-4:  default "));
  EXPECT_THAT(read_text(tmp / "out/report.md"), HasSubstr("| **held out** | 2-4 |"));
  // The same command, the same files.
  const CliResult again = run_cli({"tune", "--study", study.string(), "--controller", "bsmc",
                                   "--train", "2", "--test", "3", "--horizon", "1", "--budget",
                                   "5", "--aggregate", "p90", "--out", (tmp / "again").string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  for (const char* f : {"held-out.csv", "history.csv", "tuned.yaml"})
    EXPECT_EQ(read_text(tmp / "out" / f), read_text(tmp / "again" / f)) << f;
}

TEST(CliTuneStudy, CompareStudyScoresEveryControllerOnTheSameHeldOutDraws) {
  TempDir tmp;
  const CliResult r = run_cli({"compare", "--study", small_study(tmp).string(), "--train", "2",
                               "--test", "2", "--horizon", "1", "--budget", "4", "--out",
                               (tmp / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = read_text(tmp / "out/comparison.md");
  EXPECT_THAT(md, HasSubstr("| controller | training: default | training: tuned | held out: "
                            "default | held out: tuned | held-out change | gains at a bound |"));
  EXPECT_THAT(md, HasSubstr("| bsmc | "));
  EXPECT_THAT(md, HasSubstr("| ntsmc | "));
  EXPECT_THAT(md, HasSubstr("on runs 2-3 (2 held-out draws)"));
  EXPECT_THAT(r.out, HasSubstr("| held out: default |"));
  for (const char* name : {"bsmc", "ntsmc"})
    EXPECT_EQ(csv_lines(tmp / "out/tune" / name / "held-out.csv").size(), 3u) << name;
}

TEST(CliTuneStudy, BadStudyFlagsAreExitTwoWithTheFlagNamed) {
  TempDir tmp;
  const std::string study = small_study(tmp).string(), out = (tmp / "out").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"tune", kCondition1.string(), "--controller", "bsmc", "--train", "3", "--out", out},
       "--train 3: only with --study STUDY.yaml (a scenario is one draw: nothing is held out)"},
      {{"tune", kCondition1.string(), "--study", study, "--controller", "bsmc", "--out", out},
       "give either a scenario file"},
      {{"tune", "--controller", "bsmc", "--out", out},
       "tune: expected a scenario file or --study STUDY.yaml"},
      {{"tune", "--study", study, "--controller", "bsmc", "--train", "4", "--test", "3", "--out",
        out},
       "--train 4 --test 3: 7 draws, but " + study + " has runs: 6: expected train + test <= 6 (or raise the study's `runs:`)"},
      {{"tune", "--study", study, "--controller", "bsmc", "--aggregate", "median", "--out", out},
       "--aggregate 'median': expected one of: mean, p90, max"},
      {{"tune", "--study", study, "--controller", "pid", "--out", out},
       "--controller 'pid': no such controller in " + study},
      {{"tune", "--study", study, "--controller", "bsmc", "--bounds", "bsmc.c1=2", "--out", out},
       "--bounds 'bsmc.c1=2': expected SECTION.KEY=LO:HI"},
      {{"tune", "--study", study, "--controller", "bsmc", "--bounds", "bsmc.c1=3:2", "--out",
        out},
       "--bounds 'bsmc.c1=3:2': expected LO < HI"},
      {{"tune", "--study", study, "--controller", "bsmc", "--bounds", "ntsmc.kappa=1:2", "--out",
        out},
       "--bounds 'ntsmc.kappa=1:2': ntsmc.kappa is no gain to tune here"},
      {{"compare", "--study", study, "--train", "0", "--out", out},
       "--train 0: expected at least 1 draw"},
      {{"tune", "--study", small_study(tmp, "  - {key: controllers.bsmc.bsmc.c1, values: [1, 2]}\n").string(),
        "--controller", "bsmc", "--out", out},
       "grid-study.yaml:8: `controllers.bsmc.bsmc.c1` is a grid axis"},
  };
  for (const auto& [args, message] : cases) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << message;
    EXPECT_THAT(r.err, HasSubstr(message));
  }
  EXPECT_FALSE(fs::exists(tmp / "out"));  // nothing written on bad input
}

}  // namespace
}  // namespace cli_test
