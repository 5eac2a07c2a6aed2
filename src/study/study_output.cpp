#include "uuvtrack/study/study_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/parallel.h"
#include "uuvtrack/core/version.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

namespace {

using nlohmann::ordered_json;

constexpr int kFormatVersion = 1;  // of study.json and runs.csv

// The fixed columns of runs.csv before the drawn values, and after them before the metrics.
const std::vector<std::string> kLeadColumns{"index", "grid_point"};
const std::vector<std::string> kRunColumns{"controller", "status", "diverged_at_s"};

/// x in shortest round-trip form; empty for NaN.
std::string number_text(double x) {
  if (std::isnan(x)) return "";
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, ec == std::errc() ? end : buf);
}

/// A CSV field, quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// Splits one CSV line (no line breaks inside fields: runs.csv never has them).
std::vector<std::string> csv_split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

double parse_number(const std::string& s) {
  if (s.empty()) return kNan;
  double x = kNan;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || end != s.data() + s.size()) return kNan;
  return x;
}

const char* kind_name(Variation::Kind k) {
  switch (k) {
    case Variation::Kind::Values:
      return "values";
    case Variation::Kind::Linspace:
      return "linspace";
    case Variation::Kind::Uniform:
      return "uniform";
    case Variation::Kind::Normal:
      return "normal";
    case Variation::Kind::TruncatedNormal:
      return "truncated_normal";
    case Variation::Kind::LogUniform:
      return "log_uniform";
  }
  return "";
}

ordered_json number_json(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(); }
/// A whole number held in a double: an integer in JSON while it fits one.
ordered_json count_json(double x) {
  return std::isfinite(x) && std::abs(x) < 9e18 ? ordered_json(static_cast<long long>(x))
                                                : number_json(x);
}

// The headline metrics: IAE summed over the position and over the attitude DOFs present.
constexpr const char* kHeadlineMetric = "IAE_sum";
const std::vector<std::pair<const char*, std::vector<const char*>>> kHeadlineSums{
    {"position", {"x", "y", "z"}}, {"attitude", {"phi", "theta", "psi"}}};
constexpr const char* kHeadlineText =
    "IAE_sum, the IAE summed over the position DOFs (x, y, z; m s) and over the attitude DOFs "
    "present (phi, theta, psi; rad s): runs.csv has no IAE of the error's norm, which this sum "
    "bounds from above";
constexpr const char* kDivergenceRuleText =
    "all runs: a diverged run counts as worse than any finished run's value (+infinity), two "
    "divergences tie (a zero difference, half a win each); finished runs: only the runs both "
    "controllers finished";
constexpr const char* kFamilyText =
    "every test of the grid point: each pair's McNemar test and, per pair, metric and DOF, the "
    "all-runs and the finished-runs Wilcoxon tests";
constexpr const char* kDefinitionsText =
    "controllers' statistics over their finished runs; std with n - 1; percentiles by linear "
    "interpolation (numpy's default); mean, median and p95 CIs are 95 % percentile bootstraps "
    "with the Monte Carlo standard error of each endpoint (*_mc_se); divergence_rate_ci95 is "
    "Clopper-Pearson; win_rate_a is the share of runs where a's value is lower, ties counting "
    "1/2, with a Wilson CI; median_difference and hodges_lehmann are of a - b; wilcoxon_p is "
    "the two-sided signed-rank p-value, zeros dropped (wilcoxon_method: exact by enumeration of "
    "the midranks' sign patterns up to 50 non-zero differences, normal above); p_holm is "
    "Holm-adjusted over holm_family; rank_biserial is (W+ - W-) / (W+ + W-), negative when a is "
    "lower; mcnemar_p is McNemar's exact test of the pairs where one controller diverged; "
    "runs_for_5pct_of_mean is the smallest n >= 2 with t(0.975, n - 1) std / sqrt(n) <= 0.05 "
    "|mean| (null for a mean of 0 or n < 2) (docs/studies.md)";
constexpr const char* kDetailFile = "summary-detail.md";
// Warn below these sizes (docs/studies.md).
constexpr size_t kWarnCiBelow = 20;
constexpr size_t kWarnTestBelow = 6;
constexpr double kWarnMonteCarloShare = 0.1;  // of the CI's width

double divergence_rate(const ControllerSummary& c) {
  return c.runs ? static_cast<double>(c.diverged) / static_cast<double>(c.runs) : kNan;
}

std::string sig(double x, int digits = 4) {
  return std::isnan(x) ? "-" : fmt::format("{:.{}g}", x, digits);
}
std::string interval(Interval i, int digits = 4) {
  return std::isnan(i.low) ? "-" : fmt::format("[{}, {}]", sig(i.low, digits), sig(i.high, digits));
}
/// A count held in a double ("-" for NaN).
std::string runs_text(double x) { return std::isnan(x) ? "-" : fmt::format("{:.0f}", x); }
std::string share(double x) { return std::isnan(x) ? "-" : fmt::format("{:.3f}", x); }
std::string p_value(double p) { return std::isnan(p) ? "-" : fmt::format("{:.3g}", p); }
/// A test's p and how it was computed: "0.0391 (exact)".
std::string p_text(const WilcoxonTest& w) {
  return std::isnan(w.p) ? "-"
                         : fmt::format("{} ({})", p_value(w.p), wilcoxon_method_name(w.method));
}

