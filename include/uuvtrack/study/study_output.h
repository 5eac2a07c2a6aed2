#pragma once
/// A study's output folder (docs/studies.md):
/// - study.json: the study as resolved (scenario tree, runs, seed, vary, controllers): a
///   resumed or merged study must have the same;
/// - runs.csv: one row per (run index, controller): index, grid_point, the value of each
///   `vary:` key, controller, status, diverged_at_s, every metric per DOF; numbers in
///   shortest round-trip form, empty where a metric does not apply;
/// - summary.json: statistics per grid point, controller, metric and DOF, and paired
///   comparisons between controllers (study_statistics.h); summary.md: the headline tables and
///   the warnings; summary-detail.md: the per-DOF detail;
/// - timing.json: wall times, apart from the results.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uuvtrack/simulation/simulation.h"
#include "uuvtrack/study/study_file.h"
#include "uuvtrack/study/study_statistics.h"

namespace uuvtrack {

/// One metric value of a run for one DOF. NaN where it does not apply (no observer; the run
/// ended before the settling time).
struct MetricValue {
  std::string metric;  ///< e.g. "ITAE"
  std::string dof;     ///< e.g. "theta"
  double value = 0;
};

/// Every metric of a result per DOF, metric by metric in the order of struct Metrics, the
/// DOFs in order within each. The one place that knows the metrics' layout: the 6-DOF core
/// changes only this function (its rows then follow the result's DofSet).
std::vector<MetricValue> metric_table(const RunResult& result);

/// The runs.csv header of a study.
std::string runs_csv_header(const Study& study);
/// The runs.csv row of one controller's result in a run (with its newline).
std::string runs_csv_row(const StudyRun& run, const RunResult& result);

/// A runs.csv read back.
struct RunsTable {
  std::vector<std::string> columns;
  struct Row {
    long index = 0;
    std::string controller;
    std::string line;  ///< the row's text, without newline
    long line_number = 0;  ///< where it is in the file (the header is line 1)
    std::vector<std::string> fields;
  };
  std::vector<Row> rows;
};

/// Parses runs.csv text. A last line without its newline (a torn write) is dropped when
/// `drop_torn_last` and an error otherwise; `valid_bytes`, if given, receives the length of
/// the text up to the last whole line. Malformed rows are an InputError naming `origin`.
RunsTable parse_runs_csv(const std::string& text, const std::string& origin,
                         bool drop_torn_last = false, size_t* valid_bytes = nullptr);

/// Sorts the rows by (run index, controller name), numbering their lines as sorted_runs_csv
/// writes them.
void sort_runs_table(RunsTable& table);

/// The table's text with its rows sorted by (run index, controller name): the canonical form,
/// byte-identical whatever the jobs, shards or resumes that produced the rows.
std::string sorted_runs_csv(const RunsTable& table);

/// study.json: the study as resolved.
std::string study_json(const Study& study);

/// What the summary needs of the study, read back from study.json.
struct StudyInfo {
  std::uint64_t seed = 1;
  long run_count = 0;
  std::vector<std::string> controllers;  ///< in the study's order
  std::vector<std::string> grid_keys;    ///< the grid axes' keys
};
StudyInfo study_info_from_json(const std::string& text, const std::string& origin);

/// Statistics of one metric and DOF of one controller (over its runs that did not diverge).
/// Besides runs.csv's metrics, the headline metrics: metric "IAE_sum", DOF "position" (IAE
/// summed over x, y, z, m s) and "attitude" (over phi, theta, psi present, rad s).
struct MetricSummary {
  std::string metric, dof;
  Summary stats;
};

struct ControllerSummary {
  std::string controller;
  size_t runs = 0;      ///< rows
  size_t diverged = 0;  ///< rows with status diverged
  Interval divergence_ci;  ///< Clopper-Pearson 95 % CI of diverged / runs
  std::vector<MetricSummary> metrics;
};

/// A against B on one metric and DOF: over all runs (a divergence worse than any value: the
/// primary comparison) and over the runs both finished.
struct ComparisonSummary {
  std::string a, b, metric, dof;
  AllRunsComparison all_runs;
  double all_runs_p_holm = 0;
  PairedComparison finished;
  double finished_p_holm = 0;
};

/// A against B on divergence: McNemar's exact test over the runs of both.
struct PairSummary {
  std::string a, b;
  size_t runs = 0, a_only_diverged = 0, b_only_diverged = 0, both_diverged = 0;
  double mcnemar_p = 1, p_holm = 1;
};

struct GridPointSummary {
  long grid_point = 0;
  std::vector<std::pair<std::string, double>> grid_values;  ///< (grid key, value)
  std::vector<ControllerSummary> controllers;
  std::vector<PairSummary> pairs;              ///< every pair, the earlier controller as A
  std::vector<ComparisonSummary> comparisons;  ///< every pair, metric and DOF
  size_t family_size = 0;  ///< the tests the Holm correction of this grid point covers
  std::vector<std::string> warnings;
};

struct StudySummary {
  long rows = 0;
  long rows_expected = 0;
  long rows_diverged = 0;
  int resamples = 0;
  std::uint64_t seed = 0;
  std::vector<GridPointSummary> grid_points;
};

/// The fewest bootstrap resamples a summary accepts.
constexpr int kMinimumResamples = 200;

/// The summary of a runs table; `jobs` threads share the bootstrap work (the result does not
/// depend on it). Fewer than kMinimumResamples resamples is an InputError.
StudySummary summarize_study(const RunsTable& table, const StudyInfo& info, int resamples,
                             int jobs = 1);

std::string summary_json(const StudySummary& summary);
/// summary.md: the headline tables and the warnings of each grid point.
std::string summary_markdown(const StudySummary& summary);
/// summary-detail.md: per grid point, each controller's statistics per metric and DOF, and
/// each pair's comparisons per metric and DOF.
std::string summary_detail_markdown(const StudySummary& summary);

/// What a study's command prints at its end: summary.md (the headline tables), and the rows
/// that diverged (from summary.json), read from the study folder `dir`.
struct SummaryHeadline {
  std::string text;
  long rows = 0;
  long rows_diverged = 0;
};
SummaryHeadline read_summary_headline(const std::filesystem::path& dir);

}  // namespace uuvtrack
