#include "uuvtrack/study/study_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/version.h"

namespace uuvtrack {

namespace {

using nlohmann::ordered_json;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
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

std::string sig(double x) { return std::isnan(x) ? "-" : fmt::format("{:.4g}", x); }

ordered_json number_json(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(); }

/// Runs `tasks` (each writes its own slot) on `jobs` threads, each taking the next task.
void parallel_for(size_t tasks, int jobs, const std::function<void(size_t)>& work) {
  const size_t threads = std::min<size_t>(static_cast<size_t>(std::max(jobs, 1)), tasks);
  if (threads <= 1) {
    for (size_t i = 0; i < tasks; ++i) work(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::vector<std::thread> pool;
  for (size_t t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (size_t i; (i = next.fetch_add(1)) < tasks;) work(i);
    });
  for (std::thread& th : pool) th.join();
}

}  // namespace

std::vector<MetricValue> metric_table(const RunResult& result) {
  const Metrics& m = result.metrics;
  const std::vector<std::pair<const char*, const Vec6*>> fields{
      {"IAE", &m.IAE},
      {"ITAE", &m.ITAE},
      {"ISE", &m.ISE},
      {"RMS_error", &m.RMS_error},
      {"max_abs_error_after_settling",
       m.reached_settling_time ? &m.max_abs_error_after_settling : nullptr},
      {"control_effort", &m.control_effort},
      {"tau_total_variation", &m.tau_total_variation},
      {"max_abs_tau", &m.max_abs_tau},
      {"fraction_at_limit", &m.fraction_at_limit},
      {"fdo_rms_error", m.fdo_rms_error ? &*m.fdo_rms_error : nullptr}};
  std::vector<MetricValue> table;
  for (const auto& [name, v] : fields)
    for (int i : result.dofs)
      table.push_back({name, std::string(kPoseNames[static_cast<size_t>(i)]), v ? (*v)[i] : kNan});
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

  // Every metric of every row as a number, parsed once (NaN where empty).
  const size_t metric_count = table.columns.size() - first_metric;
  std::vector<double> value(table.rows.size() * metric_count);
  std::vector<char> ok(table.rows.size()), present_value(metric_count, 0);
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const RunsTable::Row& row = table.rows[r];
    ok[r] = row.fields[status_column] == "ok";
    for (size_t m = 0; m < metric_count; ++m)
      value[r * metric_count + m] = parse_number(row.fields[first_metric + m]);
  }
  const auto at = [&](size_t r, size_t m) { return value[r * metric_count + m]; };

  // Rows by grid point, then by controller, as (run index, row) sorted by index (the pairs of
  // two controllers then line up).
  std::map<long, std::map<std::string, std::vector<std::pair<long, size_t>>>> groups;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const RunsTable::Row& row = table.rows[r];
    groups[static_cast<long>(parse_number(row.fields[grid_column]))][row.controller].push_back(
        {row.index, r});
  }
  std::vector<std::string> order = info.controllers;
  for (auto& [g, by_controller] : groups)
    for (auto& [name, rows] : by_controller) {
      std::sort(rows.begin(), rows.end());
      if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
    }