std::string grid_point_title(const GridPointSummary& gp) {
  std::string values;
  for (const auto& [k, v] : gp.grid_values)
    values += fmt::format("{}{} = {}", values.empty() ? "" : ", ", k, v);
  return fmt::format("Grid point {}{}", gp.grid_point, values.empty() ? "" : ": " + values);
}

/// Holm's correction over the grid point's family (kFamilyText).
void correct_for_multiple_tests(GridPointSummary& gp) {
  std::vector<double> p;
  for (const PairSummary& pair : gp.pairs) p.push_back(pair.mcnemar_p);
  for (const ComparisonSummary& c : gp.comparisons) {
    p.push_back(c.all_runs.wilcoxon.p);
    p.push_back(c.finished.wilcoxon.p);
  }
  const std::vector<double> adjusted = holm_adjust(p);
  gp.family_size = static_cast<size_t>(
      std::count_if(p.begin(), p.end(), [](double x) { return !std::isnan(x); }));
  size_t k = 0;
  for (PairSummary& pair : gp.pairs) pair.p_holm = adjusted[k++];
  for (ComparisonSummary& c : gp.comparisons) {
    c.all_runs_p_holm = adjusted[k++];
    c.finished_p_holm = adjusted[k++];
  }
}

/// "IAE_x, ITAE_y, ... (and N more)".
std::string name_list(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size() && i < 6; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > 6) out += fmt::format(" and {} more", names.size() - 6);
  return out;
}

/// The grid point's small-sample and precision warnings (docs/studies.md).
std::vector<std::string> small_sample_warnings(const GridPointSummary& gp, bool name_point) {
  std::vector<std::string> w;
  const std::string where = name_point ? fmt::format("grid point {}: ", gp.grid_point) : "";
  size_t noisy = 0, intervals = 0;
  const auto check_mc = [&](const BootstrapInterval& b) {
    if (std::isnan(b.ci.low)) return;
    ++intervals;
    const double width = b.ci.high - b.ci.low;
    if (std::max(b.mc_se.low, b.mc_se.high) > kWarnMonteCarloShare * width && width > 0) ++noisy;
  };
  for (const ControllerSummary& c : gp.controllers) {
    const size_t finished = c.runs - c.diverged;
    if (finished == 0)
      w.push_back(
          fmt::format("{}{}: no run finished: no statistics of its metrics", where, c.controller));
    else if (finished < kWarnCiBelow)
      w.push_back(fmt::format(
          "{}{}: {} finished runs (< {}): its bootstrap CIs cover less than 95 % at such n", where,
          c.controller, finished, kWarnCiBelow));
    for (const MetricSummary& m : c.metrics) {
      check_mc(m.stats.mean_ci);
      check_mc(m.stats.median_ci);
      check_mc(m.stats.p95_ci);
    }
  }
  for (const PairSummary& p : gp.pairs) {
    const std::string pair = p.a + " vs " + p.b;
    if (p.runs < kWarnCiBelow)
      w.push_back(fmt::format("{}{}: {} runs in common (< {}): its CIs are approximate", where,
                              pair, p.runs, kWarnCiBelow));
    const size_t discordant = p.a_only_diverged + p.b_only_diverged;
    if (discordant > 0 && discordant < kWarnTestBelow)
      w.push_back(fmt::format(
          "{}{}: McNemar's test has {} discordant runs (< {}): it cannot reach p < 0.05", where,
          pair, discordant, kWarnTestBelow));
    std::vector<std::string> weak;  // METRIC_DOF of the pair's tests with too few differences
    size_t tests = 0, weak_tests = 0;
    for (const ComparisonSummary& c : gp.comparisons) {
      if (c.a != p.a || c.b != p.b) continue;
      check_mc(c.finished.median_difference_ci);
      bool listed = false;
      for (const WilcoxonTest* t : {&c.all_runs.wilcoxon, &c.finished.wilcoxon}) {
        if (std::isnan(t->p)) continue;
        ++tests;
        if (t->nonzero >= kWarnTestBelow) continue;
        ++weak_tests;
        if (!listed) weak.push_back(c.metric + "_" + c.dof);
        listed = true;
      }
    }
    if (weak_tests == tests && tests > 0)
      w.push_back(fmt::format(
          "{}{}: every one of its {} signed-rank tests has fewer than {} non-zero differences: "
          "none can reach p < 0.05",
          where, pair, tests, kWarnTestBelow));
    else if (weak_tests > 0)
      w.push_back(fmt::format(
          "{}{}: {} of its {} signed-rank tests have fewer than {} non-zero differences (none of "
          "them can reach p < 0.05), of {}",
          where, pair, weak_tests, tests, kWarnTestBelow, name_list(weak)));
  }
  if (noisy > 0)
    w.push_back(fmt::format(
        "{}{} of {} bootstrap CIs have an endpoint whose Monte Carlo error exceeds {:.0f} % of "
        "the CI's width: raise --bootstrap",
        where, noisy, intervals, 100 * kWarnMonteCarloShare));
  return w;
}

