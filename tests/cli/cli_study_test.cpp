// `uuvtrack study` and `uuvtrack merge` as programs: the same runs.csv whatever the jobs,
// shards plus merge, resume after SIGKILL; bad input exits 2 naming file, line and key; and
// `--set` on `run`. Studies use short horizons (a few ms per run).

#include <fcntl.h>
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/cli_helpers.h"

extern char** environ;

using namespace cli_test;
using ::testing::HasSubstr;

namespace {


std::vector<std::string> study_args(const fs::path& out, const std::string& runs,
                                    const std::string& horizon) {
  return {"study",       kStudy.string(),
          "--out",       out.string(),
          "--runs",      runs,
          "--set",       "simulation.horizon=" + horizon,
          "--bootstrap", "200",
          "--no-plots"};
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

size_t line_count(const fs::path& path) {
  const std::string text = read_text(path);
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(CliStudy, ARunsCsvLargerThanTheInputFilesLimitIsReadBack) {
  // 5,000 runs of three controllers: about 18 MB of runs.csv, which the study reads back at its
  // end (sorted, summarised). It was read with the input files' 16 MiB limit and refused.
  TempDir dir;
  const CliResult r =
      run_cli(with(study_args(dir / "big", "5000", "0.002"), {"--jobs", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(dir / "big" / "runs.csv"), std::uintmax_t{16} << 20);
  EXPECT_TRUE(fs::exists(dir / "big" / "summary.json"));
}

TEST(CliStudy, SameRunsWhateverTheJobsAndShards) {
  TempDir one, two, s1, s2, merged;
  ASSERT_EQ(run_cli(study_args(one.path(), "6", "0.5")).exit_code, 0);
  const CliResult r = run_cli(with(study_args(two.path(), "6", "0.5"), {"--jobs", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("18 rows written"));
  EXPECT_EQ(line_count(one / "runs.csv"), 19u);
  EXPECT_EQ(read_text(one / "runs.csv"), read_text(two / "runs.csv"));
  EXPECT_EQ(read_text(one / "summary.json"), read_text(two / "summary.json"));
  ASSERT_EQ(run_cli(with(study_args(s1.path(), "6", "0.5"), {"--shard", "1/2"})).exit_code, 0);
  ASSERT_EQ(run_cli(with(study_args(s2.path(), "6", "0.5"), {"--shard", "2/2"})).exit_code, 0);
  EXPECT_EQ(line_count(s1 / "runs.csv"), 10u);
  const CliResult m = run_cli({"merge", s2.path().string(), s1.path().string(), "--out",
                               merged.path().string(), "--bootstrap", "200", "--no-plots"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_THAT(m.out, HasSubstr("18 rows from 2 folders"));
  EXPECT_EQ(read_text(merged / "runs.csv"), read_text(one / "runs.csv"));
  EXPECT_EQ(read_text(merged / "summary.json"), read_text(one / "summary.json"));
  const nlohmann::json timing = nlohmann::json::parse(read_text(two / "timing.json"));
  EXPECT_EQ(timing["jobs"], 2);
  EXPECT_EQ(read_text(one / "summary.json").find("wall_time"), std::string::npos);
}

TEST(CliStudy, ResumeAfterSigkillGivesTheFullRun) {
  TempDir full, killed;
  const std::vector<std::string> args = study_args(killed.path(), "40", "4");
  ASSERT_EQ(run_cli(study_args(full.path(), "40", "4")).exit_code, 0);
  const size_t total = line_count(full / "runs.csv");
  ASSERT_EQ(total, 121u);

  // Start the study, kill it with SIGKILL once a few rows are written.
  std::vector<std::string> argv_text{UUVTRACK_CLI};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  const fs::path csv = killed / "runs.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    if (fs::exists(csv, ec) && line_count(csv) >= 7) break;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study finished before it was killed";
  const size_t partial = line_count(csv);
  EXPECT_LT(partial, total);
  EXPECT_FALSE(fs::exists(killed / "summary.json"));

  const CliResult again = run_cli(args);  // no --resume: refused
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.err, HasSubstr("--resume"));
  const CliResult resumed = run_cli(with(args, {"--resume", "--jobs", "2"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr(fmt::format("{} already there", partial - 1)));
  EXPECT_EQ(read_text(csv), read_text(full / "runs.csv"));
  EXPECT_EQ(read_text(killed / "summary.json"), read_text(full / "summary.json"));
}

TEST(CliStudy, BadInputExitsTwoNamingFileLineAndKey) {
  TempDir dir;
  const fs::path study =
      dir.write("bad.yaml",
                "scenario: " + kCondition1.string() +
                    "\nruns: 2\nvary:\n  - {key: vehicle.m, uniform: [0.8, 1.2], relativ: true}\n");
  const CliResult r = run_cli({"study", study.string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(study.string() + ":4: unknown key 'vary[0].relativ'"));
  const fs::path typo =
      dir.write("typo.yaml", "scenario: " + kCondition1.string() +
                                 "\nvary:\n  - {key: vehicle.mass, values: [1]}\n");
  const CliResult t = run_cli({"study", typo.string(), "--out", (dir / "out").string()});
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_THAT(t.err, HasSubstr(typo.string() + ":3: vary[0].key: key 'vehicle.mass'"));
  EXPECT_EQ(run_cli(with(study_args(dir / "o", "2", "0.5"), {"--shard", "0/2"})).exit_code, 2);
  EXPECT_EQ(run_cli(with(study_args(dir / "o", "2", "0.5"), {"--controller", "pid"})).exit_code, 2);
  EXPECT_EQ(
      run_cli(with(study_args(dir / "o", "2", "0.5"), {"--set", "initial.eta[7]=1"})).exit_code, 2);
  const CliResult m = run_cli({"merge", dir.path().string(), "--out", (dir / "m").string()});
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_THAT(m.err, HasSubstr("not a study folder"));
}

TEST(CliStudy, SetChangesARunsScenario) {
  TempDir dir;
  const CliResult r = run_cli(
      {"run", kCondition1.string(), "--out", dir.path().string(), "--no-plots", "--controller",
       "bsmc", "--set", "simulation.horizon=0.5", "--set", "initial.eta=[15, 7, 2.7, 0, 0]"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "metrics.json"));
  EXPECT_EQ(j["scenario"]["horizon_s"], 0.5);
  EXPECT_EQ(j["scenario"]["eta0"][1], 7.0);
  // paper: every condition gets the assignment (built-in scenarios and --scenarios alike).
  const CliResult p = run_cli({"paper", "--out", (dir / "paper").string(), "--no-plots", "--set",
                               "simulation.horizon=0.3"});
  ASSERT_TRUE(p.exit_code == 0 || p.exit_code == 3) << p.err;
  for (int n = 1; n <= 3; ++n) {
    const nlohmann::json c = nlohmann::json::parse(
        read_text(dir / "paper" / ("condition" + std::to_string(n)) / "metrics.json"));
    EXPECT_EQ(c["scenario"]["horizon_s"], 0.3) << n;
  }
  const CliResult bad = run_cli({"run", kCondition1.string(), "--out", (dir / "b").string(),
                                 "--no-plots", "--set", "simulation.horizon"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("expected KEY=VALUE"));
}

}  // namespace
