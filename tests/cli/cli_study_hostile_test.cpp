// `uuvtrack study`, `--resume` and `merge` under hostile and careless input (issue 20): rows
// read back are checked against the study (forged, duplicated, foreign rows and drawn values
// refused, naming the file and line); one writer at a time (a lock, exit 4); no symlink in the
// folder followed; folders of another kind refused; limits checked before any run. Studies
// are tiny (3 runs of 0.3 s).

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {


std::vector<std::string> study_args(const fs::path& out, std::vector<std::string> more = {}) {
  std::vector<std::string> args{"study",       kStudy.string(), "--out",    out.string(),
                                "--runs",      "3",             "--set",    "simulation.horizon=0.3",
                                "--bootstrap", "200",           "--no-plots"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

/// A finished study of 3 runs in `dir`.
void make_study(const fs::path& dir, std::vector<std::string> more = {}) {
  const CliResult r = run_cli(study_args(dir, std::move(more)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

/// The lines of a file, without their newlines.
std::vector<std::string> lines_of(const fs::path& path) {
  std::vector<std::string> lines;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Appends `line` (and a newline) to `path`.
void append_line(const fs::path& path, const std::string& line) {
  write_text(path, read_text(path) + line + "\n");
}

/// `line` with its field `k` (0-based) replaced by `value`.
std::string with_field(const std::string& line, size_t k, const std::string& value) {
  std::vector<std::string> f = split(line);
  f.at(k) = value;
  std::string out;
  for (size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + f[i];
  return out;
}

TEST(CliStudyHostile, ResumeRefusesADuplicatedRowNamingFileAndLine) {
  TempDir dir;
  make_study(dir / "s");
  const fs::path csv = dir / "s" / "runs.csv";
  append_line(csv, lines_of(csv).at(1));  // line 11: row 1 again
  const CliResult r = run_cli(study_args(dir / "s", {"--resume"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("runs.csv:11: a second row for run 0"));
}

TEST(CliStudyHostile, ResumeRefusesARowOutsideTheStudyOrOfAnotherController) {
  TempDir dir;
  make_study(dir / "s");
  const fs::path csv = dir / "s" / "runs.csv";
  const std::string original = read_text(csv);
  const std::string row = lines_of(csv).at(1);
  append_line(csv, with_field(row, 0, "999"));
  CliResult r = run_cli(study_args(dir / "s", {"--resume"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("runs.csv:11: run index 999 is not in the study (expected 0 to 2)"));

  const std::vector<std::string> header = split(lines_of(csv).at(0));
  const auto controller = static_cast<size_t>(
      std::find(header.begin(), header.end(), "controller") - header.begin());
  write_text(csv, original);
  // A row of run 2 for a controller the study does not have.
  append_line(csv, with_field(with_field(row, 0, "2"), controller, "evil"));
  r = run_cli(study_args(dir / "s", {"--resume"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("runs.csv:11: controller 'evil' is not one of the study's"));
}

TEST(CliStudyHostile, ResumeRefusesADrawnValueTheStudyDoesNotGive) {
  TempDir dir;
  make_study(dir / "s");
  const fs::path csv = dir / "s" / "runs.csv";
  std::vector<std::string> lines = lines_of(csv);
  lines.at(4) = with_field(lines.at(4), 2, "0.125");  // the first drawn value of row 4
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  write_text(csv, text);
  const CliResult r = run_cli(study_args(dir / "s", {"--resume"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("runs.csv:5: disturbance.delta[0].cos.phi '0.125': not the value"));
}

TEST(CliStudyHostile, MergeRefusesAForgedShardRow) {
  TempDir dir;
  make_study(dir / "s1", {"--shard", "1/2"});
  make_study(dir / "s2", {"--shard", "2/2"});
  const fs::path csv = dir / "s2" / "runs.csv";
  append_line(csv, with_field(lines_of(csv).at(1), 0, "5000"));
  const CliResult r = run_cli({"merge", (dir / "s1").string(), (dir / "s2").string(), "--out",
                               (dir / "m").string(), "--no-plots"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("s2/runs.csv:5: run index 5000 is not in the study"));
  EXPECT_FALSE(fs::exists(dir / "m" / "runs.csv"));
}

TEST(CliStudyHostile, ASecondWriterExitsFourNamingTheFirst) {
  TempDir dir;
  make_study(dir / "s");
  // Another process holds the folder's lock (as a running study does).
  const int fd = ::open((dir / "s" / ".uuvtrack-lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  ASSERT_EQ(::pwrite(fd, "4242\n", 5, 0), 5);
  const std::string before = read_text(dir / "s" / "runs.csv");
  const CliResult resume = run_cli(study_args(dir / "s", {"--resume"}));
  EXPECT_EQ(resume.exit_code, 4);
  EXPECT_THAT(resume.err, HasSubstr("s is being written by process 4242"));
  make_study(dir / "other");
  const CliResult merge =
      run_cli({"merge", (dir / "other").string(), "--out", (dir / "s").string(), "--no-plots"});
  EXPECT_EQ(merge.exit_code, 4);
  EXPECT_THAT(merge.err, HasSubstr("is being written by process 4242"));
  EXPECT_EQ(read_text(dir / "s" / "runs.csv"), before);
  ::close(fd);
  const CliResult after = run_cli(study_args(dir / "s", {"--resume"}));
  EXPECT_EQ(after.exit_code, 0) << after.err;
}

TEST(CliStudyHostile, AFolderStillBeingWrittenIsNotMerged) {
  TempDir dir;
  make_study(dir / "shard");
  // A study still writes the shard (it holds the folder's lock): merging it now would take a
  // half-written runs.csv.
  const int fd = ::open((dir / "shard" / ".uuvtrack-lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  ASSERT_EQ(::pwrite(fd, "4343\n", 5, 0), 5);
  const CliResult busy =
      run_cli({"merge", (dir / "shard").string(), "--out", (dir / "m").string(), "--no-plots"});
  EXPECT_EQ(busy.exit_code, 4);
  EXPECT_THAT(busy.err, HasSubstr("shard is being written by process 4343"));
  EXPECT_FALSE(fs::exists(dir / "m" / "runs.csv"));
  ::close(fd);
  // Once the writer is gone, the same merge goes through, and two merges may read one folder.
  const CliResult done =
      run_cli({"merge", (dir / "shard").string(), "--out", (dir / "m").string(), "--no-plots"});
  EXPECT_EQ(done.exit_code, 0) << done.err;
  EXPECT_EQ(read_text(dir / "m" / "runs.csv"), read_text(dir / "shard" / "runs.csv"));
}

TEST(CliStudyHostile, APlantedSymlinkIsNeverFollowed) {
  TempDir dir;
  // A folder marked as a study's, its runs.csv a dangling symlink to a file outside it.
  fs::create_directories(dir / "s");
  write_text(dir / "s" / ".uuvtrack-output", "A uuvtrack study folder (docs/studies.md).\n");
  fs::create_symlink("../victim.csv", dir / "s" / "runs.csv");
  CliResult r = run_cli(study_args(dir / "s"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("runs.csv: a symbolic link: refusing to follow"));
  EXPECT_FALSE(fs::exists(dir / "victim.csv"));
  // An existing victim is not appended to by --resume either.
  write_text(dir / "victim.csv", "precious\n");
  r = run_cli(study_args(dir / "s", {"--resume"}));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(read_text(dir / "victim.csv"), "precious\n");
  // Nor is the lock file's name followed.
  fs::remove(dir / "s" / "runs.csv");
  fs::remove(dir / "s" / ".uuvtrack-lock");
  fs::create_symlink("../victim.csv", dir / "s" / ".uuvtrack-lock");
  r = run_cli(study_args(dir / "s"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr(".uuvtrack-lock"));
  EXPECT_EQ(read_text(dir / "victim.csv"), "precious\n");
}

TEST(CliStudyHostile, FoldersOfAnotherKindAreRefused) {
  TempDir dir;
  // A run's folder given to study and merge.
  ASSERT_EQ(run_cli({"run", kCondition1.string(), "--out", (dir / "run").string(), "--set",
                     "simulation.horizon=0.3", "--no-plots"})
                .exit_code,
            0);
  const std::vector<std::string> run_files = files_in(dir / "run");
  CliResult r = run_cli(study_args(dir / "run"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is the output folder of another uuvtrack command"));
  make_study(dir / "s1", {"--shard", "1/2"});
  make_study(dir / "s2", {"--shard", "2/2"});
  r = run_cli({"merge", (dir / "s1").string(), (dir / "s2").string(), "--out",
               (dir / "run").string(), "--no-plots"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is the output folder of another uuvtrack command"));
  EXPECT_EQ(files_in(dir / "run"), run_files);
  // A study's folder given to run (which would replace it as a whole).
  r = run_cli({"run", kCondition1.string(), "--out", (dir / "s1").string(), "--set",
               "simulation.horizon=0.3", "--no-plots"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is a study's folder"));
  EXPECT_TRUE(fs::exists(dir / "s1" / "runs.csv"));
  // A shard as the merge output.
  const std::string shard_csv = read_text(dir / "s1" / "runs.csv");
  r = run_cli({"merge", (dir / "s1").string(), (dir / "s2").string(), "--out",
               (dir / "s1").string(), "--no-plots"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is one of the folders merged"));
  EXPECT_EQ(read_text(dir / "s1" / "runs.csv"), shard_csv);
  // A user's own files.
  fs::create_directories(dir / "mine");
  write_text(dir / "mine" / "runs.csv", "my data\n");
  r = run_cli(study_args(dir / "mine"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(read_text(dir / "mine" / "runs.csv"), "my data\n");
}

TEST(CliStudyHostile, LimitsAreCheckedBeforeAnyRunNamingFlagValueAndLimit) {
  TempDir dir;
  CliResult r = run_cli({"study", kStudy.string(), "--out", (dir / "a").string(), "--bootstrap",
                         "1000000000"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--bootstrap 1000000000: expected a number of resamples from 200 "
                               "to 1000000"));
  r = run_cli(study_args(dir / "a", {"--jobs", "10000"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--jobs 10000: expected a number of threads from 1 to 1024"));
  r = run_cli({"merge", (dir / "x").string(), "--out", (dir / "m").string(), "--jobs", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--jobs 0: expected a number of threads from 1 to 1024"));
  // A grid of a billion points, refused before its values are made.
  const fs::path big = dir.write(
      "big.yaml", "scenario: " + kCondition1.string() +
                      "\nruns: 1\nvary:\n  - {key: vehicle.m, linspace: [100, 200, 1e9]}\n");
  r = run_cli({"study", big.string(), "--out", (dir / "b").string(), "--no-plots"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("big.yaml:4: key 'vary[0].linspace[2]': value '1e9': expected at "
                               "most 1000000 values"));
  // Grid times runs times controllers, naming the memory.
  const fs::path many = dir.write(
      "many.yaml", "scenario: " + kCondition1.string() +
                       "\nruns: 1000\nvary:\n  - {key: vehicle.m, linspace: [100, 200, 1000]}\n");
  r = run_cli({"study", many.string(), "--out", (dir / "c").string(), "--no-plots"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("3000000 rows (1000000 runs = 1000 grid points x runs: 1000, x 3 "
                               "controllers): expected at most 1000000 rows"));
  EXPECT_THAT(r.err, HasSubstr("GB"));
  EXPECT_FALSE(fs::exists(dir / "c"));
}

TEST(CliStudyHostile, AThreadThatCannotStartIsAClearErrorNotAnAbort) {
  if (UUVTRACK_SANITIZED)  // AddressSanitizer maps terabytes of shadow memory at start
    GTEST_SKIP() << "ulimit -v stops a sanitized program before main";
  TempDir dir;
  // 400 MB of address space: a few dozen thread stacks, not 1000.
  const CliResult r = run_cli(
      {"study", kStudy.string(), "--out", (dir / "s").string(), "--runs", "400", "--set",
       "simulation.horizon=0.05", "--jobs", "1000", "--bootstrap", "200", "--no-plots"},
      "ulimit -v 400000; ");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--jobs 1000: cannot start thread "));
  EXPECT_THAT(r.err, Not(HasSubstr("terminate called")));
}

TEST(CliStudyHostile, TheInterruptMessageOfAStudySaysResume) {
  TempDir dir;
  // A study far too long to end by itself (minutes), interrupted once its first rows are
  // written (polled, not a fixed sleep: a fixed 1.5 s let a quiet machine finish a shorter
  // study first, and a loaded one might not have started).
  const std::string csv = shell_quoted((dir / "s" / "runs.csv").string());
  const std::string cmd =
      shell_quoted(cli_program()) + " study " + shell_quoted(kStudy.string()) + " --out " +
      shell_quoted((dir / "s").string()) + " --runs 20000 --set simulation.horizon=2 --no-plots 2>" +
      shell_quoted((dir / "err").string()) + " >/dev/null & pid=$!; for i in $(seq 1 1200); do " +
      "[ -f " + csv + " ] && [ $(wc -l < " + csv + ") -gt 2 ] && break; sleep 0.05; done; " +
      "kill -INT $pid; wait $pid; echo $? >" + shell_quoted((dir / "rc").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(read_text(dir / "rc"), "130\n");
  const std::string err = read_text(dir / "err");
  EXPECT_THAT(err, HasSubstr("keeps the rows written so far"));
  EXPECT_THAT(err, HasSubstr("--resume"));
  EXPECT_THAT(err, Not(HasSubstr("left as it was")));
  EXPECT_TRUE(fs::exists(dir / "s" / "runs.csv"));
}

}  // namespace