/// The headline of a grid point: a row per controller, then a row per pair and headline
/// metric (all runs), and the pairs' divergence tests.
std::string headline_tables(const GridPointSummary& gp) {
  const auto headline = [](const ControllerSummary& c, const char* dof) -> const Summary* {
    for (const MetricSummary& m : c.metrics)
      if (m.metric == kHeadlineMetric && m.dof == dof) return &m.stats;
    return nullptr;
  };
  std::string md =
      "\n| controller | runs | diverged [95 % CI] | position IAE_sum: mean [95 % CI] (finished) | "
      "runs for +-5 % | attitude IAE_sum: mean [95 % CI] (finished) | runs for +-5 % |\n"
      "|---|---:|---|---|---:|---|---:|\n";
  const auto mean_text = [](const Summary* s) {
    if (!s) return std::string("-");
    return fmt::format("{} {} (n = {})", sig(s->mean, 4), interval(s->mean_ci.ci), s->n);
  };
  const auto runs_needed = [](const Summary* s) {
    return s ? runs_text(s->runs_for_5pct) : std::string("-");
  };
  for (const ControllerSummary& c : gp.controllers) {
    const Summary *position = headline(c, "position"), *attitude = headline(c, "attitude");
    md += fmt::format("| {} | {} | {:.1f} % [{:.1f}, {:.1f}] | {} | {} | {} | {} |\n",
                      c.controller, c.runs, 100 * divergence_rate(c), 100 * c.divergence_ci.low,
                      100 * c.divergence_ci.high, mean_text(position), runs_needed(position),
                      mean_text(attitude), runs_needed(attitude));
  }
  md +=
      "\nRuns for +-5 %: the runs whose 95 % t interval of the mean would be within 5 % of the "
      "mean, at the observed std: the smallest n with t(0.975, n - 1) std / sqrt(n) <= 0.05 "
      "|mean|.\n";
  if (gp.pairs.empty()) return md;
  md +=
      "\nPairwise, over all runs (a divergence is worse than any value). Verdict: the lower "
      "controller where the Holm-adjusted p < 0.05. r: rank-biserial, negative when A is "
      "lower.\n\n"
      "| A vs B | metric | A's win rate [95 % CI] | p | p Holm | r | verdict |\n"
      "|---|---|---|---:|---:|---:|---|\n";
  const auto verdict = [](const std::string& a, const std::string& b, double p_holm, double r) {
    if (std::isnan(p_holm) || p_holm >= 0.05) return std::string("no significant difference");
    return (r < 0 ? a : b) + " lower";
  };
  for (const PairSummary& p : gp.pairs) {
    for (const ComparisonSummary& c : gp.comparisons) {
      if (c.a != p.a || c.b != p.b || c.metric != kHeadlineMetric) continue;
      const AllRunsComparison& all = c.all_runs;
      md += fmt::format("| {} vs {} | {} IAE_sum | {} {} | {} | {} | {} | {} |\n", p.a, p.b, c.dof,
                        share(all.win_rate), interval(all.win_rate_ci, 3), p_text(all.wilcoxon),
                        p_value(c.all_runs_p_holm), sig(all.wilcoxon.rank_biserial, 2),
                        verdict(p.a, p.b, c.all_runs_p_holm, all.wilcoxon.rank_biserial));
    }
    const bool significant = !std::isnan(p.p_holm) && p.p_holm < 0.05;
    md += fmt::format(
        "| {} vs {} | divergence: {} only {}, {} only {} | - | {} (McNemar) | {} | - | {} |\n", p.a,
        p.b, p.a, p.a_only_diverged, p.b, p.b_only_diverged, p_value(p.mcnemar_p),
        p_value(p.p_holm),
        significant ? (p.a_only_diverged < p.b_only_diverged ? p.a : p.b) + " diverges less"
                    : std::string("no significant difference"));
  }
  return md;
}

}  // namespace

std::vector<MetricValue> metric_table(const RunResult& result) {
  std::vector<MetricValue> table;
  for (const PerDofMetric& m : per_dof_metrics(result.metrics))
    for (int i : result.dofs)
      table.push_back(
          {m.name, std::string(kPoseNames[static_cast<size_t>(i)]), m.values ? (*m.values)[i] : kNan});
  return table;
}

std::string runs_csv_header(const Study& study) {
  std::vector<std::string> columns = kLeadColumns;
  for (const Variation& v : study.vary) columns.push_back(v.key);
  columns.insert(columns.end(), kRunColumns.begin(), kRunColumns.end());
  RunResult columns_of;
  columns_of.dofs = study.dofs;
  for (const MetricValue& m : metric_table(columns_of)) columns.push_back(m.metric + "_" + m.dof);
  std::string line;
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  for (const std::string& c : columns) {
    if (!line.empty()) line += ',';
    line += csv_field(c);
  }
  line += '\n';
  return line;
}