  const auto split_name = [&](size_t m) {
    const std::string& name_dof = table.columns[first_metric + m];
    const size_t cut = name_dof.rfind('_');
    return std::pair{name_dof.substr(0, cut), name_dof.substr(cut + 1)};
  };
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
    gp.controllers.reserve(present.size());
    for (const std::string& name : present) {
      ControllerSummary& cs = gp.controllers.emplace_back();
      cs.controller = name;
      const auto& rows = by_controller.at(name);
      cs.runs = rows.size();
      for (const auto& [index, r] : rows) cs.diverged += !ok[r];
      for (size_t m = 0; m < metric_count; ++m) {
        std::vector<double> x;
        bool applies = false;  // some row has a value (fdo_rms_error: only with an observer)
        for (const auto& [index, r] : rows) {
          applies = applies || !table.rows[r].fields[first_metric + m].empty();
          if (ok[r] && !std::isnan(at(r, m))) x.push_back(at(r, m));
        }
        if (!applies) continue;
        const auto [metric, dof] = split_name(m);
        cs.metrics.push_back({metric, dof, Summary{}});
        tasks.push_back(
            [&cs, k = cs.metrics.size() - 1, x = std::move(x), resamples, seed = info.seed] {
              cs.metrics[k].stats = summarize(x, resamples, seed);
            });
      }
    }
    for (size_t i = 0; i < present.size(); ++i)
      for (size_t j = i + 1; j < present.size(); ++j) {
        // The runs both controllers finished, joined on the run index.
        std::vector<std::pair<size_t, size_t>> pairs;
        const auto& rows_a = by_controller.at(present[i]);
        const auto& rows_b = by_controller.at(present[j]);
        for (size_t ia = 0, ib = 0; ia < rows_a.size() && ib < rows_b.size();) {
          if (rows_a[ia].first < rows_b[ib].first) {
            ++ia;
          } else if (rows_b[ib].first < rows_a[ia].first) {
            ++ib;
          } else {
            if (ok[rows_a[ia].second] && ok[rows_b[ib].second])
              pairs.push_back({rows_a[ia].second, rows_b[ib].second});
            ++ia, ++ib;
          }
        }
        for (size_t m = 0; m < metric_count; ++m) {
          std::vector<double> a, b;
          for (const auto& [ra, rb] : pairs) {
            if (std::isnan(at(ra, m)) || std::isnan(at(rb, m))) continue;
            a.push_back(at(ra, m));
            b.push_back(at(rb, m));
          }
          if (a.empty()) continue;
          const auto [metric, dof] = split_name(m);
          gp.comparisons.push_back({present[i], present[j], metric, dof, PairedComparison{}});
          tasks.push_back([&gp, k = gp.comparisons.size() - 1, a = std::move(a), b = std::move(b),
                           resamples, seed = info.seed] {
            gp.comparisons[k].paired = compare_paired(a, b, resamples, seed);
          });
        }
      }
  }
  // Slots are only filled in by the tasks (vectors no longer grow), so threads do not race.
  parallel_for(tasks.size(), jobs, [&](size_t i) { tasks[i](); });
  return summary;
}

std::string summary_json(const StudySummary& s) {
  ordered_json groups = ordered_json::array();
  for (const GridPointSummary& gp : s.grid_points) {
    ordered_json grid = ordered_json::object();
    for (const auto& [k, v] : gp.grid_values) grid[k] = v;
    ordered_json controllers = ordered_json::object();
    for (const ControllerSummary& c : gp.controllers) {
      ordered_json metrics = ordered_json::object();
      for (const MetricSummary& m : c.metrics) {
        const Summary& st = m.stats;
        metrics[m.metric][m.dof] = {
            {"n", st.n},
            {"mean", number_json(st.mean)},
            {"mean_ci95", {number_json(st.mean_ci.low), number_json(st.mean_ci.high)}},
            {"std", number_json(st.std)},
            {"median", number_json(st.median)},
            {"p5", number_json(st.p5)},
            {"p95", number_json(st.p95)},
            {"min", number_json(st.min)},
            {"max", number_json(st.max)}};
      }
      controllers[c.controller] = {
          {"runs", c.runs},
          {"diverged", c.diverged},
          {"divergence_rate",
           c.runs ? static_cast<double>(c.diverged) / static_cast<double>(c.runs) : 0.0},
          {"metrics", metrics}};
    }
    ordered_json comparisons = ordered_json::array();
    for (const ComparisonSummary& c : gp.comparisons) {
      const PairedComparison& p = c.paired;
      comparisons.push_back(
          {{"a", c.a},
           {"b", c.b},
           {"metric", c.metric},
           {"dof", c.dof},
           {"n", p.n},
           {"win_rate_a", number_json(p.win_rate)},
           {"median_difference", number_json(p.median_difference)},
           {"median_difference_ci95",
            {number_json(p.median_difference_ci.low), number_json(p.median_difference_ci.high)}},
           {"wilcoxon_p", number_json(p.wilcoxon_p)}});
    }
    groups.push_back({{"grid_point", gp.grid_point},
                      {"grid_values", grid},
                      {"controllers", controllers},
                      {"comparisons", comparisons}});
  }
  ordered_json root{
      {"uuvtrack_version", std::string(version())},
      {"rows", s.rows},
      {"rows_expected", s.rows_expected},
      {"complete", s.rows == s.rows_expected},
      {"bootstrap_resamples", s.resamples},
      {"bootstrap_seed", s.seed},
      {"definitions",
       "statistics over the runs that did not diverge; std with n - 1; percentiles by linear "
       "interpolation (numpy's default); CIs are 95 % percentile bootstraps; win_rate_a is the "
       "share of runs where a's value is lower, ties counting 1/2; median_difference is of "
       "a - b; wilcoxon_p is the two-sided signed-rank p-value (docs/studies.md)"},
      {"grid_points", groups}};
  return root.dump(2) + "\n";
}

