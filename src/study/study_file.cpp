#include "uuvtrack/study/study_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/key_path.h"
#include "uuvtrack/core/random_streams.h"
#include "uuvtrack/io/scenario_tree.h"
#include "io/yaml_checks.h"
#include "io/yaml_reading.h"

namespace uuvtrack {

namespace {

using namespace yaml_reading;

using Kind = Variation::Kind;

// A truncated normal is drawn by rejection; an interval this improbable is refused at load.
constexpr double kMinTruncatedMass = 1e-6;
// Whole numbers in a study (runs, seed, linspace n) stay exact in a double.
constexpr double kMaxWhole = 9007199254740992.0;  // 2^53

struct KindInfo {
  const char* name;
  Kind kind;
  size_t count;  // numbers expected (0: a list of any length >= 1)
  const char* expected;
};

const std::vector<KindInfo> kKinds{
    {"values", Kind::Values, 0, "a non-empty list of numbers"},
    {"linspace", Kind::Linspace, 3, "[a, b, n]: n >= 1 evenly spaced values from a to b"},
    {"uniform", Kind::Uniform, 2, "[a, b] with a < b"},
    {"normal", Kind::Normal, 2, "[mean, sigma] with sigma > 0"},
    {"truncated_normal", Kind::TruncatedNormal, 4,
     "[mean, sigma, lo, hi] with sigma > 0 and lo < hi"},
    {"log_uniform", Kind::LogUniform, 2, "[a, b] with 0 < a < b"},
};

double whole_number(const Where& w, const YAML::Node& node, double min,
                    const std::string& expected) {
  const double v = number(w, node);
  if (v < min || v != std::floor(v) || v > kMaxWhole) fail(w, node, expected);
  return v;
}

/// P(lo <= X <= hi) for X ~ N(mean, sigma^2).
double normal_mass(double mean, double sigma, double lo, double hi) {
  const double s = sigma * std::sqrt(2.0);
  return 0.5 * (std::erfc((lo - mean) / s) - std::erfc((hi - mean) / s));
}

Variation variation(const Where& w, const YAML::Node& node, const YAML::Node& base_tree,
                    const std::string& file) {
  std::vector<std::string> allowed{"key", "relative"};
  for (const KindInfo& k : kKinds) allowed.push_back(k.name);
  check_keys(w, node, allowed);
  if (!node["key"]) fail_missing(w, node, "key", "the scenario key that varies, e.g. vehicle.m");
  Variation v;
  v.key = text_value(w.child("key"), node["key"]);
  v.line = node.Mark().line + 1;
  const KindInfo* info = nullptr;
  for (const KindInfo& k : kKinds) {
    if (!node[k.name]) continue;
    if (info)
      throw InputError(
          fmt::format("{}: key '{}': both '{}' and '{}': expected exactly one of "
                      "values, linspace, uniform, normal, truncated_normal, "
                      "log_uniform",
                      location(w, node), w.key, info->name, k.name));
    info = &k;
  }
  if (!info)
    throw InputError(fmt::format(
        "{}: key '{}': no variation: expected one of values, linspace, uniform, normal, "
        "truncated_normal, log_uniform",
        location(w, node), w.key));
  v.kind = info->kind;
  const Where wk = w.child(info->name);
  const YAML::Node list = node[info->name];
  if (!list.IsSequence() || list.size() == 0 || (info->count && list.size() != info->count))
    fail(wk, list, info->expected);
  for (size_t i = 0; i < list.size(); ++i) v.parameters.push_back(number(wk.index(i), list[i]));
  const std::vector<double>& p = v.parameters;
  switch (v.kind) {
    case Kind::Values:
      v.values = p;
      break;
    case Kind::Linspace: {
      const double n = whole_number(wk.index(2), list[2], 1, "a whole number of values >= 1");
      if (n > kMaxStudyRows)  // before the values are made
        fail(wk.index(2), list[2],
             fmt::format("at most {:.0f} values (a study has at most {:.0f} rows)", kMaxStudyRows,
                         kMaxStudyRows));
      for (long k = 0; k < static_cast<long>(n); ++k)
        v.values.push_back(n == 1 ? p[0] : p[0] + (p[1] - p[0]) * static_cast<double>(k) / (n - 1));
      if (n > 1) v.values.back() = p[1];  // exactly b
      break;
    }
    case Kind::Uniform:
      if (!(p[0] < p[1])) fail(wk, list, info->expected);
      break;
    case Kind::Normal:
      if (!(p[1] > 0)) fail(wk, list, info->expected);
      break;
    case Kind::TruncatedNormal:
      if (!(p[1] > 0) || !(p[2] < p[3])) fail(wk, list, info->expected);
      if (normal_mass(p[0], p[1], p[2], p[3]) < kMinTruncatedMass)
        fail(wk, list,
             fmt::format("an interval [lo, hi] the normal distribution reaches (probability "
                         "{:.2g} < {})",
                         normal_mass(p[0], p[1], p[2], p[3]), kMinTruncatedMass));
      break;
    case Kind::LogUniform:
      if (!(p[0] > 0 && p[0] < p[1])) fail(wk, list, info->expected);
      break;
  }
  if (node["relative"]) {
    const Where wr = w.child("relative");
    try {
      v.relative = node["relative"].as<bool>();
    } catch (const YAML::Exception&) {
      fail(wr, node["relative"], "true or false");
    }
  }
  // The key must lead somewhere in the scenario: a number for relative variation (its base),
  // a settable place otherwise.
  const std::string where = fmt::format("{}:{}: {}", file, v.line, w.child("key").key);
  if (v.relative) {
    v.base = key_number(base_tree, v.key, where);
  } else {
    YAML::Node trial = YAML::Clone(base_tree);
    set_key(trial, v.key, YAML::Node(0.0), where);
  }
  return v;
}

std::string format_value(double v) { return fmt::format("{}", v); }

/// The grid coordinate of each grid axis for grid point g (the last axis fastest).
std::vector<size_t> grid_coordinates(const Study& study, long g) {
  std::vector<size_t> coordinate(study.vary.size(), 0);
  for (size_t k = study.vary.size(); k-- > 0;) {
    const Variation& v = study.vary[k];
    if (!v.is_grid()) continue;
    const long n = static_cast<long>(v.values.size());
    coordinate[k] = static_cast<size_t>(g % n);
    g /= n;
  }
  return coordinate;
}

double draw(const Variation& v, std::mt19937_64& rng) {
  const std::vector<double>& p = v.parameters;
  switch (v.kind) {
    case Kind::Uniform:
      return std::uniform_real_distribution<double>(p[0], p[1])(rng);
    case Kind::Normal:
      return std::normal_distribution<double>(p[0], p[1])(rng);
    case Kind::TruncatedNormal: {
      std::normal_distribution<double> normal(p[0], p[1]);
      for (;;) {  // the interval's mass is >= kMinTruncatedMass (checked at load)
        const double x = normal(rng);
        if (x >= p[2] && x <= p[3]) return x;
      }
    }
    case Kind::LogUniform:
      return std::exp(std::uniform_real_distribution<double>(std::log(p[0]), std::log(p[1]))(rng));
    case Kind::Values:
    case Kind::Linspace:
      break;
  }
  return 0.0;
}

}  // namespace

long Study::grid_points() const {
  long n = 1;
  for (const Variation& v : vary)
    if (v.is_grid()) n *= static_cast<long>(v.values.size());
  return n;
}

long Study::run_count() const { return grid_points() * runs; }

bool Study::varies_plant() const {
  return std::any_of(vary.begin(), vary.end(),
                     [](const Variation& v) { return v.key.starts_with("vehicle."); });
}

Study load_study_text(const std::string& text, const std::string& origin,
                      const std::filesystem::path& base_dir, const StudyOverrides& overrides,
                      const FileReader& reader) {
  // The scenario file's own parse: duplicate keys, nesting, UTF-8, the same messages.
  const YAML::Node root = parse_yaml_node(text, origin);
  const Where w{origin, ""};
  if (!root.IsMap())
    throw InputError(
        fmt::format("{}: expected a YAML map of keys (scenario, runs, seed, vary)", origin));
  check_keys(w, root, {"name", "description", "scenario", "controllers", "runs", "seed", "vary"});
  Study s;
  s.file = origin;
  s.source_text = text;
  s.assignments = overrides.assignments;

  if (!root["scenario"])
    fail_missing(w, root, "scenario", "the scenario file, relative to the study file");
  const std::string scenario = text_value(w.child("scenario"), root["scenario"]);
  s.scenario_file = (base_dir / scenario).lexically_normal();
  std::optional<std::string> scenario_text = reader(s.scenario_file);
  if (!scenario_text)
    fail(w.child("scenario"), root["scenario"],
         fmt::format("a readable scenario file (cannot read {})", s.scenario_file.string()));
  // Validated as written first, so that messages give the scenario file's own lines.
  const Scenario base = load_scenario_text(*scenario_text, s.scenario_file.string(),
                                           s.scenario_file.parent_path(), reader);
  s.dofs = base.dofs();
  s.warnings = base.warnings;
  s.base_tree = self_contained_scenario_tree(*scenario_text, s.scenario_file.string(),
                                             s.scenario_file.parent_path(), reader);
  if (!s.assignments.empty()) {
    apply_assignments(s.base_tree, s.assignments,
                      fmt::format("--set (scenario {})", s.scenario_file.string()));
    inline_vehicle_file(s.base_tree, s.scenario_file.string() + " (with --set)",
                        s.scenario_file.parent_path(), reader);
    scenario_from_tree(s.base_tree, s.scenario_file.string() + " (with --set)");
  }

  // Controllers: the study's subset (or the command line's), else all, in order.
  if (!overrides.controllers.empty()) {
    s.controllers = overrides.controllers;
  } else if (const YAML::Node list = root["controllers"]) {
    const Where wc = w.child("controllers");
    if (!list.IsSequence() || list.size() == 0)
      fail(wc, list, "a list of the scenario's controller names");
    for (size_t i = 0; i < list.size(); ++i)
      s.controllers.push_back(text_value(wc.index(i), list[i]));
  } else {
    for (const ControllerConfig& c : base.controllers) s.controllers.push_back(c.name);
  }
  std::string known;
  for (const ControllerConfig& c : base.controllers) known += (known.empty() ? "" : ", ") + c.name;
  for (size_t i = 0; i < s.controllers.size(); ++i) {
    const std::string& name = s.controllers[i];
    const std::string label = overrides.controllers.empty()
                                  ? fmt::format("{}: key 'controllers[{}]'", origin, i)
                                  : fmt::format("--controller '{}'", name);
    if (!base.find_controller(name))
      throw InputError(fmt::format("{}: no controller '{}' in {}: expected one of: {}", label, name,
                                   s.scenario_file.string(), known));
    if (std::count(s.controllers.begin(), s.controllers.end(), name) > 1)
      throw InputError(fmt::format("{}: controller '{}' named more than once", label, name));
  }

  if (root["runs"])
    s.runs = static_cast<long>(
        whole_number(w.child("runs"), root["runs"], 1, "a whole number of runs >= 1"));
  if (overrides.runs > 0) s.runs = overrides.runs;
  if (root["seed"])
    s.seed = static_cast<std::uint64_t>(
        whole_number(w.child("seed"), root["seed"], 0, "a whole number >= 0 (below 2^53)"));
  if (overrides.has_seed) s.seed = overrides.seed;

  if (const YAML::Node vary = root["vary"]) {
    const Where wv = w.child("vary");
    if (!vary.IsSequence()) fail(wv, vary, "a list of {key, values | linspace | uniform | ...}");
    for (size_t i = 0; i < vary.size(); ++i) {
      s.vary.push_back(variation(wv.index(i), vary[i], s.base_tree, origin));
      for (size_t j = 0; j < i; ++j)
        if (s.vary[j].key == s.vary[i].key)
          fail(wv.index(i).child("key"), vary[i]["key"],
               fmt::format("a key not varied already (vary[{}] varies it)", j));
    }
  }
  // The size, in doubles (a product of grid axes may not fit a long), before any run is made.
  double grid = 1;
  for (const Variation& v : s.vary)
    if (v.is_grid()) grid *= static_cast<double>(v.values.size());
  const double total = grid * static_cast<double>(s.runs);
  const double rows = total * static_cast<double>(s.controllers.size());
  if (rows > kMaxStudyRows)
    throw InputError(fmt::format(
        "{}: {:.0f} rows ({:.0f} runs = {:.0f} grid points x {} {}, x {} controllers): expected "
        "at most {:.0f} rows (the summary reads every row: about {:.3g} GB for these, {:.3g} GB "
        "at the limit); use fewer runs, grid values or controllers, or split the study into "
        "several files",
        origin, rows, total, grid, overrides.runs > 0 ? "--runs" : "runs:", s.runs,
        s.controllers.size(), kMaxStudyRows, rows * kStudyBytesPerRow / 1e9,
        kMaxStudyRows * kStudyBytesPerRow / 1e9));
  // The first run's scenario must load (a varied key of the wrong kind shows here).
  study_run_scenario(s, study_run(s, 0));
  return s;
}

Study load_study_file(const std::filesystem::path& path, const StudyOverrides& overrides) {
  std::optional<std::string> text = read_text_file(path);
  std::error_code ec;
  if (!text || std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format(
        "{}: cannot read the study file: {}", path.string(),
        std::filesystem::exists(path, ec) ? "unreadable or a directory" : "no such file"));
  return load_study_text(*text, path.string(), path.parent_path(), overrides);
}

StudyRun study_run(const Study& study, long index) {
  StudyRun r;
  r.index = index;
  r.grid_point = index / study.runs;
  r.draw = index % study.runs;
  const std::vector<size_t> coordinate = grid_coordinates(study, r.grid_point);
  std::mt19937_64 rng =
      random_stream(study.seed, static_cast<std::uint64_t>(index), RandomStream::StudyDraw);
  for (size_t k = 0; k < study.vary.size(); ++k) {
    const Variation& v = study.vary[k];
    double x = v.is_grid() ? v.values[coordinate[k]] : draw(v, rng);
    if (v.relative) x *= v.base;
    r.values.push_back(x);
  }
  return r;
}

YAML::Node study_run_tree(const Study& study, const StudyRun& run) {
  YAML::Node tree = YAML::Clone(study.base_tree);
  if (study.varies_plant()) {
    // The controllers keep the base vehicle as their model; only the plant is varied below.
    YAML::Node controllers = tree["controllers"];
    for (const std::string& name : study.controllers) {
      if (!study.base_tree["controllers"][name]) continue;  // an extra controller (study_runner.h)
      YAML::Node body = controllers[name];
      if (!body.IsMap()) body = YAML::Node(YAML::NodeType::Map);
      if (!body["model"]) {
        YAML::Node model(YAML::NodeType::Map);
        model["vehicle"] = YAML::Clone(study.base_tree["vehicle"]);
        body["model"] = model;
      }
      controllers[name] = body;
    }
    // The desired trajectory is the task, not the plant: an Eq. 11 reference keeps the base
    // vehicle as the model tau_d drives (docs/studies.md).
    YAML::Node reference = tree["reference"];
    if (reference.IsMap() && reference["tau_d"] && !reference["vehicle"])
      reference["vehicle"] = YAML::Clone(study.base_tree["vehicle"]);
  }
  set_run_values(study, run, tree);
  return tree;
}

void set_run_values(const Study& study, const StudyRun& run, YAML::Node tree) {
  for (size_t k = 0; k < study.vary.size(); ++k)
    set_key(tree, study.vary[k].key, YAML::Node(format_value(run.values[k])),
            fmt::format("{}:{}: vary[{}]", study.file, study.vary[k].line, k));
}

Scenario study_run_scenario(const Study& study, const StudyRun& run) {
  return study_run_scenario(study, run, study_run_tree(study, run));
}

Scenario study_run_scenario(const Study& study, const StudyRun& run, YAML::Node tree) {
  if (!kLoaderAcceptsControllerModel)
    for (auto item : tree["controllers"])
      if (item.second.IsMap()) item.second.remove("model");
  const std::string origin = fmt::format("{} run {}", study.file, run.index);
  Scenario s;
  try {
    s = scenario_from_tree_without_text(tree, origin);  // a run's scenario is not written
  } catch (const InputError& e) {
    std::string values;  // what this run set, to find the value the scenario refuses
    for (size_t k = 0; k < study.vary.size(); ++k)
      values += fmt::format("{}{} = {}", k ? ", " : "", study.vary[k].key, run.values[k]);
    throw InputError(each_line_with(e.what(), fmt::format(" (the run's values: {})", values)));
  }
  std::vector<ControllerConfig> selected;  // (a name not in the scenario is an extra controller)
  for (const std::string& name : study.controllers)
    if (const ControllerConfig* c = s.find_controller(name)) selected.push_back(*c);
  s.controllers = std::move(selected);
  return s;
}

}  // namespace uuvtrack