std::string runs_csv_row(const StudyRun& run, const RunResult& result) {
  std::string line = fmt::format("{},{}", run.index, run.grid_point);
  for (double v : run.values) {
    line += ',';
    line += number_text(v);
  }
  const bool diverged = result.status == RunStatus::Diverged;
  line += ',';
  line += csv_field(result.controller);
  line += diverged ? ",diverged," : ",ok,";
  if (diverged) line += number_text(result.diverged_at_s);
  for (const MetricValue& m : metric_table(result)) {
    line += ',';
    line += number_text(m.value);
  }
  line += '\n';
  return line;
}

RunsTable parse_runs_csv(const std::string& text, const std::string& origin, bool drop_torn_last,
                         size_t* valid_bytes) {
  RunsTable table;
  size_t end = text.size();
  if (!text.empty() && text.back() != '\n') {
    const size_t last_newline = text.rfind('\n');
    if (!drop_torn_last)
      throw InputError(fmt::format("{}: the last line has no line end (a torn write?)", origin));
    end = last_newline == std::string::npos ? 0 : last_newline + 1;
  }
  if (valid_bytes) *valid_bytes = end;
  size_t pos = 0;
  long line_number = 0;
  size_t controller_column = 0;
  while (pos < end) {
    const size_t nl = text.find('\n', pos);
    std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1) {
      table.columns = csv_split(line);
      const auto it = std::find(table.columns.begin(), table.columns.end(), "controller");
      if (table.columns.size() < 5 || table.columns[0] != "index" || it == table.columns.end())
        throw InputError(
            fmt::format("{}:1: not a study's runs.csv header (index, grid_point, ..., "
                        "controller, status, ...)",
                        origin));
      controller_column = static_cast<size_t>(it - table.columns.begin());
      continue;
    }
    RunsTable::Row row;
    row.fields = csv_split(line);
    if (row.fields.size() != table.columns.size())
      throw InputError(fmt::format("{}:{}: {} fields: expected {} as in the header", origin,
                                   line_number, row.fields.size(), table.columns.size()));
    const std::string& index = row.fields[0];
    const auto [p, ec] = std::from_chars(index.data(), index.data() + index.size(), row.index);
    if (ec != std::errc() || p != index.data() + index.size() || row.index < 0)
      throw InputError(fmt::format("{}:{}: index '{}': expected a whole number >= 0", origin,
                                   line_number, index));
    row.controller = row.fields[controller_column];
    row.line = std::move(line);
    row.line_number = line_number;
    table.rows.push_back(std::move(row));
  }
  if (table.columns.empty()) throw InputError(fmt::format("{}: empty: no header", origin));
  return table;
}

void sort_runs_table(RunsTable& table) {
  std::sort(table.rows.begin(), table.rows.end(),
            [](const RunsTable::Row& a, const RunsTable::Row& b) {
              return a.index != b.index ? a.index < b.index : a.controller < b.controller;
            });
  long line_number = 1;  // the header's
  for (RunsTable::Row& r : table.rows) r.line_number = ++line_number;
}

std::string sorted_runs_csv(const RunsTable& table) {
  std::vector<const RunsTable::Row*> rows;
  for (const RunsTable::Row& r : table.rows) rows.push_back(&r);
  std::sort(rows.begin(), rows.end(), [](const RunsTable::Row* a, const RunsTable::Row* b) {
    return a->index != b->index ? a->index < b->index : a->controller < b->controller;
  });
  std::string out;
  for (const std::string& c : table.columns) {
    if (!out.empty()) out += ',';
    out += csv_field(c);
  }
  out += '\n';
  for (const RunsTable::Row* r : rows) {
    out += r->line;
    out += '\n';
  }
  return out;
}

std::string study_json(const Study& study) {
  ordered_json vary = ordered_json::array();
  for (const Variation& v : study.vary) {
    ordered_json e{{"key", v.key}, {"kind", kind_name(v.kind)}, {"parameters", v.parameters}};
    if (v.is_grid()) e["values"] = v.values;
    e["relative"] = v.relative;
    if (v.relative) e["base"] = v.base;
    vary.push_back(e);
  }
  YAML::Emitter scenario;
  scenario << study.base_tree;
  ordered_json root{
      {"format_version", kFormatVersion},
      {"study_file", study.file},
      {"scenario_file", study.scenario_file.string()},
      {"controllers", study.controllers},
      {"runs", study.runs},
      {"seed", study.seed},
      {"grid_points", study.grid_points()},
      {"run_count", study.run_count()},
      {"vary", vary},
      {"set", study.assignments},
      {"plant_only_variation", study.varies_plant()},
      {"controller_model_applied", study.varies_plant() && kLoaderAcceptsControllerModel},
      {"scenario", std::string(scenario.c_str())}};
  return root.dump(2) + "\n";
}

StudyInfo study_info_from_json(const std::string& text, const std::string& origin) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    StudyInfo info;
    info.seed = j.at("seed").get<std::uint64_t>();
    info.run_count = j.at("run_count").get<long>();
    info.controllers = j.at("controllers").get<std::vector<std::string>>();
    for (const auto& v : j.at("vary"))
      if (v.contains("values")) info.grid_keys.push_back(v.at("key").get<std::string>());
    return info;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a study.json written by uuvtrack: {}", origin, e.what()));
  }
}

