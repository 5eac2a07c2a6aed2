// The installed package works for a C++ user: this build is installed into a temporary prefix
// (`cmake --install --component library`), tests/install_consumer is configured against it with
// find_package(uuvtrack MAJOR.MINOR) of this library's version (an older minor version must be
// refused: the version file's SameMinorVersion), built, and run. Its IAE must be finite, positive and the very number the
// library computes in this process (same code, so to rounding). Nothing is written into the
// source tree: prefix, consumer build and logs live in a temporary folder, removed on success.
// Takes about half a minute (one configure and one small build).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "uuvtrack/core/version.h"
#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/simulation/simulation.h"

namespace {

namespace fs = std::filesystem;

// Appended piecewise: GCC 12 warns (-Wrestrict, falsely) on "\"" + std::string.
std::string quoted(const fs::path& p) {
  std::string q(1, '"');
  q += p.string();
  q += '"';
  return q;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command with stdout and stderr into `log`; returns its exit status.
int run(const std::string& command, const fs::path& log) {
  const std::string line = command + " >" + quoted(log) + " 2>&1";
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class InstallTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("uuvtrack-install-test-" + std::to_string(static_cast<long>(::getpid())));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (HasFailure()) {
      std::fprintf(stderr, "install_test: kept %s for inspection\n", dir_.string().c_str());
    } else {
      fs::remove_all(dir_);
    }
  }
  fs::path dir_;
};

TEST_F(InstallTest, FindPackageConsumerBuildsAndRunsThePaperCondition) {
  if (UUVTRACK_SANITIZED) {
    GTEST_SKIP() << "a sanitizer build's library only links into sanitizer-built programs";
  }
  const fs::path cmake = UUVTRACK_CMAKE_COMMAND;
  const fs::path prefix = dir_ / "prefix";
  const fs::path consumer_build = dir_ / "consumer-build";
  const fs::path source_root = UUVTRACK_SOURCE_DIR;

  // 1. Install the library component of this build.
  const fs::path install_log = dir_ / "install.log";
  ASSERT_EQ(run(quoted(cmake) + " --install " + quoted(UUVTRACK_BINARY_DIR) + " --config " +
                    UUVTRACK_BUILD_CONFIG + " --component library --prefix " + quoted(prefix),
                install_log),
            0)
      << read_text(install_log);
  const fs::path package_dir = prefix / UUVTRACK_INSTALL_LIBDIR / "cmake" / "uuvtrack";
  for (const fs::path& p :
       {prefix / "include" / "uuvtrack" / "simulation" / "simulation.h",
        prefix / "include" / "uuvtrack" / "paper" / "builtin.h",
        package_dir / "uuvtrackConfig.cmake", package_dir / "uuvtrackConfigVersion.cmake",
        package_dir / "uuvtrackTargets.cmake"}) {
    EXPECT_TRUE(fs::exists(p)) << "not installed: " << p;
  }
  // Only the public headers, each in its block's folder, and every header they include is
  // installed too: no implementation header (src/<block>/) is installed or needed.
  const fs::path installed = prefix / "include";
  int headers = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(installed)) {
    if (!e.is_regular_file()) continue;
    ++headers;
    const fs::path relative = fs::relative(e.path(), installed);
    EXPECT_TRUE(std::distance(relative.begin(), relative.end()) >= 3 &&
                *relative.begin() == "uuvtrack")
        << "not in a block folder (uuvtrack/<block>/...): " << relative;
    EXPECT_TRUE(fs::exists(source_root / "include" / relative))
        << "installed but not a public header: " << relative;
    std::istringstream text(read_text(e.path()));
    for (std::string line; std::getline(text, line);) {
      const std::string directive = "#include \"";
      if (line.rfind(directive, 0) != 0) continue;
      const std::string included = line.substr(directive.size(), line.find('"', directive.size()) -
                                                                     directive.size());
      EXPECT_TRUE(fs::exists(installed / included))
          << relative << " includes \"" << included << "\", which is not installed";
    }
  }
  EXPECT_GT(headers, 40);

  // 2. Configure the consumer against the prefix only, asking for this version's major.minor
  // (e.g. 0.3); a request for the minor version before it (0.2) must fail.
  const std::string full(uuvtrack::version());
  const size_t minor_end = full.find('.', full.find('.') + 1);
  ASSERT_NE(minor_end, std::string::npos) << "version " << full;
  const std::string wanted = full.substr(0, minor_end);
  const int minor = std::stoi(full.substr(full.find('.') + 1));
  const auto configure = [&](const std::string& version, const fs::path& build,
                             const fs::path& log) {
    return run(quoted(cmake) + " -S " + quoted(source_root / "tests" / "install_consumer") +
                   " -B " + quoted(build) + " -G " + quoted(UUVTRACK_CMAKE_GENERATOR) +
                   " -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=" +
                   quoted(UUVTRACK_CXX_COMPILER) + " -DCMAKE_PREFIX_PATH=" + quoted(prefix) +
                   " -DUUVTRACK_WANTED_VERSION=" + version,
               log);
  };
  const fs::path configure_log = dir_ / "configure.log";
  ASSERT_EQ(configure(wanted, consumer_build, configure_log), 0) << read_text(configure_log);
  if (minor > 0) {
    const std::string older = full.substr(0, full.find('.') + 1) + std::to_string(minor - 1);
    const fs::path older_log = dir_ / "configure-older.log";
    EXPECT_NE(configure(older, dir_ / "consumer-older", older_log), 0)
        << "find_package(uuvtrack " << older << ") accepted version " << full << ":\n"
        << read_text(older_log);
  }
  const fs::path build_log = dir_ / "build.log";
  ASSERT_EQ(run(quoted(cmake) + " --build " + quoted(consumer_build) + " --config Release -j 2",
                build_log),
            0)
      << read_text(build_log);

  // 3. Run it and read its summed IAE.
  fs::path program = consumer_build / "uuvtrack_consumer";
  if (!fs::exists(program)) program = consumer_build / "Release" / "uuvtrack_consumer";
  const fs::path run_log = dir_ / "run.log";
  ASSERT_EQ(run(quoted(program), run_log), 0) << read_text(run_log);
  const std::string output = read_text(run_log);
  std::istringstream lines(output);
  std::string line;
  double iae = NAN;
  while (std::getline(lines, line)) {
    if (line.rfind("IAE ", 0) == 0) iae = std::stod(line.substr(4));
  }
  ASSERT_TRUE(std::isfinite(iae)) << output;
  EXPECT_GT(iae, 0.0) << output;

  // The same run in this process, by the library this test links: the installed copy must be it.
  const uuvtrack::Scenario scenario = uuvtrack::builtin_paper_scenario(1);
  const double expected =
      uuvtrack::simulate(scenario, scenario.controllers.front()).metrics.IAE.sum();
  EXPECT_NEAR(iae, expected, 1e-12 * expected) << output;
}

}  // namespace
