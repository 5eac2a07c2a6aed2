// Output folders replaced as a whole (issue 8, class 3): --out holds the old run or the new
// one, never a mix, whatever happens: a re-run with fewer controllers, SIGINT/SIGTERM at any
// moment (exit 130/143), SIGKILL (the next run cleans up), a write failure (exit 4, the old
// folder intact). A folder that is not uuvtrack's is never replaced.

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;
using Files = std::map<std::string, std::string>;  // name -> content

namespace {

constexpr int kWriteFailed = 4;

/// Every file in `dir` (not recursive) with its bytes.
Files snapshot(const fs::path& dir) {
  Files files;
  for (const std::string& name : files_in(dir)) files[name] = read_text(dir / name);
  return files;
}

/// What is beside `out` in its parent folder (staging leftovers would show here).
std::vector<std::string> beside(const fs::path& out) { return files_in(out.parent_path()); }

/// condition1 with this horizon, as s<horizon>.yaml in `tmp`.
fs::path scenario(const TempDir& tmp, const std::string& horizon = "5") {
  std::string text = replaced(condition1_text(), "horizon: 60", "horizon: " + horizon);
  text = replaced(text, "settling_time: 10", "settling_time: 2");
  return tmp.write("s" + horizon + ".yaml", text);
}

/// The output folder, alone in a folder of its own (so that leftovers beside it show).
fs::path out_in(const TempDir& tmp) {
  fs::create_directories(tmp / "o");
  return tmp / "o" / "out";
}

/// Starts the CLI without waiting; its output goes to files in `tmp`.
pid_t start_cli(const TempDir& tmp, const std::vector<std::string>& args) {
  const std::string program = cli_program();
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = ::open((tmp / "stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open((tmp / "stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits (up to 20 s) until the run started by start_cli has made its staging folder beside
/// `out`, i.e. is past loading and about to run (start-up is slow under the sanitizers).
void wait_for_staging(const fs::path& out) {
  for (int i = 0; i < 2000; ++i) {
    for (const std::string& name : beside(out))
      if (name.find(".uuvtrack-staging-") != std::string::npos) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ADD_FAILURE() << "no staging folder appeared beside " << out;
}

/// Waits for `pid`: its exit code, or 128 + the signal that killed it.
int wait_cli(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(CliOutputFolder, ARerunWithFewerControllersLeavesOnlyItsOwnFiles) {
  TempDir tmp;
  const fs::path s = scenario(tmp), out = out_in(tmp);
  ASSERT_EQ(run_cli({"run", s, "--out", out, "--no-plots"}).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "fdo-ntsmc.csv"));
  ASSERT_EQ(run_cli({"run", s, "--out", out, "--no-plots", "--controller", "bsmc"}).exit_code, 0);
  EXPECT_EQ(files_in(out), (std::vector<std::string>{".uuvtrack-output", "bsmc.csv", "metrics.json", "metrics.md", "scenario.yaml"}));
  EXPECT_EQ(beside(out), (std::vector<std::string>{"out"}));
}

TEST(CliOutputFolder, AFolderThatIsNotUuvtracksIsNeverReplaced) {
  TempDir tmp;
  const fs::path home = tmp / "home";
  fs::create_directories(home / "documents");
  write_text(home / ".bashrc", "precious\n");
  for (const std::vector<std::string>& args : {std::vector<std::string>{"run", scenario(tmp).string()}, std::vector<std::string>{"paper"}}) {
    std::vector<std::string> all = args;
    all.insert(all.end(), {"--out", home.string(), "--no-plots"});
    const CliResult r = run_cli(all);
    EXPECT_EQ(r.exit_code, kBadInput) << r.err;
    EXPECT_THAT(r.err, HasSubstr("--out " + home.string() + ": exists, is not empty and is not a uuvtrack output folder (it has no .uuvtrack-output file)"));
    EXPECT_EQ(files_in(home), (std::vector<std::string>{".bashrc", "documents"}));
    EXPECT_EQ(read_text(home / ".bashrc"), "precious\n");
  }
  // An empty folder is fine.
  fs::create_directories(tmp / "empty");
  EXPECT_EQ(run_cli({"run", scenario(tmp), "--out", tmp / "empty", "--no-plots"}).exit_code, 0);
}

TEST(CliOutputFolder, AWriteFailureExitsFourNamingTheFileAndLeavesTheOldFolder) {
  TempDir tmp;
  const fs::path s = scenario(tmp), out = out_in(tmp);
  ASSERT_EQ(run_cli({"run", s, "--out", out, "--no-plots", "--controller", "bsmc"}).exit_code, 0);
  const Files old = snapshot(out);
  // A file-size limit of 64 blocks: the first CSV (about 500 kB) cannot be written.
  const CliResult r = run_cli({"run", s, "--out", out, "--no-plots"}, "ulimit -f 64; ");
  EXPECT_EQ(r.exit_code, kWriteFailed) << r.err;
  EXPECT_THAT(r.err, HasSubstr("error: cannot write "));
  EXPECT_THAT(r.err, HasSubstr("fdo-ntsmc.csv: File too large; --out is left as it was"));
  EXPECT_TRUE(snapshot(out) == old) << "the old folder changed";
  EXPECT_EQ(beside(out), (std::vector<std::string>{"out"}));
}

TEST(CliOutputFolder, SigtermAndSigintLeaveTheOldFolderByteIdentical) {
  for (const auto& [sig, code] : {std::pair{SIGTERM, 143}, std::pair{SIGINT, 130}}) {
    TempDir tmp;
    const fs::path out = out_in(tmp);
    ASSERT_EQ(run_cli({"run", scenario(tmp), "--out", out, "--no-plots", "--controller", "bsmc"}).exit_code, 0);
    const Files old = snapshot(out);
    const pid_t pid = start_cli(tmp, {"run", scenario(tmp, "600").string(), "--out", out.string(), "--no-plots"});
    wait_for_staging(out);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // well into the simulation
    ASSERT_EQ(::kill(pid, sig), 0);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(wait_cli(pid), code) << read_text(tmp / "stderr");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    EXPECT_THAT(read_text(tmp / "stderr"), HasSubstr("--out is left as it was"));
    EXPECT_TRUE(snapshot(out) == old) << "signal " << sig << ": the old folder changed";
    EXPECT_EQ(beside(out), (std::vector<std::string>{"out"}));
  }
}

TEST(CliOutputFolder, ASignalAtAnyMomentLeavesTheOldRunOrTheNewOneWhole) {
  TempDir tmp;
  const fs::path out = out_in(tmp);
  ASSERT_EQ(run_cli({"run", scenario(tmp), "--out", out, "--no-plots", "--controller", "bsmc"}).exit_code, 0);
  Files old = snapshot(out);
  const fs::path s = scenario(tmp, "40");  // about 0.4 s of work, then 2.5 MB of writing
  int old_seen = 0, new_seen = 0;
  for (int ms = 0; ms <= 900; ms += 60) {
    const pid_t pid = start_cli(tmp, {"run", s.string(), "--out", out.string(), "--no-plots"});
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    ::kill(pid, SIGTERM);
    const int code = wait_cli(pid);
    EXPECT_TRUE(code == 143 || code == 0) << ms << " ms: exit " << code;
    const Files now = snapshot(out);
    if (now == old) {
      ++old_seen;
      continue;
    }
    ++new_seen;
    // Not the old folder: then wholly the new one, every file there and complete.
    EXPECT_EQ(files_in(out), (std::vector<std::string>{".uuvtrack-output", "bsmc.csv", "fdo-ntsmc.csv", "metrics.json", "metrics.md", "ntsmc.csv", "scenario.yaml"})) << ms << " ms";
    const auto metrics = nlohmann::json::parse(now.at("metrics.json"));
    EXPECT_EQ(metrics["scenario"]["horizon_s"], 40.0);
    for (const char* c : {"bsmc.csv", "fdo-ntsmc.csv", "ntsmc.csv"})
      EXPECT_EQ(csv_lines(out / c).size(), 4002u) << ms << " ms: " << c << " is not whole";
    // Put the old run back for the next moment (its metrics.json has its own time stamps).
    fs::remove_all(out);
    ASSERT_EQ(run_cli({"run", scenario(tmp), "--out", out, "--no-plots", "--controller", "bsmc"}).exit_code, 0);
    old = snapshot(out);
  }
  EXPECT_GT(old_seen, 0);
  EXPECT_EQ(beside(out), (std::vector<std::string>{"out"}));
}

TEST(CliOutputFolder, AStaleStagingFolderFromSigkillIsCleanedByTheNextRun) {
  TempDir tmp;
  const fs::path out = out_in(tmp);
  const pid_t pid = start_cli(tmp, {"run", scenario(tmp, "600").string(), "--out", out.string(), "--no-plots"});
  wait_for_staging(out);
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_cli(pid), 128 + SIGKILL);
  std::vector<std::string> left = beside(out);
  ASSERT_EQ(left.size(), 1u);  // the staging folder
  EXPECT_THAT(left[0], HasSubstr(".out.uuvtrack-staging-" + std::to_string(pid)));
  EXPECT_FALSE(fs::exists(out));
  ASSERT_EQ(run_cli({"run", scenario(tmp), "--out", out, "--no-plots", "--controller", "bsmc"}).exit_code, 0);
  EXPECT_EQ(beside(out), (std::vector<std::string>{"out"}));
}

TEST(CliOutputFolder, APlantedSymlinkIsNotFollowed) {
  TempDir tmp;
  const fs::path out = out_in(tmp), victim = tmp / "victim";
  write_text(victim, "untouched\n");
  fs::create_directories(out);
  write_text(out / ".uuvtrack-output", "");
  fs::create_symlink(victim, out / "bsmc.csv");
  fs::create_symlink(victim, out / "metrics.json");
  ASSERT_EQ(run_cli({"run", scenario(tmp), "--out", out, "--no-plots", "--controller", "bsmc"}).exit_code, 0);
  EXPECT_EQ(read_text(victim), "untouched\n");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / "bsmc.csv")));
}

TEST(CliOutputFolder, AScenarioPathThatIsNotUtf8StillGivesValidJson) {
  TempDir tmp;
  const fs::path s = tmp.write("s\xff.yaml", read_text(scenario(tmp)));
  const CliResult r = run_cli({"run", s, "--out", tmp / "out", "--no-plots", "--controller", "bsmc"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto metrics = nlohmann::json::parse(read_text(tmp / "out/metrics.json"));
  EXPECT_EQ(metrics["scenario"]["name"], "condition1");
}

}  // namespace