StudySummary summarize_study(const RunsTable& table, const StudyInfo& info, int resamples,
                             int jobs) {
  if (resamples < kMinimumResamples)
    throw InputError(fmt::format(
        "bootstrap resamples {}: expected at least {} (fewer make the CIs' endpoints noisy)",
        resamples, kMinimumResamples));
  StudySummary summary;
  summary.rows = static_cast<long>(table.rows.size());
  summary.rows_expected = info.run_count * static_cast<long>(info.controllers.size());
  summary.resamples = resamples;
  summary.seed = info.seed;
  const auto column = [&](const std::string& name) -> size_t {
    const auto it = std::find(table.columns.begin(), table.columns.end(), name);
    if (it == table.columns.end()) throw InputError(fmt::format("runs.csv: no column '{}'", name));
    return static_cast<size_t>(it - table.columns.begin());
  };
  const size_t status_column = column("status");
  const size_t first_metric = column("diverged_at_s") + 1;
  const size_t grid_column = column("grid_point");
  std::vector<size_t> grid_columns;
  for (const std::string& k : info.grid_keys) grid_columns.push_back(column(k));

  // The metrics: runs.csv's columns (METRIC_DOF), then the headline sums.
  std::vector<std::pair<std::string, std::string>> names;
  for (size_t c = first_metric; c < table.columns.size(); ++c) {
    const std::string& name_dof = table.columns[c];
    const size_t cut = name_dof.rfind('_');
    names.push_back({name_dof.substr(0, cut), name_dof.substr(cut + 1)});
  }
  const size_t csv_metrics = names.size();
  std::vector<std::vector<size_t>> sums;  // per headline metric, the columns it adds
  for (const auto& [dof, parts] : kHeadlineSums) {
    std::vector<size_t> columns;
    for (const char* part : parts)
      for (size_t m = 0; m < csv_metrics; ++m)
        if (names[m].first == "IAE" && names[m].second == part) columns.push_back(m);
    if (columns.empty()) continue;
    names.push_back({kHeadlineMetric, dof});
    sums.push_back(std::move(columns));
  }
  const size_t metric_count = names.size();

  // Every metric of every row as a number, parsed once (NaN where empty), and whether the
  // field was empty (a metric that does not apply).
  std::vector<double> value(table.rows.size() * metric_count);
  std::vector<char> ok(table.rows.size()), empty(table.rows.size() * metric_count);
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const RunsTable::Row& row = table.rows[r];
    ok[r] = row.fields[status_column] == "ok";
    double* v = &value[r * metric_count];
    for (size_t m = 0; m < csv_metrics; ++m) {
      const std::string& field = row.fields[first_metric + m];
      empty[r * metric_count + m] = field.empty();
      v[m] = parse_number(field);
    }
    for (size_t k = 0; k < sums.size(); ++k) {
      double sum = 0;
      bool any_empty = false;
      for (size_t m : sums[k]) {
        sum += v[m];
        any_empty = any_empty || empty[r * metric_count + m];
      }
      v[csv_metrics + k] = sum;
      empty[r * metric_count + csv_metrics + k] = any_empty;
    }
  }
  const auto at = [&](size_t r, size_t m) { return value[r * metric_count + m]; };
  // A diverged run counts as +infinity in the all-runs comparisons.
  constexpr double kDiverged = std::numeric_limits<double>::infinity();

  // Rows by grid point, then by controller, as (run index, row) sorted by index (the pairs of
  // two controllers then line up).
  std::map<long, std::map<std::string, std::vector<std::pair<long, size_t>>>> groups;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const RunsTable::Row& row = table.rows[r];
    groups[static_cast<long>(parse_number(row.fields[grid_column]))][row.controller].push_back(
        {row.index, r});
    summary.rows_diverged += !ok[r];
  }
  std::vector<std::string> order = info.controllers;
  for (auto& [g, by_controller] : groups)
    for (auto& [name, rows] : by_controller) {
      std::sort(rows.begin(), rows.end());
      if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
    }

  std::vector<std::function<void()>> tasks;
  summary.grid_points.reserve(groups.size());
  for (const auto& [g, by_controller] : groups) {
    GridPointSummary& gp = summary.grid_points.emplace_back();
    gp.grid_point = g;
    const RunsTable::Row& any = table.rows[by_controller.begin()->second.front().second];
    for (size_t k = 0; k < grid_columns.size(); ++k)
      gp.grid_values.push_back({info.grid_keys[k], parse_number(any.fields[grid_columns[k]])});
    std::vector<std::string> present;
    for (const std::string& name : order)
      if (by_controller.count(name)) present.push_back(name);
    // A metric applies to a controller when some row of it has a value (fdo_rms_error: only
    // with an observer).
    // A lambda may not capture a structured binding before C++20's clang 16 (the fuzz build's
    // clang 14 refuses it): it reads the rows through a reference.
    const auto& rows_by_controller = by_controller;
    const auto applies = [&](const std::string& name, size_t m) {
      for (const auto& [index, r] : rows_by_controller.at(name))
        if (!empty[r * metric_count + m]) return true;
      return false;
    };
    gp.controllers.reserve(present.size());
    for (const std::string& name : present) {
      ControllerSummary& cs = gp.controllers.emplace_back();
      cs.controller = name;
      const auto& rows = by_controller.at(name);
      cs.runs = rows.size();
      for (const auto& [index, r] : rows) cs.diverged += !ok[r];
      cs.divergence_ci = clopper_pearson_interval(cs.diverged, cs.runs);
      for (size_t m = 0; m < metric_count; ++m) {
        if (!applies(name, m)) continue;
        std::vector<double> x;
        for (const auto& [index, r] : rows)
          if (ok[r] && !std::isnan(at(r, m))) x.push_back(at(r, m));
        cs.metrics.push_back({names[m].first, names[m].second, Summary{}});
        tasks.push_back(
            [&cs, k = cs.metrics.size() - 1, x = std::move(x), resamples, seed = info.seed] {
              cs.metrics[k].stats = summarize(x, resamples, seed);
            });
      }
    }
    for (size_t i = 0; i < present.size(); ++i)
      for (size_t j = i + 1; j < present.size(); ++j) {
        // The runs of both controllers, joined on the run index.
        std::vector<std::pair<size_t, size_t>> pairs;
        const auto& rows_a = by_controller.at(present[i]);
        const auto& rows_b = by_controller.at(present[j]);
        for (size_t ia = 0, ib = 0; ia < rows_a.size() && ib < rows_b.size();) {
          if (rows_a[ia].first < rows_b[ib].first) {
            ++ia;
          } else if (rows_b[ib].first < rows_a[ia].first) {
            ++ib;
          } else {
            pairs.push_back({rows_a[ia].second, rows_b[ib].second});
            ++ia, ++ib;
          }
        }
        PairSummary& pair = gp.pairs.emplace_back();
        pair.a = present[i];
        pair.b = present[j];
        pair.runs = pairs.size();
        for (const auto& [ra, rb] : pairs) {
          pair.a_only_diverged += !ok[ra] && ok[rb];
          pair.b_only_diverged += ok[ra] && !ok[rb];
          pair.both_diverged += !ok[ra] && !ok[rb];
        }
        pair.mcnemar_p = mcnemar_exact_p(pair.a_only_diverged, pair.b_only_diverged);
        for (size_t m = 0; m < metric_count; ++m) {
          if (!applies(present[i], m) || !applies(present[j], m)) continue;
          std::vector<double> all_a, all_b, a, b;
          for (const auto& [ra, rb] : pairs) {
            const double va = ok[ra] ? at(ra, m) : kDiverged, vb = ok[rb] ? at(rb, m) : kDiverged;
            if (std::isnan(va) || std::isnan(vb)) continue;  // a finished run without the metric
            all_a.push_back(va);
            all_b.push_back(vb);
            if (ok[ra] && ok[rb]) {
              a.push_back(va);
              b.push_back(vb);
            }
          }
          if (all_a.empty()) continue;
          gp.comparisons.push_back(
              {present[i], present[j], names[m].first, names[m].second, {}, 0, {}, 0});
          tasks.push_back([&gp, k = gp.comparisons.size() - 1, all_a = std::move(all_a),
                           all_b = std::move(all_b), a = std::move(a), b = std::move(b), resamples,
                           seed = info.seed] {
            gp.comparisons[k].all_runs = compare_all_runs(all_a, all_b);
            gp.comparisons[k].finished = compare_paired(a, b, resamples, seed);
          });
        }
      }
  }
  // Slots are only filled in by the tasks (vectors no longer grow), so threads do not race.
  parallel_for(tasks.size(), jobs, [&](size_t i) { tasks[i](); });
  for (GridPointSummary& gp : summary.grid_points) {
    correct_for_multiple_tests(gp);
    gp.warnings = small_sample_warnings(gp, summary.grid_points.size() > 1);
  }
  return summary;
}

