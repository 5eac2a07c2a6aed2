#pragma once
// Reading YAML nodes with messages that name the file, the line, the key, the value and what
// was expected: the pieces every loader of the library shares (scenarios, vehicles, plant,
// studies). Private to the library (not installed).

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

namespace uuvtrack::yaml_reading {

/// Where we are in a file, for messages: "file:line: key 'a.b' ...".
struct Where {
  std::string file;
  std::string key;    // dotted path from the root, e.g. "controllers.bsmc.c1"
  bool lines = true;  // whether messages give line numbers (not for one-line texts)

  Where child(const std::string& name) const;
  Where index(size_t i) const;
};

/// "file:line" of the node (or "file" without line numbers).
std::string location(const Where& w, const YAML::Node& node);
/// The node's value as the user wrote it, shortened.
std::string shown(const YAML::Node& node);
/// Throws InputError "file:line: key 'k': value V: expected E".
[[noreturn]] void fail(const Where& w, const YAML::Node& node, const std::string& expected);
/// Throws InputError "file:line: key 'parent.name' is missing: expected E".
[[noreturn]] void fail_missing(const Where& parent, const YAML::Node& parent_node,
                               const std::string& name, const std::string& expected);
void require_map(const Where& w, const YAML::Node& node);
/// A map key, which must be a plain name (not a list or a map).
std::string key_name(const Where& w, const YAML::Node& key);
/// A text value (a scalar; numbers are taken as written).
std::string text_value(const Where& w, const YAML::Node& node);
/// Rejects keys outside `allowed` (typos must not be silently ignored).
void check_keys(const Where& w, const YAML::Node& node, const std::vector<std::string>& allowed);
/// A finite number, written as a number or a constant expression such as "0.2*pi".
double number(const Where& w, const YAML::Node& node);

using Check = std::function<bool(double)>;
extern const Check kAny;
extern const Check kPositive;
extern const Check kNonNegative;

/// A number that passes `ok`, else fail(w, node, expected).
double checked_number(const Where& w, const YAML::Node& node, const Check& ok,
                      const std::string& expected);

}  // namespace uuvtrack::yaml_reading
