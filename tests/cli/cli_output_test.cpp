// What `uuvtrack run` and `uuvtrack paper` write (docs/output-format.md): the folder's files,
// the CSV columns and rows, metrics.json's shape, determinism, and a diverging run.
// Runs use condition1.yaml with `horizon: 5` (a fraction of a second each).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;
using json = nlohmann::json;
using Names = std::vector<std::string>;

namespace {

const Names kControllers{"fdo-ntsmc", "ntsmc", "bsmc"};
const Names kPose{"x", "y", "z", "theta", "psi"};
const Names kBody{"u", "v", "w", "q", "r"};
const Names kMetrics{"IAE",
                     "ITAE",
                     "ISE",
                     "RMS_error",
                     "max_abs_error_after_settling",
                     "control_effort",
                     "tau_total_variation",
                     "max_abs_tau",
                     "fraction_at_limit"};
constexpr double kHorizon = 5;
constexpr double kLogInterval = 0.001 * 10;  // control_period * log_decimation of condition1

/// The CSV columns of docs/output-format.md, in order.
Names documented_columns() {
  Names cols{"t"};
  auto add = [&](const Names& dofs, const std::string& prefix, const std::string& suffix) {
    for (const std::string& d : dofs) cols.push_back(prefix + d + suffix);
  };
  add(kPose, "", "");
  add(kPose, "", "_d");
  add(kBody, "", "");
  add(kBody, "", "_d");
  for (const char* prefix : {"e_", "we_", "tau_", "tau_cmd_", "delta_", "z1_", "s_"})
    add(kPose, prefix, "");
  return cols;
}

/// condition1 with a 5 s horizon (settling time 2 s), and optionally one more edit, written to
/// `name` in `tmp`.
fs::path short_condition1(const TempDir& tmp, const std::string& name, const std::string& from = "",
                          const std::string& to = "") {
  std::string text = replaced(condition1_text(), "horizon: 60", "horizon: 5");
  text = replaced(text, "settling_time: 10", "settling_time: 2");
  if (!from.empty()) text = replaced(text, from, to);
  return tmp.write(name, text);
}

CliResult run(const fs::path& scenario, const fs::path& out, const Names& extra = {}) {
  Names args{"run", scenario, "--out", out, "--no-plots"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args);
}

json read_json(const fs::path& path) { return json::parse(read_text(path)); }

/// `j` without the keys documented as volatile (anywhere in it).
json without_volatile(json j) {
  if (j.is_object()) {
    j.erase("created_utc");
    j.erase("wall_time_s");
    for (auto& [key, value] : j.items()) value = without_volatile(value);
  }
  return j;
}

Names keys(const json& object) {
  Names out;
  for (const auto& [key, value] : object.items()) out.push_back(key);
  std::sort(out.begin(), out.end());
  return out;
}

Names sorted(Names v) {
  std::sort(v.begin(), v.end());
  return v;
}

bool five_numbers(const json& j) {
  if (!j.is_array() || j.size() != 5) return false;
  for (const json& v : j)
    if (!v.is_number()) return false;
  return true;
}

double first_field(const std::string& row) { return std::stod(split(row).at(0)); }

TEST(CliOutput, RunTwiceGivesIdenticalFilesExceptVolatileKeys) {
  TempDir tmp;
  const fs::path scenario = short_condition1(tmp, "short.yaml");
  ASSERT_EQ(run(scenario, tmp / "a").exit_code, 0);
  ASSERT_EQ(run(scenario, tmp / "b").exit_code, 0);
  ASSERT_EQ(files_in(tmp / "a"), files_in(tmp / "b"));
  for (const std::string& name : files_in(tmp / "a")) {
    if (name == "metrics.json") continue;
    EXPECT_TRUE(read_text(tmp / "a" / name) == read_text(tmp / "b" / name)) << name << " differs";
  }
  const json a = without_volatile(read_json(tmp / "a/metrics.json"));
  const json b = without_volatile(read_json(tmp / "b/metrics.json"));
  EXPECT_EQ(a, b) << "metrics.json differs: " << json::diff(a, b).dump();
}

TEST(CliOutput, FolderHasTheDocumentedFilesCsvColumnsAndRows) {
  TempDir tmp;
  const CliResult r = run(short_condition1(tmp, "short.yaml"), tmp / "out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_in(tmp / "out"),
            sorted({".uuvtrack-output", "fdo-ntsmc.csv", "ntsmc.csv", "bsmc.csv", "metrics.json", "metrics.md", "scenario.yaml"}));
  const size_t rows = static_cast<size_t>(std::lround(kHorizon / kLogInterval)) + 1;  // 501
  for (const std::string& c : kControllers) {
    const fs::path csv = tmp / "out" / (c + ".csv");
    EXPECT_TRUE(read_text(csv).starts_with("# ")) << c << ": the comment lines come first";
    const Names lines = csv_lines(csv);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(split(lines[0]), documented_columns()) << c;
    EXPECT_EQ(split(lines[0]).size(), 56u);  // t + 11 groups of 5
    ASSERT_EQ(lines.size() - 1, rows) << c;
    for (size_t i = 1; i < lines.size(); ++i)
      ASSERT_EQ(split(lines[i]).size(), 56u) << c << " row " << i;
    EXPECT_EQ(first_field(lines[1]), 0.0);
    EXPECT_NEAR(first_field(lines.back()), kHorizon, 1e-9);
  }
}

TEST(CliOutput, MetricsJsonHasEveryDocumentedMetric) {
  TempDir tmp;
  ASSERT_EQ(run(short_condition1(tmp, "short.yaml"), tmp / "out").exit_code, 0);
  json m = read_json(tmp / "out/metrics.json");
  EXPECT_TRUE(m["uuvtrack_version"].is_string() &&
              !m["uuvtrack_version"].get<std::string>().empty());
  EXPECT_EQ(m["scenario"]["name"], "condition1");
  EXPECT_EQ(m["scenario"]["horizon_s"], kHorizon);
  EXPECT_EQ(m["dofs"], json(kPose));
  EXPECT_EQ(keys(m["controllers"]), sorted(kControllers));
  for (const std::string& c : kControllers) {
    json& r = m["controllers"][c];
    EXPECT_EQ(r["status"], "ok") << c;
    EXPECT_TRUE(r["diverged_at_s"].is_null()) << c;
    EXPECT_TRUE(r["divergence_cause"].is_null()) << c;
    EXPECT_EQ(r["csv"], c + ".csv");
    for (const std::string& metric : kMetrics)
      EXPECT_TRUE(five_numbers(r[metric])) << c << " " << metric << ": " << r[metric];
    if (c == "fdo-ntsmc") {
      EXPECT_TRUE(five_numbers(r["fdo_rms_error"])) << r["fdo_rms_error"];
    } else {
      EXPECT_TRUE(r["fdo_rms_error"].is_null()) << c;
    }
    EXPECT_TRUE(r["wall_time_s"].is_number()) << c;
  }
}

TEST(CliOutput, MaxErrorAfterSettlingIsNullWhenTheRunEndsBeforeTheSettlingTime) {
  TempDir tmp;
  const fs::path scenario =
      short_condition1(tmp, "late.yaml", "settling_time: 2", "settling_time: 10");
  ASSERT_EQ(run(scenario, tmp / "out").exit_code, 0);
  json m = read_json(tmp / "out/metrics.json");
  for (const std::string& c : kControllers)
    EXPECT_TRUE(m["controllers"][c]["max_abs_error_after_settling"].is_null()) << c;
}

TEST(CliOutput, ControllerOptionRunsOnlyThatOne) {
  TempDir tmp;
  ASSERT_EQ(run(short_condition1(tmp, "short.yaml"), tmp / "out", {"--controller", "ntsmc"}).exit_code, 0);
  EXPECT_EQ(files_in(tmp / "out"), sorted({".uuvtrack-output", "metrics.json", "metrics.md", "ntsmc.csv", "scenario.yaml"}));
  EXPECT_EQ(keys(read_json(tmp / "out/metrics.json")["controllers"]), Names{"ntsmc"});
}

// A constant 10 rad/s^2 pitch disturbance: the FDO estimates and cancels it; NTSMC and BSMC
// alone are pushed to |theta| = 89 deg within about a second.
TEST(CliOutput, DivergedRunExitsThreeAndIsStillWritten) {
  TempDir tmp;
  const fs::path scenario =
      short_condition1(tmp, "pitch-step.yaml", "- cos: {a: 0.2, w: 0.2*pi, phi: -pi/2}", "- 10");
  const CliResult r = run(scenario, tmp / "out");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("controller 'ntsmc' diverged at t = "));
  json m = read_json(tmp / "out/metrics.json");
  EXPECT_EQ(keys(m["controllers"]), sorted(kControllers)) << "every controller still ran";
  EXPECT_EQ(m["controllers"]["fdo-ntsmc"]["status"], "ok");
  EXPECT_EQ(csv_lines(tmp / "out/fdo-ntsmc.csv").size() - 1, 501u);
  for (const std::string& c : Names{"ntsmc", "bsmc"}) {
    json& d = m["controllers"][c];
    ASSERT_EQ(d["status"], "diverged") << c;
    ASSERT_TRUE(d["diverged_at_s"].is_number()) << c;
    const double at = d["diverged_at_s"];
    EXPECT_GT(at, 0.0);
    EXPECT_LT(at, kHorizon);
    EXPECT_TRUE(d["divergence_cause"].is_string() &&
                !d["divergence_cause"].get<std::string>().empty())
        << c;
    EXPECT_TRUE(five_numbers(d["IAE"])) << c;
    const Names lines = csv_lines(tmp / "out" / (c + ".csv"));
    ASSERT_GE(lines.size(), 2u) << c;
    const double last_t = first_field(lines.back());
    EXPECT_LE(last_t, at + 1e-9) << c << ": rows up to the divergence";
    EXPECT_GT(last_t, at - kLogInterval - 1e-9) << c << ": rows up to the divergence";
  }
}

TEST(CliOutput, PaperWritesTablesOneToThree) {
  TempDir tmp;
  const CliResult r = run_cli({"paper", "--out", tmp / "paper", "--no-plots"});
  // 3 would mean a run diverged (today condition 2's NTSMC does); the tables are written anyway.
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.exit_code << ": " << r.err;
  EXPECT_EQ(files_in(tmp / "paper"), sorted({".uuvtrack-output", "condition1", "condition2", "condition3", "tables.csv", "tables.md"}));
  const Names lines = csv_lines(tmp / "paper/tables.csv");
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "table,condition,metric,dof,controller,ours,paper,status");
  EXPECT_EQ(lines.size() - 1, 90u);
  for (size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(split(lines[i]).size(), 8u) << lines[i];
  const std::string md = read_text(tmp / "paper/tables.md");
  for (const char* table : {"Table 1", "Table 2", "Table 3"}) EXPECT_THAT(md, HasSubstr(table));
}

}  // namespace