std::string summary_json(const StudySummary& s) {
  const auto pair_json = [](Interval i) {
    return ordered_json::array({number_json(i.low), number_json(i.high)});
  };
  const auto test_json = [&](ordered_json& j, const WilcoxonTest& w, double p_holm) {
    j["zero_differences"] = w.zeros;
    j["wilcoxon_p"] = number_json(w.p);
    j["wilcoxon_method"] = wilcoxon_method_name(w.method);
    j["p_holm"] = number_json(p_holm);
    j["rank_biserial"] = number_json(w.rank_biserial);
  };
  ordered_json groups = ordered_json::array();
  ordered_json all_warnings = ordered_json::array();
  for (const GridPointSummary& gp : s.grid_points) {
    ordered_json grid = ordered_json::object();
    for (const auto& [k, v] : gp.grid_values) grid[k] = v;
    ordered_json controllers = ordered_json::object();
    for (const ControllerSummary& c : gp.controllers) {
      ordered_json metrics = ordered_json::object();
      for (const MetricSummary& m : c.metrics) {
        const Summary& st = m.stats;
        metrics[m.metric][m.dof] = {{"n", st.n},
                                    {"mean", number_json(st.mean)},
                                    {"mean_ci95", pair_json(st.mean_ci.ci)},
                                    {"mean_ci95_mc_se", pair_json(st.mean_ci.mc_se)},
                                    {"std", number_json(st.std)},
                                    {"median", number_json(st.median)},
                                    {"median_ci95", pair_json(st.median_ci.ci)},
                                    {"median_ci95_mc_se", pair_json(st.median_ci.mc_se)},
                                    {"p5", number_json(st.p5)},
                                    {"p95", number_json(st.p95)},
                                    {"p95_ci95", pair_json(st.p95_ci.ci)},
                                    {"p95_ci95_mc_se", pair_json(st.p95_ci.mc_se)},
                                    {"min", number_json(st.min)},
                                    {"max", number_json(st.max)},
                                    {"runs_for_5pct_of_mean", count_json(st.runs_for_5pct)}};
      }
      controllers[c.controller] = {{"runs", c.runs},
                                   {"diverged", c.diverged},
                                   {"finished", c.runs - c.diverged},
                                   {"divergence_rate", number_json(divergence_rate(c))},
                                   {"divergence_rate_ci95", pair_json(c.divergence_ci)},
                                   {"metrics", metrics}};
    }
    ordered_json pairs = ordered_json::array();
    for (const PairSummary& p : gp.pairs)
      pairs.push_back({{"a", p.a},
                       {"b", p.b},
                       {"runs", p.runs},
                       {"a_only_diverged", p.a_only_diverged},
                       {"b_only_diverged", p.b_only_diverged},
                       {"both_diverged", p.both_diverged},
                       {"mcnemar_p", number_json(p.mcnemar_p)},
                       {"p_holm", number_json(p.p_holm)}});
    ordered_json comparisons = ordered_json::array();
    for (const ComparisonSummary& c : gp.comparisons) {
      const AllRunsComparison& all = c.all_runs;
      ordered_json all_runs{{"n", all.n},
                            {"a_only_diverged", all.a_only_diverged},
                            {"b_only_diverged", all.b_only_diverged},
                            {"both_diverged", all.both_diverged},
                            {"win_rate_a", number_json(all.win_rate)},
                            {"win_rate_a_ci95", pair_json(all.win_rate_ci)}};
      test_json(all_runs, all.wilcoxon, c.all_runs_p_holm);
      const PairedComparison& f = c.finished;
      ordered_json finished{
          {"n", f.n},
          {"win_rate_a", number_json(f.win_rate)},
          {"win_rate_a_ci95", pair_json(f.win_rate_ci)},
          {"median_difference", number_json(f.median_difference)},
          {"median_difference_ci95", pair_json(f.median_difference_ci.ci)},
          {"median_difference_ci95_mc_se", pair_json(f.median_difference_ci.mc_se)},
          {"hodges_lehmann", number_json(f.hodges_lehmann.estimate)},
          {"hodges_lehmann_ci95", pair_json(f.hodges_lehmann.ci)}};
      test_json(finished, f.wilcoxon, c.finished_p_holm);
      comparisons.push_back({{"a", c.a},
                             {"b", c.b},
                             {"metric", c.metric},
                             {"dof", c.dof},
                             {"all_runs", all_runs},
                             {"finished_runs", finished}});
    }
    for (const std::string& w : gp.warnings) all_warnings.push_back(w);
    groups.push_back({{"grid_point", gp.grid_point},
                      {"grid_values", grid},
                      {"controllers", controllers},
                      {"divergence_pairs", pairs},
                      {"comparisons", comparisons},
                      {"holm_family", kFamilyText},
                      {"tests_in_family", gp.family_size},
                      {"warnings", gp.warnings}});
  }
  ordered_json root{{"uuvtrack_version", std::string(version())},
                    {"rows", s.rows},
                    {"rows_expected", s.rows_expected},
                    {"complete", s.rows == s.rows_expected},
                    {"rows_diverged", s.rows_diverged},
                    {"bootstrap_resamples", s.resamples},
                    {"bootstrap_seed", s.seed},
                    {"headline_metric", kHeadlineText},
                    {"divergence_rule", kDivergenceRuleText},
                    {"definitions", kDefinitionsText},
                    {"warnings", all_warnings},
                    {"grid_points", groups}};
  return root.dump(2) + "\n";
}

