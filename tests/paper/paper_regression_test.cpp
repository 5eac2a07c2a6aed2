// The paper's three conditions give the numbers that version 0.1 gave, to 1e-9 relative (or
// 1e-13 absolute, for a metric at the resolution of the pose it is taken from).
// tests/data/paper_regression.json was written by version 0.1 (commit de067ee) with
// UUVTRACK_WRITE_REGRESSION=tests/data/paper_regression.json build/paper_regression_test;
// it holds every metric of every run, the status and divergence time, and the final state.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {
namespace {

using nlohmann::json;

/// The numbers of one run, in the paper's pose order x, y, z, theta, psi.
json run_numbers(const RunResult& r) {
  const auto list = [&](const auto& v) {
    json out = json::array();
    for (int i : r.dofs) out.push_back(v[i]);
    return out;
  };
  const Metrics& m = r.metrics;
  json j;
  j["status"] = r.status == RunStatus::Ok ? "ok" : "diverged";
  j["diverged_at_s"] = r.diverged_at_s;
  j["duration_s"] = m.duration_s;
  j["IAE"] = list(m.IAE);
  j["ITAE"] = list(m.ITAE);
  j["ISE"] = list(m.ISE);
  j["RMS_error"] = list(m.RMS_error);
  j["max_abs_error_after_settling"] = list(m.max_abs_error_after_settling);
  j["control_effort"] = list(m.control_effort);
  j["tau_total_variation"] = list(m.tau_total_variation);
  j["max_abs_tau"] = list(m.max_abs_tau);
  j["fraction_at_limit"] = list(m.fraction_at_limit);
  if (m.fdo_rms_error) j["fdo_rms_error"] = list(*m.fdo_rms_error);
  j["final_eta"] = list(r.log.back().eta);
  j["final_nu"] = list(r.log.back().nu);
  j["log_rows"] = r.log.size();
  return j;
}

json all_runs() {
  json out;
  for (int condition = 1; condition <= 3; ++condition) {
    const Scenario s = builtin_paper_scenario(condition);
    for (const ControllerConfig& c : s.controllers)
      out["condition" + std::to_string(condition)][c.name] = run_numbers(simulate(s, c));
  }
  return out;
}

/// The absolute floor of the comparison: the last bits of the state. A metric below it is a
/// difference of poses of tens of metres, whose last bit is about 4e-15 m (condition 1's
/// error after settling is 1e-7 m: 1e-9 of it is 1e-16 m, below what a double of the pose
/// holds), and moves with the rounding of any operation (0.2's disturbance is evaluated as
/// cos(w t) cos(phi) - sin(w t) sin(phi), 0.1's as cos(w t + phi)).
constexpr double kResolution = 1e-13;

void expect_close(const json& expected, const json& actual, const std::string& where) {
  if (expected.is_number()) {
    ASSERT_TRUE(actual.is_number()) << where;
    const double e = expected.get<double>(), a = actual.get<double>();
    EXPECT_LE(std::abs(a - e), 1e-9 * std::abs(e) + kResolution)
        << where << ": " << a << " vs " << e;
  } else if (expected.is_array()) {
    ASSERT_TRUE(actual.is_array()) << where;
    ASSERT_EQ(expected.size(), actual.size()) << where;
    for (size_t i = 0; i < expected.size(); ++i)
      expect_close(expected[i], actual[i], where + "[" + std::to_string(i) + "]");
  } else if (expected.is_object()) {
    ASSERT_TRUE(actual.is_object()) << where;
    EXPECT_EQ(expected.size(), actual.size()) << where;
    for (const auto& [key, value] : expected.items()) {
      ASSERT_TRUE(actual.contains(key)) << where << "." << key;
      expect_close(value, actual.at(key), where + "." + key);
    }
  } else {
    EXPECT_EQ(expected, actual) << where;
  }
}

TEST(PaperRegression, EveryRunGivesVersion01sNumbers) {
  const json actual = all_runs();
  if (const char* path = std::getenv("UUVTRACK_WRITE_REGRESSION")) {
    std::ofstream(path) << actual.dump(1) << "\n";
    GTEST_SKIP() << "wrote " << path;
  }
  std::ifstream file(UUVTRACK_SOURCE_DIR "/tests/data/paper_regression.json");
  ASSERT_TRUE(file) << "tests/data/paper_regression.json missing";
  const json expected = json::parse(file);
  ASSERT_EQ(expected.size(), 3u);
  expect_close(expected, actual, "runs");
}

}  // namespace
}  // namespace uuvtrack
