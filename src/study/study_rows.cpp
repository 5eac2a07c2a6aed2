#include "uuvtrack/study/study_rows.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

#include "uuvtrack/core/input_error.h"

namespace uuvtrack {

namespace {

/// The field as a number; nullopt when it is not one in full.
std::optional<double> number_field(const std::string& s) {
  double x = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return x;
}

/// Whether a drawn value read back is the one the study gives (the text is written in
/// shortest round-trip form, so it reads back exactly).
bool same_value(const std::string& field, double expected) {
  const std::optional<double> x = number_field(field);
  if (std::isnan(expected)) return field.empty();
  return x && *x == expected;
}

Variation::Kind kind_from_name(const std::string& name, const std::string& origin) {
  const std::pair<const char*, Variation::Kind> kinds[] = {
      {"values", Variation::Kind::Values},   {"linspace", Variation::Kind::Linspace},
      {"uniform", Variation::Kind::Uniform}, {"normal", Variation::Kind::Normal},
      {"truncated_normal", Variation::Kind::TruncatedNormal}, {"log_uniform", Variation::Kind::LogUniform}};
  for (const auto& [n, k] : kinds)
    if (name == n) return k;
  throw InputError(fmt::format("{}: vary: unknown kind '{}'", origin, name));
}

}  // namespace

void check_study_rows(const RunsTable& table, const Study& study, const std::string& origin) {
  // The header: index, grid_point, the varied keys, controller, status, diverged_at_s, ...
  std::vector<std::string> lead{"index", "grid_point"};
  for (const Variation& v : study.vary) lead.push_back(v.key);
  for (const char* c : {"controller", "status", "diverged_at_s"}) lead.push_back(c);
  if (table.columns.size() < lead.size() ||
      !std::equal(lead.begin(), lead.end(), table.columns.begin()))
    throw InputError(fmt::format(
        "{}:1: the header is not this study's: expected it to start with {}", origin,
        fmt::format("{}", fmt::join(lead, ","))));
  const size_t values_at = 2, controller_at = 2 + study.vary.size();
  const long run_count = study.run_count();
  std::set<std::pair<long, std::string>> seen;
  for (const RunsTable::Row& row : table.rows) {
    const auto bad = [&](const std::string& why) {
      return InputError(fmt::format("{}:{}: {}", origin, row.line_number, why));
    };
    if (row.index < 0 || row.index >= run_count)
      throw bad(fmt::format("run index {} is not in the study (expected 0 to {})", row.index,
                            run_count - 1));
    if (std::find(study.controllers.begin(), study.controllers.end(), row.controller) ==
        study.controllers.end())
      throw bad(fmt::format("controller '{}' is not one of the study's ({})", row.controller,
                            fmt::format("{}", fmt::join(study.controllers, ", "))));
    if (!seen.insert({row.index, row.controller}).second)
      throw bad(fmt::format("a second row for run {} of '{}' (each run has one row per "
                            "controller)",
                            row.index, row.controller));
    const StudyRun run = study_run(study, row.index);
    if (row.fields[1] != fmt::format("{}", run.grid_point))
      throw bad(fmt::format("grid_point '{}': run {} is at grid point {}", row.fields[1],
                            row.index, run.grid_point));
    for (size_t k = 0; k < study.vary.size(); ++k)
      if (!same_value(row.fields[values_at + k], run.values[k]))
        throw bad(fmt::format("{} '{}': not the value run {} draws ({}): the row was not "
                              "written by this study",
                              study.vary[k].key, row.fields[values_at + k], row.index,
                              run.values[k]));
    const std::string& status = row.fields[controller_at + 1];
    if (status != "ok" && status != "diverged")
      throw bad(fmt::format("status '{}': expected ok or diverged", status));
    for (size_t c = controller_at + 2; c < row.fields.size(); ++c)
      if (!row.fields[c].empty() && !number_field(row.fields[c]))
        throw bad(fmt::format("{} '{}': expected a number or nothing", table.columns[c],
                              row.fields[c]));
  }
}

Study study_rows_from_json(const std::string& text, const std::string& origin) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    Study s;
    s.file = origin;
    s.runs = j.at("runs").get<long>();
    s.seed = j.at("seed").get<std::uint64_t>();
    s.controllers = j.at("controllers").get<std::vector<std::string>>();
    for (const nlohmann::json& e : j.at("vary")) {
      Variation v;
      v.key = e.at("key").get<std::string>();
      v.kind = kind_from_name(e.at("kind").get<std::string>(), origin);
      v.parameters = e.at("parameters").get<std::vector<double>>();
      if (v.is_grid()) v.values = e.at("values").get<std::vector<double>>();
      v.relative = e.at("relative").get<bool>();
      if (v.relative) v.base = e.at("base").get<double>();
      if (v.is_grid() && v.values.empty())
        throw InputError(fmt::format("{}: vary: '{}' has no values", origin, v.key));
      s.vary.push_back(std::move(v));
    }
    if (s.runs < 1) throw InputError(fmt::format("{}: runs {}: expected >= 1", origin, s.runs));
    if (j.at("run_count").get<long>() != s.run_count())
      throw InputError(fmt::format("{}: run_count {} is not grid points x runs ({})", origin,
                                   j.at("run_count").get<long>(), s.run_count()));
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a study.json written by uuvtrack: {}", origin, e.what()));
  }
}

}  // namespace uuvtrack