std::string summary_markdown(const StudySummary& s) {
  std::string md = "# Study summary\n\n";
  md += fmt::format(
      "{} rows of {} expected{}. Statistics over the runs that did not diverge; 95 % CIs by "
      "percentile bootstrap ({} resamples, seed {}); percentiles by linear interpolation. "
      "Lower is better for every metric.\n",
      s.rows, s.rows_expected, s.rows == s.rows_expected ? "" : " (INCOMPLETE)", s.resamples,
      s.seed);
  for (const GridPointSummary& gp : s.grid_points) {
    if (s.grid_points.size() > 1 || !gp.grid_values.empty()) {
      std::string values;
      for (const auto& [k, v] : gp.grid_values)
        values += fmt::format("{}{} = {}", values.empty() ? "" : ", ", k, v);
      md +=
          fmt::format("\n## Grid point {}{}\n", gp.grid_point, values.empty() ? "" : ": " + values);
    }
    for (const ControllerSummary& c : gp.controllers) {
      md += fmt::format(
          "\n### {}: {} runs, {} diverged ({:.1f} %)\n\n", c.controller, c.runs, c.diverged,
          c.runs ? 100.0 * static_cast<double>(c.diverged) / static_cast<double>(c.runs) : 0.0);
      md += "| metric | DOF | n | mean | 95 % CI of mean | std | median | p5 | p95 | min | max |\n";
      md += "|---|---|---:|---:|---|---:|---:|---:|---:|---:|---:|\n";
      for (const MetricSummary& m : c.metrics) {
        const Summary& st = m.stats;
        md += fmt::format("| {} | {} | {} | {} | [{}, {}] | {} | {} | {} | {} | {} | {} |\n",
                          m.metric, m.dof, st.n, sig(st.mean), sig(st.mean_ci.low),
                          sig(st.mean_ci.high), sig(st.std), sig(st.median), sig(st.p5),
                          sig(st.p95), sig(st.min), sig(st.max));
      }
    }
    std::string last_pair;
    for (const ComparisonSummary& c : gp.comparisons) {
      const std::string pair = c.a + " vs " + c.b;
      if (pair != last_pair) {
        md += fmt::format(
            "\n### {} (paired, same draws; win rate: share of runs where {} is lower)\n\n"
            "| metric | DOF | n | win rate | median difference ({} - {}) | 95 % CI | Wilcoxon p |\n"
            "|---|---|---:|---:|---:|---|---:|\n",
            pair, c.a, c.a, c.b);
        last_pair = pair;
      }
      const PairedComparison& p = c.paired;
      md += fmt::format("| {} | {} | {} | {:.3f} | {} | [{}, {}] | {} |\n", c.metric, c.dof, p.n,
                        p.win_rate, sig(p.median_difference), sig(p.median_difference_ci.low),
                        sig(p.median_difference_ci.high), fmt::format("{:.3g}", p.wilcoxon_p));
    }
  }
  return md;
}

}  // namespace uuvtrack
