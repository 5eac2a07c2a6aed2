// Helpers for the tests that run the uuvtrack CLI as a program (cli_*_test.cpp):
// a temporary folder, variants of the paper's condition 1 with one textual edit, and
// running the CLI with a timeout and its exit code, stdout and stderr captured.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cli_test {

namespace fs = std::filesystem;

inline const fs::path kSourceDir = UUVTRACK_SOURCE_DIR;
inline const fs::path kCondition1 = kSourceDir / "scenarios/paper/condition1.yaml";
inline const fs::path kVehicle = kSourceDir / "vehicles/paper-auv.yaml";
inline const fs::path kStudy = kSourceDir / "studies/paper-robustness.yaml";
/// The exit status of an input error (bad file, key or value).
inline constexpr int kBadInput = 2;

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// `text` with the first occurrence of `from` replaced by `to`; a test failure if absent
/// (so that a stale edit cannot silently leave a good file).
inline std::string replaced(const std::string& text, const std::string& from,
                            const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "the edit's text '" << from << "' is not in the file";
    return text;
  }
  return text.substr(0, at) + to + text.substr(at + from.size());
}

/// condition1.yaml's text, with its vehicle path made absolute so a copy works anywhere.
inline std::string condition1_text() {
  return replaced(read_text(kCondition1), "vehicle: ../../vehicles/paper-auv.yaml",
                  "vehicle: " + kVehicle.string());
}

/// A fresh temporary folder, removed with everything in it when the object goes.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "uuvtrack-cli-test-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

  /// Writes `text` to `name` in this folder and returns its path.
  fs::path write(const std::string& name, const std::string& text) const {
    write_text(path_ / name, text);
    return path_ / name;
  }

  /// condition1.yaml with `from` replaced by `to` (first occurrence), written to `name`.
  fs::path condition1_variant(const std::string& name, const std::string& from,
                              const std::string& to) const {
    return write(name, replaced(condition1_text(), from, to));
  }

 private:
  fs::path path_;
};

struct CliResult {
  int exit_code = -1;  // 124: killed by the timeout; -1: did not exit normally
  std::string out, err;
};

inline std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The CLI under test: this build's, or $UUVTRACK_TEST_CLI (to run the tests against another
/// build, e.g. to see a new test fail on the code before a fix).
inline std::string cli_program() {
  const char* other = std::getenv("UUVTRACK_TEST_CLI");
  return other && *other ? other : UUVTRACK_CLI;
}

/// Runs `uuvtrack ARGS...` under `timeout 60`, stdout and stderr captured; `prefix` is shell
/// text put before the command (e.g. "ulimit -f 100;").
inline CliResult run_cli(const std::vector<std::string>& args, const std::string& prefix = "") {
  TempDir capture;
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  std::string cmd = prefix;
  cmd += "timeout 60 ";
  cmd += shell_quoted(cli_program());
  for (const std::string& a : args) {
    cmd += ' ';
    cmd += shell_quoted(a);
  }
  cmd += " >";
  cmd += shell_quoted((capture / "stdout").string());
  cmd += " 2>";
  cmd += shell_quoted((capture / "stderr").string());
  cmd += " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.out = read_text(capture / "stdout");
  r.err = read_text(capture / "stderr");
  return r;
}

/// The names of the files in `dir` (none if it does not exist).
inline std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// The non-comment lines of a CSV file (header first).
inline std::vector<std::string> csv_lines(const fs::path& path) {
  std::vector<std::string> lines;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);)
    if (!line.starts_with("#")) lines.push_back(line);
  return lines;
}

inline std::vector<std::string> split(const std::string& line, char sep = ',') {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

}  // namespace cli_test
