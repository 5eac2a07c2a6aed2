// `uuvtrack study` into its own earlier output folder: a complete study there is replaced as
// a whole, as `run` replaces its folder (built beside it, then swapped in); an interrupted
// re-run leaves the earlier study as it was; an unfinished one still needs --resume. And
// --formats on `study` and `merge`, as on `run`.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;

namespace {


std::vector<std::string> study_args(const fs::path& out, const std::string& runs) {
  return {"study", kStudy.string(),           "--out",       out.string(), "--runs",    runs,
          "--set", "simulation.horizon=0.05", "--bootstrap", "200",        "--no-plots"};
}

/// The names in `dir` that start with '.' and contain "staging" or "old": what a staged
/// replacement leaves beside its folder while it works.
std::vector<std::string> staging_left(const fs::path& dir) {
  std::vector<std::string> out;
  for (const std::string& name : files_in(dir))
    if (name.starts_with(".") &&
        (name.find("staging") != std::string::npos || name.find("old") != std::string::npos))
      out.push_back(name);
  return out;
}

TEST(CliStudyReplace, ACompleteStudyIsReplacedAsAWhole) {
  TempDir dir;
  const fs::path out = dir / "s";
  ASSERT_EQ(run_cli(study_args(out, "3")).exit_code, 0);
  write_text(out / "stale.txt", "from the earlier study\n");
  const CliResult again = run_cli(study_args(out, "4"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_EQ(csv_lines(out / "runs.csv").size(), 1u + 4 * 3);  // the new study's rows only
  EXPECT_THAT(read_text(out / "study.json"), HasSubstr("\"runs\": 4"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(staging_left(dir.path()).empty());
  // --resume still continues (here: nothing left to run).
  const CliResult resumed = run_cli([&] {
    auto a = study_args(out, "4");
    a.push_back("--resume");
    return a;
  }());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("12 already there"));
}

TEST(CliStudyReplace, AnInterruptedReplacementLeavesTheEarlierStudy) {
  TempDir dir;
  const fs::path out = dir / "s";
  ASSERT_EQ(run_cli(study_args(out, "3")).exit_code, 0);
  const std::string before_csv = read_text(out / "runs.csv");
  const std::string before_summary = read_text(out / "summary.json");
  // A re-run far too long to end by itself, interrupted once the new study's first rows are
  // written beside the old one.
  const std::string staged_csv =
      shell_quoted(dir.path().string()) + "/.s.uuvtrack-staging-*/runs.csv";
  const std::string cmd =
      shell_quoted(cli_program()) + " study " + shell_quoted(kStudy.string()) + " --out " +
      shell_quoted(out.string()) + " --runs 20000 --set simulation.horizon=2 --no-plots 2>" +
      shell_quoted((dir / "err").string()) + " >/dev/null & pid=$!; for i in $(seq 1 1200); do " +
      "[ $(cat " + staged_csv + " 2>/dev/null | wc -l) -gt 2 ] && break; sleep 0.05; done; " +
      "kill -INT $pid; wait $pid; echo $? >" + shell_quoted((dir / "rc").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(read_text(dir / "rc"), "130\n");
  EXPECT_THAT(read_text(dir / "err"), HasSubstr("is left as it was (the earlier study)"));
  EXPECT_EQ(read_text(out / "runs.csv"), before_csv);
  EXPECT_EQ(read_text(out / "summary.json"), before_summary);
  // The next study removes what the interrupted one left beside the folder.
  ASSERT_EQ(run_cli(study_args(out, "2")).exit_code, 0);
  EXPECT_TRUE(staging_left(dir.path()).empty()) << staging_left(dir.path()).front();
  EXPECT_EQ(csv_lines(out / "runs.csv").size(), 1u + 2 * 3);
}

TEST(CliStudyReplace, AnUnfinishedStudyStillNeedsResume) {
  TempDir dir;
  const fs::path out = dir / "s";
  ASSERT_EQ(run_cli(study_args(out, "3")).exit_code, 0);
  fs::remove(out / "summary.json");  // as a killed study leaves it
  const CliResult again = run_cli(study_args(out, "3"));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.err, HasSubstr("holds an unfinished study"));
  EXPECT_THAT(again.err, HasSubstr("--resume"));
  EXPECT_TRUE(fs::exists(out / "runs.csv"));
}

TEST(CliStudyReplace, StudyAndMergeTakeFormats) {
  TempDir dir;
  auto args = study_args(dir / "s", "2");
  args.insert(args.end(), {"--formats", "png,pdf"});
  const CliResult ok = run_cli(args);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  args.back() = "png,bmp";
  const CliResult bad = run_cli(args);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.err, HasSubstr("'bmp' is not a figure format"));
  const CliResult merged = run_cli({"merge", (dir / "s").string(), "--out", (dir / "m").string(),
                                    "--bootstrap", "200", "--no-plots", "--formats", "svg"});
  EXPECT_EQ(merged.exit_code, 0) << merged.err;
}

}  // namespace
