#include "uuvtrack/io/key_path.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/names.h"
#include "uuvtrack/io/scenario_loader.h"
#include "io/vehicle_loader.h"
#include "io/yaml_reading.h"

namespace uuvtrack {

namespace {

/// The path's text up to (not including) step `end`.
std::string prefix_text(const std::vector<KeyStep>& steps, size_t end) {
  std::string text;
  for (size_t i = 0; i < end; ++i) {
    if (steps[i].index >= 0)
      text += fmt::format("[{}]", steps[i].index);
    else
      text += (text.empty() ? "" : ".") + steps[i].key;
  }
  return text;
}

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

std::vector<std::string> map_keys(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (const auto& item : map)
    if (item.first.IsScalar()) keys.push_back(item.first.Scalar());
  return keys;
}

/// The keys the scenario loader accepts in the map reached by `steps[0, end)` (`nodes` are the
/// nodes along the way), for creating a missing last key. Empty: create nothing there. The
/// vehicle's keys are all required, so they always exist and are not listed.
std::vector<std::string> accepted_keys(const std::vector<KeyStep>& steps, size_t end,
                                       const std::vector<YAML::Node>& nodes) {
  // The shape of the prefix: keys, "[]" for indices, "*" for a controller's name.
  std::vector<std::string> shape;
  for (size_t i = 0; i < end; ++i) {
    if (steps[i].index >= 0)
      shape.push_back("[]");
    else if (i == 1 && steps[0].key == "controllers")
      shape.push_back("*");
    else
      shape.push_back(steps[i].key);
  }
  std::string s;
  for (const std::string& part : shape) s += (s.empty() || part == "[]" ? "" : ".") + part;
  if (s.empty())
    return {"name",      "description", "vehicle",  "simulation",  "initial", "reference",
            "disturbance", "actuator", "environment", "sensors", "seed", "controllers"};
  if (s == "simulation")
    return {"horizon", "plant_step", "control_period", "log_decimation", "settling_time"};
  if (s == "initial") return {"eta", "nu", "eta_d", "nu_d"};
  if (s == "reference") return {"tau_d", "vehicle"};
  if (s == "disturbance") return {"delta", "steps"};
  if (s == "disturbance.steps[]") return {"start", "end", "value"};
  if (s == "actuator") return {"tau_max", "delay"};
  if (s.ends_with(".cos") || s.ends_with(".cos2")) return {"a", "w", "phi"};
  if (shape.size() >= 2 && shape[0] == "controllers" && shape[1] == "*") {
    const YAML::Node body = nodes[2];
    std::string type = steps[1].key;
    if (body.IsMap() && body["type"] && body["type"].IsScalar()) type = body["type"].Scalar();
    const std::vector<ControllerGainSection> sections = controller_gain_sections(type);
    if (shape.size() == 2) {
      std::vector<std::string> keys{"type"};
      for (const ControllerGainSection& section : sections) keys.push_back(section.name);
      keys.push_back("model");
      return keys;
    }
    if (shape.size() == 3)
      for (const ControllerGainSection& section : sections)
        if (section.name == shape[2]) return section.keys;
  }
  return {};
}

/// A new controller's entry, controllers.<name> (a name the loader accepts): `--set
/// "controllers.pid={}"` adds a controller, its type its name, at the type's defaults.
bool is_new_controller_path(const std::vector<KeyStep>& steps, size_t end) {
  return end == 1 && steps[0].index < 0 && steps[0].key == "controllers" &&
         steps.size() > 1 && steps[1].index < 0 && is_identifier(steps[1].key);
}

/// A per-DOF gain: controllers.<name>.<section>.<gain>.
bool is_gain_path(const std::vector<KeyStep>& steps, size_t end) {
  return end == 4 && steps[0].key == "controllers" &&
         std::all_of(steps.begin(), steps.begin() + 4,
                     [](const KeyStep& s) { return s.index < 0; });
}

/// How many numbers a per-DOF gain holds in the scenario tree `root`: one per DOF of its
/// vehicle (inlined as a map in a self-contained tree, scenario_tree.h); the paper's five for
/// a tree without one (the built-in vehicle).
int gain_list_length(const YAML::Node& root) {
  const YAML::Node vehicle = root.IsMap() ? root["vehicle"] : YAML::Node();
  if (!vehicle || !vehicle.IsMap()) return DofSet::paper().size();
  return vehicle_dof_set(vehicle, "the scenario's vehicle").size();
}

/// Where a path leads: the node found, or where it stops.
struct Resolved {
  std::vector<YAML::Node> nodes;  // nodes[i] is reached by steps[0, i); nodes[0] is the root
  bool found = false;
  bool scalar_gain = false;  // the last step indexes a one-number gain (nodes.back() is it)
};

[[noreturn]] void fail_path(const std::string& where, const std::string& path,
                            const std::string& detail) {
  throw InputError(fmt::format("{}: key '{}': {}", where, path, detail));
}

/// Follows `steps`. With `create_last`, a missing last key that the loader accepts is not an
/// error (found stays false and nodes.back() is the map to create it in).
Resolved resolve(const YAML::Node& root, const std::vector<KeyStep>& steps, const std::string& path,
                 const std::string& where, bool create_last) {
  Resolved r;
  r.nodes.push_back(root);
  for (size_t i = 0; i < steps.size(); ++i) {
    const YAML::Node cur = r.nodes.back();
    const std::string at = prefix_text(steps, i);
    const std::string at_shown = at.empty() ? "the top level" : "'" + at + "'";
    const bool last = i + 1 == steps.size();
    if (steps[i].index < 0) {
      if (!cur.IsMap())
        fail_path(where, path,
                  fmt::format("{} is not a map of keys (it holds {})", at_shown,
                              yaml_reading::shown(cur)));
      const YAML::Node child = cur[steps[i].key];
      if (!child) {
        const std::vector<std::string> accepted = accepted_keys(steps, i, r.nodes);
        const bool acceptable =
            std::find(accepted.begin(), accepted.end(), steps[i].key) != accepted.end() ||
            is_new_controller_path(steps, i);
        if (last && create_last && acceptable) return r;
        std::string detail =
            fmt::format("no key '{}' in {}, the nearest existing prefix", steps[i].key, at_shown);
        const std::vector<std::string> keys = map_keys(cur);
        detail += keys.empty() ? " (an empty map)" : fmt::format(" (it has: {})", joined(keys));
        if (acceptable && !last)
          detail += fmt::format("; set '{}' as a whole first", prefix_text(steps, i + 1));
        std::vector<std::string> more;  // what could be created there
        for (const std::string& a : accepted)
          if (std::find(keys.begin(), keys.end(), a) == keys.end()) more.push_back(a);
        if (!acceptable && !more.empty())
          detail += fmt::format("; it may also have: {}", joined(more));
        fail_path(where, path, detail);
      }
      r.nodes.push_back(child);
    } else {
      const size_t index = static_cast<size_t>(steps[i].index);
      if (cur.IsScalar() && last && is_gain_path(steps, i)) {
        const int length = gain_list_length(root);
        if (index >= static_cast<size_t>(length))
          fail_path(where, path,
                    fmt::format("index {} is outside the per-DOF gain '{}' (a list of {}, one per "
                                "DOF of the vehicle)",
                                index, at, length));
        r.scalar_gain = true;
        r.found = true;
        return r;
      }
      if (!cur.IsSequence())
        fail_path(
            where, path,
            fmt::format("{} is not a list (it holds {})", at_shown, yaml_reading::shown(cur)));
      if (index >= cur.size())
        fail_path(where, path,
                  fmt::format("index {} is outside {}, a list of {}", index, at_shown, cur.size()));
      r.nodes.push_back(cur[index]);
    }
  }
  r.found = true;
  return r;
}

}  // namespace

std::vector<KeyStep> parse_key_path(const std::string& path, const std::string& where) {
  std::vector<KeyStep> steps;
  const auto bad = [&](const std::string& why) {
    throw InputError(fmt::format(
        "{}: key '{}': {}: expected a dotted path such as simulation.horizon, initial.eta[2] "
        "or disturbance.delta[0].cos.phi",
        where, path, why));
  };
  size_t i = 0;
  bool expect_key = true;
  while (i < path.size()) {
    if (expect_key) {
      size_t j = i;
      while (j < path.size() && path[j] != '.' && path[j] != '[') {
        if (path[j] == ']' || path[j] == '=' || std::isspace(static_cast<unsigned char>(path[j])))
          bad(fmt::format("unexpected '{}'", path[j]));
        ++j;
      }
      if (j == i) bad("an empty key");
      steps.push_back({path.substr(i, j - i), -1});
      i = j;
      expect_key = false;
    } else if (path[i] == '.') {
      ++i;
      expect_key = true;
      if (i == path.size()) bad("an empty key at the end");
    } else if (path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos) bad("an unclosed '['");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 6 ||
          !std::all_of(digits.begin(), digits.end(),
                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
        bad(fmt::format("index '[{}]' is not a whole number >= 0", digits));
      steps.push_back({"", std::stoi(digits)});
      i = close + 1;
    } else {
      bad(fmt::format("unexpected '{}' after '{}'", path[i], path.substr(0, i)));
    }
  }
  if (steps.empty()) bad("an empty path");
  return steps;
}

double key_number(const YAML::Node& root, const std::string& path, const std::string& where) {
  const std::vector<KeyStep> steps = parse_key_path(path, where);
  const Resolved r = resolve(root, steps, path, where, false);
  const YAML::Node node = r.nodes.back();
  if (!node.IsScalar())
    fail_path(where, path, fmt::format("holds {}, not a number", yaml_reading::shown(node)));
  return yaml_reading::number(yaml_reading::Where{where, path, false}, node);
}

bool has_key_number(const YAML::Node& root, const std::string& path) {
  try {
    key_number(root, path, "");
    return true;
  } catch (const InputError&) {
    return false;
  }
}

void set_key(YAML::Node root, const std::string& path, const YAML::Node& value,
             const std::string& where) {
  const std::vector<KeyStep> steps = parse_key_path(path, where);
  const Resolved r = resolve(root, steps, path, where, true);
  if (!r.found) {  // a missing last key the loader accepts: create it
    YAML::Node map = r.nodes.back();
    map[steps.back().key] = YAML::Clone(value);
    return;
  }
  if (r.scalar_gain) {
    YAML::Node section = r.nodes[r.nodes.size() - 2];
    const std::string gain = steps[steps.size() - 2].key;
    YAML::Node list(YAML::NodeType::Sequence);
    for (int k = 0; k < gain_list_length(root); ++k) list.push_back(YAML::Clone(r.nodes.back()));
    list.SetStyle(YAML::EmitterStyle::Flow);
    list[static_cast<size_t>(steps.back().index)] = YAML::Clone(value);
    section[gain] = list;
    return;
  }
  YAML::Node parent = r.nodes[r.nodes.size() - 2];
  if (steps.back().index >= 0)
    parent[static_cast<size_t>(steps.back().index)] = YAML::Clone(value);
  else
    parent[steps.back().key] = YAML::Clone(value);
}

std::pair<std::string, YAML::Node> parse_assignment(const std::string& assignment,
                                                    const std::string& where) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
    throw InputError(fmt::format(
        "{} '{}': expected KEY=VALUE, e.g. simulation.horizon=20 or initial.eta=[1,2,3,0,0]", where,
        assignment));
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  try {
    return {key, YAML::Load(text)};
  } catch (const YAML::ParserException& e) {
    throw InputError(
        fmt::format("{} '{}': value '{}' is not valid YAML: {}", where, assignment, text, e.msg));
  }
}

void apply_assignments(YAML::Node root, const std::vector<std::string>& assignments,
                       const std::string& where) {
  for (const std::string& a : assignments) {
    const auto [key, value] = parse_assignment(a, where);
    set_key(root, key, value, fmt::format("{} '{}'", where, a));
  }
}

}  // namespace uuvtrack
