// Inputs that never end (issue 8, class 4): a FIFO, /dev/zero, /dev/urandom or a huge file as
// the scenario or the vehicle file is refused at once, naming the path, with exit 2.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;

namespace {


/// Runs the CLI and returns its result and how long it took, s.
std::pair<CliResult, double> timed(const std::vector<std::string>& args) {
  const auto start = std::chrono::steady_clock::now();
  CliResult r = run_cli(args);
  return {r, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

/// How long the CLI takes to validate a good file: its start-up, slow under the sanitizers.
double baseline_seconds() {
  static const double seconds = timed({"validate", kVehicle.string()}).second;
  return seconds;
}

/// Exit 2 saying `says`, within 1 s more than a good file takes (the old code blocked on a
/// FIFO until the 60 s timeout, and read /dev/zero for gigabytes).
void expect_refused_fast(const std::vector<std::string>& args, const std::string& says) {
  const auto [r, seconds] = timed(args);
  EXPECT_EQ(r.exit_code, kBadInput) << args[0] << ": " << r.err;
  EXPECT_THAT(r.err, HasSubstr(says)) << args[0];
  EXPECT_LT(seconds, 1.0 + baseline_seconds()) << args[0] << " took " << seconds << " s";
}

TEST(CliInputFiles, AFifoIsRefusedWithinASecond) {
  TempDir tmp;
  const fs::path fifo = tmp / "scenario.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string says = fifo.string() + ": cannot read the scenario file: it is a FIFO";
  expect_refused_fast({"run", fifo, "--out", tmp / "out", "--no-plots"}, says);
  expect_refused_fast({"validate", fifo}, fifo.string() + ": cannot read the file: it is a FIFO");
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

TEST(CliInputFiles, AFifoAsTheVehicleIsRefusedWithinASecond) {
  TempDir tmp;
  const fs::path fifo = tmp / "vehicle.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const fs::path scenario = tmp.condition1_variant("s.yaml", kVehicle.string(), fifo.string());
  expect_refused_fast({"run", scenario, "--out", tmp / "out", "--no-plots"},
                      fifo.string() + ": cannot read the vehicle file: it is a FIFO");
  expect_refused_fast({"validate", scenario}, fifo.string() + ": cannot read the vehicle file");
}

TEST(CliInputFiles, DevicesAreRefusedWithinASecond) {
  TempDir tmp;
  for (const std::string device : {"/dev/zero", "/dev/urandom"}) {
    expect_refused_fast({"run", device, "--out", tmp / "out", "--no-plots"},
                        device + ": cannot read the scenario file: it is a character device");
    expect_refused_fast({"validate", device}, device + ": cannot read the file");
    const fs::path scenario = tmp.condition1_variant("s.yaml", kVehicle.string(), device);
    expect_refused_fast({"validate", scenario},
                        device + ": cannot read the vehicle file: it is a character device");
  }
}

TEST(CliInputFiles, AFileOverTheSizeLimitIsRefused) {
  TempDir tmp;
  // A valid scenario padded with a comment to just over 16 MiB.
  const std::string text = condition1_text() + "# " + std::string((16u << 20) + 1, 'x') + "\n";
  const fs::path big = tmp.write("big.yaml", text);
  expect_refused_fast({"validate", big}, big.string() + ": cannot read the file: it is larger than 16 MiB");
  // Just under the limit is read (and is a good scenario).
  const fs::path fine = tmp.write("fine.yaml", condition1_text() + "# " + std::string(1u << 20, 'x') + "\n");
  EXPECT_EQ(run_cli({"validate", fine}).exit_code, 0);
}

}  // namespace
