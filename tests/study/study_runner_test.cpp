// Running studies: rows as a direct simulation gives them, determinism across jobs, shards
// plus merge and resume after a torn write; the summary from the rows.

#include "uuvtrack/study/study_runner.h"
#include "simulation/plant_lanes.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <fmt/format.h>
#include "support/cli_helpers.h"

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/simulation/simulation.h"
#include "uuvtrack/study/study_output.h"

namespace uuvtrack {
namespace {

namespace fs = std::filesystem;
using cli_test::read_text;
using cli_test::TempDir;

const fs::path kStudiesFolder = fs::path(UUVTRACK_SOURCE_DIR) / "studies";

/// 2 grid points x 6 draws, 3 controllers, 0.4 s runs.
Study small_study(std::uint64_t seed = 1) {
  StudyOverrides o;
  o.assignments = {"simulation.horizon=0.4"};
  o.has_seed = true;
  o.seed = seed;
  return load_study_text(
      "scenario: ../scenarios/paper/condition1.yaml\n"
      "runs: 6\n"
      "vary:\n"
      "  - {key: \"disturbance.delta[0].cos.phi\", uniform: [-pi, pi]}\n"
      "  - {key: vehicle.m, uniform: [0.8, 1.2], relative: true}\n"
      "  - {key: controllers.fdo-ntsmc.fdo.L, values: [20, 30]}\n",
      "small.yaml", kStudiesFolder, o);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

double field_number(const std::string& s) {
  double x = std::nan("");
  std::from_chars(s.data(), s.data() + s.size(), x);
  return x;
}

TEST(StudyRunner, RowsAreTheDirectSimulationsAndSorted) {
  const Study study = small_study();
  TempDir dir;
  const StudyOutcome o = run_study(study, dir.path(), {});
  EXPECT_EQ(o.indices_run, 12);
  EXPECT_EQ(o.rows_written, 36);
  EXPECT_EQ(o.rows_total, 36);
  for (const char* f :
       {"runs.csv", "study.json", "study.yaml", "summary.json", "summary.md", "summary-detail.md",
        "timing.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const RunsTable table = parse_runs_csv(read_text(dir / "runs.csv"), "runs.csv");
  ASSERT_EQ(table.rows.size(), 36u);
  EXPECT_EQ(table.columns[2], "disturbance.delta[0].cos.phi");
  // Sorted by index, then controller name.
  for (size_t i = 1; i < table.rows.size(); ++i) {
    const auto& a = table.rows[i - 1];
    const auto& b = table.rows[i];
    EXPECT_TRUE(a.index < b.index || (a.index == b.index && a.controller < b.controller));
  }
  // Run 7, fdo-ntsmc, simulated directly: the same values and metrics, exactly.
  const StudyRun run = study_run(study, 7);
  const Scenario s = study_run_scenario(study, run);
  const RunResult r = simulate(s, *s.find_controller("fdo-ntsmc"));
  const auto row = std::find_if(table.rows.begin(), table.rows.end(), [](const auto& x) {
    return x.index == 7 && x.controller == "fdo-ntsmc";
  });
  ASSERT_NE(row, table.rows.end());
  EXPECT_EQ(row->fields[1], "1");  // grid point 7 / 6
  EXPECT_EQ(field_number(row->fields[2]), run.values[0]);
  EXPECT_EQ(field_number(row->fields[3]), run.values[1]);
  EXPECT_EQ(field_number(row->fields[4]), 30.0);
  const std::vector<MetricValue> metrics = metric_table(r);
  ASSERT_EQ(table.columns.size(), 8 + metrics.size());
  for (size_t k = 0; k < metrics.size(); ++k) {
    const std::string& text = row->fields[8 + k];
    if (std::isnan(metrics[k].value))
      EXPECT_TRUE(text.empty()) << table.columns[8 + k];
    else
      EXPECT_EQ(field_number(text), metrics[k].value) << table.columns[8 + k];
  }
}

TEST(StudyRunner, SameRowsWhateverTheJobs) {
  const Study study = small_study();
  TempDir one, two;
  StudyOptions o;
  run_study(study, one.path(), o);
  o.jobs = 2;
  run_study(study, two.path(), o);
  EXPECT_EQ(read_text(one / "runs.csv"), read_text(two / "runs.csv"));
  EXPECT_EQ(read_text(one / "summary.json"), read_text(two / "summary.json"));
  EXPECT_EQ(read_text(one / "summary.md"), read_text(two / "summary.md"));
  EXPECT_EQ(read_text(one / "summary-detail.md"), read_text(two / "summary-detail.md"));
  // Another seed draws other values.
  TempDir other;
  run_study(small_study(2), other.path(), {});
  EXPECT_NE(read_text(one / "runs.csv"), read_text(other / "runs.csv"));
}

TEST(StudyRunner, WorkersTakeEnoughIndicesForLanesButLeaveNoneIdle) {
  EXPECT_EQ(indices_per_take(10000, 2), static_cast<size_t>(kRunLanes));
  EXPECT_EQ(indices_per_take(8, 2), 4u);
  EXPECT_EQ(indices_per_take(10, 8), 1u);  // 4 at a time would keep only 3 of 8 workers busy
  EXPECT_EQ(indices_per_take(12, 4), 3u);
  EXPECT_EQ(indices_per_take(1, 2), 1u);
  EXPECT_EQ(indices_per_take(0, 1), 1u);
  EXPECT_EQ(indices_per_take(100, 0), static_cast<size_t>(kRunLanes));  // jobs < 1 counts as 1
}

/// A controller that is one object shared by every run it is made for (as a Python controller
/// given to a study is): it fails when a compute() follows a compute() without applied(), as
/// runs interleaved step by step would make it do.
class OneObjectController final : public Controller {
 public:
  struct State {
    bool computed = false;
    int resets = 0;
  };
  explicit OneObjectController(std::shared_ptr<State> state) : state_(std::move(state)) {}
  void reset() override {
    state_->computed = false;
    ++state_->resets;
  }
  Vec6 compute(const TrackingError& e) override {
    if (state_->computed) throw std::logic_error("compute() twice without applied()");
    state_->computed = true;
    return -10.0 * e.force_for(e.eta_e + e.omega_e);
  }
  void applied(const TrackingError&, const Vec6&, double) override { state_->computed = false; }

 private:
  std::shared_ptr<State> state_;
};

TEST(StudyRunner, AGivenControllersRunsGoOneAfterAnotherNotInLanes) {
  Study study = small_study();
  study.controllers = {"fdo-ntsmc", "mine"};
  auto state = std::make_shared<OneObjectController::State>();
  StudyOptions o;
  o.extra_controllers.push_back(
      {"mine", [state](const ControllerConfig&) -> std::unique_ptr<Controller> {
         return std::make_unique<OneObjectController>(state);
       }});
  TempDir dir;
  const StudyOutcome outcome = run_study(study, dir.path(), o);
  EXPECT_EQ(outcome.rows_written, 2 * outcome.indices_run);
  EXPECT_GE(state->resets, outcome.indices_run);  // reset at each run's start
}

TEST(StudyRunner, ShardsMergeToTheFullStudy) {
  const Study study = small_study();
  TempDir full, a, b, c, merged;
  run_study(study, full.path(), {});
  StudyOptions o;
  o.shards = 3;
  for (auto [k, dir] : {std::pair{1L, &a}, std::pair{2L, &b}, std::pair{3L, &c}}) {
    o.shard = k;
    run_study(study, dir->path(), o);
    const RunsTable t = parse_runs_csv(read_text(*dir / "runs.csv"), "runs.csv");
    EXPECT_EQ(t.rows.size(), 12u);
    for (const auto& row : t.rows) EXPECT_EQ(row.index % 3, k - 1);
  }
  EXPECT_EQ(merge_study_dirs({a.path(), c.path(), b.path(), a.path()}, merged.path()), 36);
  EXPECT_EQ(read_text(merged / "runs.csv"), read_text(full / "runs.csv"));
  EXPECT_EQ(read_text(merged / "summary.json"), read_text(full / "summary.json"));
  const nlohmann::json partial = nlohmann::json::parse(read_text(a / "summary.json"));
  EXPECT_FALSE(partial["complete"].get<bool>());

  // A row that differs between shards is refused; so is another study.
  std::string text = read_text(c / "runs.csv");
  TempDir edited;
  fs::copy(c.path(), edited.path(), fs::copy_options::overwrite_existing);
  const size_t at = text.find(",ok,") + 4;
  text.insert(at, "9");
  cli_test::write_text(edited / "runs.csv", text);
  TempDir out2;
  EXPECT_THROW(merge_study_dirs({c.path(), edited.path()}, out2.path()), InputError);
  TempDir other;
  run_study(small_study(5), other.path(), o);
  EXPECT_THROW(merge_study_dirs({a.path(), other.path()}, out2.path()), InputError);
}

TEST(StudyRunner, ResumeAfterATornWriteGivesTheFullStudy) {
  const Study study = small_study();
  TempDir full, cut;
  run_study(study, full.path(), {});
  run_study(study, cut.path(), {});
  // Keep the header and 10 rows, and half of the 11th, as a kill mid-write leaves it.
  const std::vector<std::string> lines = lines_of(read_text(full / "runs.csv"));
  std::string text;
  for (size_t i = 0; i <= 10; ++i) text += lines[i] + "\n";
  text += lines[11].substr(0, lines[11].size() / 2);
  cli_test::write_text(cut / "runs.csv", text);
  // A study killed mid-write has written no summary yet (a complete one is replaced whole).
  for (const char* name : {"summary.json", "summary.md", "summary-detail.md", "timing.json"})
    fs::remove(cut / name);
  EXPECT_THROW(run_study(study, cut.path(), {}), InputError);  // not without --resume
  StudyOptions o;
  o.resume = true;
  o.jobs = 2;
  const StudyOutcome r = run_study(study, cut.path(), o);
  EXPECT_EQ(r.rows_skipped, 10);
  EXPECT_EQ(r.rows_written, 26);
  EXPECT_EQ(read_text(cut / "runs.csv"), read_text(full / "runs.csv"));
  EXPECT_EQ(read_text(cut / "summary.json"), read_text(full / "summary.json"));
  // Resuming a finished study does nothing more, also when the study file is named by another
  // path (another folder, another machine); resuming with another seed is refused.
  EXPECT_EQ(run_study(study, cut.path(), o).rows_written, 0);
  Study renamed = study;
  renamed.file = "elsewhere/small.yaml";
  renamed.scenario_file = "/elsewhere/condition1.yaml";
  EXPECT_EQ(run_study(renamed, cut.path(), o).rows_written, 0);
  EXPECT_EQ(read_text(cut / "runs.csv"), read_text(full / "runs.csv"));
  EXPECT_THROW(run_study(small_study(3), cut.path(), o), InputError);
}

TEST(StudyRunner, SummaryIsTheRowsStatistics) {
  const Study study = small_study();
  TempDir dir;
  run_study(study, dir.path(), {});
  const RunsTable t = parse_runs_csv(read_text(dir / "runs.csv"), "runs.csv");
  const size_t col = static_cast<size_t>(
      std::find(t.columns.begin(), t.columns.end(), "ITAE_theta") - t.columns.begin());
  std::vector<double> fdo, bsmc;  // grid point 1
  for (const auto& row : t.rows) {
    if (row.fields[1] != "1") continue;
    if (row.controller == "fdo-ntsmc") fdo.push_back(field_number(row.fields[col]));
    if (row.controller == "bsmc") bsmc.push_back(field_number(row.fields[col]));
  }
  ASSERT_EQ(fdo.size(), 6u);
  double sum = 0, wins = 0;
  for (size_t i = 0; i < 6; ++i) {
    sum += fdo[i];
    wins += fdo[i] < bsmc[i] ? 1 : (fdo[i] == bsmc[i] ? 0.5 : 0);
  }
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(j["rows"], 36);
  EXPECT_TRUE(j["complete"].get<bool>());
  const auto& g = j["grid_points"][1];
  EXPECT_EQ(g["grid_values"]["controllers.fdo-ntsmc.fdo.L"], 30.0);
  const auto& m = g["controllers"]["fdo-ntsmc"]["metrics"]["ITAE"]["theta"];
  EXPECT_EQ(m["n"], 6);
  EXPECT_NEAR(m["mean"].get<double>(), sum / 6, 1e-12 * std::abs(sum));
  EXPECT_EQ(g["controllers"]["fdo-ntsmc"]["divergence_rate"], 0.0);
  EXPECT_TRUE(g["controllers"]["fdo-ntsmc"]["metrics"].contains("fdo_rms_error"));
  EXPECT_FALSE(g["controllers"]["bsmc"]["metrics"].contains("fdo_rms_error"));
  bool found = false;
  for (const auto& c : g["comparisons"])
    if (c["a"] == "fdo-ntsmc" && c["b"] == "bsmc" && c["metric"] == "ITAE" && c["dof"] == "theta") {
      found = true;
      EXPECT_EQ(c["finished_runs"]["n"], 6);
      EXPECT_DOUBLE_EQ(c["finished_runs"]["win_rate_a"].get<double>(), wins / 6);
      EXPECT_DOUBLE_EQ(c["all_runs"]["win_rate_a"].get<double>(), wins / 6);  // none diverged
    }
  EXPECT_TRUE(found);
  const std::string md = read_text(dir / "summary.md");
  EXPECT_NE(md.find("fdo-ntsmc vs bsmc"), std::string::npos);
  EXPECT_NE(md.find("## Grid point 1: controllers.fdo-ntsmc.fdo.L = 30"), std::string::npos);
  // summary.md holds the headline; the per-DOF tables are in summary-detail.md.
  EXPECT_EQ(md.find("| metric | DOF | n | mean |"), std::string::npos);
  EXPECT_NE(md.find("summary-detail.md"), std::string::npos);
  const std::string detail = read_text(dir / "summary-detail.md");
  EXPECT_NE(detail.find("## Grid point 1: controllers.fdo-ntsmc.fdo.L = 30"), std::string::npos);
  EXPECT_NE(detail.find("### fdo-ntsmc vs bsmc (paired"), std::string::npos);
  EXPECT_NE(detail.find("| ITAE | theta | 6 |"), std::string::npos);
}

TEST(StudyRunner, KeepsTheLogsOfTheBestAndWorstRuns) {
  const Study study = small_study();
  TempDir dir;
  StudyOptions o;
  o.keep_logs = 1;
  run_study(study, dir.path(), o);
  const std::vector<std::string> kept = lines_of(read_text(dir / "logs/ntsmc/kept.csv"));
  ASSERT_EQ(kept.size(), 4u);  // comment, header, best-1, worst-1
  EXPECT_EQ(kept[1], "rank,index,status,score");
  const std::vector<std::string> best = cli_test::split(kept[2]);
  const std::vector<std::string> worst = cli_test::split(kept[3]);
  EXPECT_EQ(best[0], "best-1");
  EXPECT_EQ(worst[0], "worst-1");
  // The scores bound every run's ITAE sum.
  const RunsTable t = parse_runs_csv(read_text(dir / "runs.csv"), "runs.csv");
  for (const auto& row : t.rows) {
    if (row.controller != "ntsmc") continue;
    double sum = 0;
    for (size_t c = 0; c < t.columns.size(); ++c)
      if (t.columns[c].starts_with("ITAE_")) sum += field_number(row.fields[c]);
    EXPECT_GE(sum, field_number(best[3]));
    EXPECT_LE(sum, field_number(worst[3]));
  }
  // The kept log is the run's own time series.
  const long index = std::stol(best[1]);
  const Scenario s = study_run_scenario(study, study_run(study, index));
  const RunResult r = simulate(s, *s.find_controller("ntsmc"));
  EXPECT_EQ(read_text(dir / fmt::format("logs/ntsmc/run-{}.csv", index)), log_csv(s, r));
  EXPECT_EQ(cli_test::files_in(dir / "logs"),
            (std::vector<std::string>{"bsmc", "fdo-ntsmc", "ntsmc"}));
}

}  // namespace
}  // namespace uuvtrack