std::string summary_markdown(const StudySummary& s) {
  std::string md = "# Study summary\n\n";
  md += fmt::format(
      "{} rows of {} expected{}; {} diverged. Lower is better for every metric. Headline "
      "metric: {}.\n",
      s.rows, s.rows_expected, s.rows == s.rows_expected ? "" : " (INCOMPLETE)", s.rows_diverged,
      kHeadlineText);
  const bool several = s.grid_points.size() > 1;
  for (const GridPointSummary& gp : s.grid_points) {
    if (several || !gp.grid_values.empty()) md += "\n## " + grid_point_title(gp) + "\n";
    md += headline_tables(gp);
    if (!gp.warnings.empty()) {
      md += "\nWarnings:\n\n";
      for (const std::string& w : gp.warnings) md += "- " + w + "\n";
    }
  }
  md += fmt::format(
      "\nThe detail per metric and DOF: {} (every statistic: summary.json; definitions: "
      "docs/studies.md).\n",
      kDetailFile);
  return md;
}

std::string summary_detail_markdown(const StudySummary& s) {
  std::string md = "# Study summary: detail\n\n";
  md += fmt::format(
      "{} rows of {} expected{}; {} diverged. Lower is better for every metric. The headline "
      "tables and the warnings are in summary.md.\n\n",
      s.rows, s.rows_expected, s.rows == s.rows_expected ? "" : " (INCOMPLETE)", s.rows_diverged);
  md += fmt::format(
      "Per metric and DOF. Controllers' statistics over their finished runs (not diverged). "
      "95 % CIs by percentile bootstrap ({} resamples, seed {}; the Monte Carlo errors of "
      "their endpoints are in summary.json); percentiles by linear interpolation; divergence "
      "rate CIs by Clopper-Pearson. Comparisons: {} Holm: {} (docs/studies.md).\n",
      s.resamples, s.seed, kDivergenceRuleText, kFamilyText);
  const bool several = s.grid_points.size() > 1;
  for (const GridPointSummary& gp : s.grid_points) {
    if (several || !gp.grid_values.empty()) md += "\n## " + grid_point_title(gp) + "\n";
    for (const ControllerSummary& c : gp.controllers) {
      md +=
          fmt::format("\n### {}: {} runs, {} diverged ({:.1f} %, 95 % CI [{:.1f}, {:.1f}] %)\n\n",
                      c.controller, c.runs, c.diverged, 100 * divergence_rate(c),
                      100 * c.divergence_ci.low, 100 * c.divergence_ci.high);
      md +=
          "| metric | DOF | n | mean | 95 % CI | std | median | 95 % CI | p5 | p95 | 95 % CI | "
          "min | max | runs for +-5 % of the mean |\n";
      md += "|---|---|---:|---:|---|---:|---:|---|---:|---:|---|---:|---:|---:|\n";
      for (const MetricSummary& m : c.metrics) {
        const Summary& st = m.stats;
        md += fmt::format(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", m.metric,
            m.dof, st.n, sig(st.mean), interval(st.mean_ci.ci), sig(st.std), sig(st.median),
            interval(st.median_ci.ci), sig(st.p5), sig(st.p95), interval(st.p95_ci.ci),
            sig(st.min), sig(st.max), runs_text(st.runs_for_5pct));
      }
    }
    std::string last_pair;
    for (const ComparisonSummary& c : gp.comparisons) {
      const std::string pair = c.a + " vs " + c.b;
      if (pair != last_pair) {
        md += fmt::format(
            "\n### {} (paired, same draws; win rate: share of runs where {} is lower, ties "
            "1/2; r: rank-biserial, negative when {} is lower; zeros: zero differences; HL: "
            "Hodges-Lehmann estimate of {} - {})\n\n"
            "| metric | DOF | all runs: n | win rate [95 % CI] | zeros | p | p Holm | r | "
            "finished: n | win rate | median diff. [95 % CI] | HL [95 % CI] | zeros | p | "
            "p Holm | r |\n"
            "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---|---|---:|---:|---:|---:|\n",
            pair, c.a, c.a, c.a, c.b);
        last_pair = pair;
      }
      const AllRunsComparison& a = c.all_runs;
      const PairedComparison& f = c.finished;
      md += fmt::format(
          "| {} | {} | {} | {} {} | {} | {} | {} | {} | {} | {} | {} {} | {} {} | {} | {} | {} | "
          "{} |\n",
          c.metric, c.dof, a.n, share(a.win_rate), interval(a.win_rate_ci, 3), a.wilcoxon.zeros,
          p_text(a.wilcoxon), p_value(c.all_runs_p_holm), sig(a.wilcoxon.rank_biserial, 2), f.n,
          share(f.win_rate), sig(f.median_difference), interval(f.median_difference_ci.ci),
          sig(f.hodges_lehmann.estimate), interval(f.hodges_lehmann.ci), f.wilcoxon.zeros,
          p_text(f.wilcoxon), p_value(c.finished_p_holm), sig(f.wilcoxon.rank_biserial, 2));
    }
  }
  return md;
}

SummaryHeadline read_summary_headline(const std::filesystem::path& dir) {
  SummaryHeadline h;
  const std::optional<std::string> md = read_text_file(dir / "summary.md");
  const std::optional<std::string> json = read_text_file(dir / "summary.json");
  if (!md || !json)
    throw InputError(fmt::format("{}: no summary.md or summary.json", dir.string()));
  h.text = *md;
  try {
    const nlohmann::json j = nlohmann::json::parse(*json);
    h.rows = j.at("rows").get<long>();
    h.rows_diverged = j.at("rows_diverged").get<long>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a summary.json of this version: {}",
                                 (dir / "summary.json").string(), e.what()));
  }
  return h;
}

}  // namespace uuvtrack
