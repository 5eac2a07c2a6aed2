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

/// The errors of one file, gathered so that one run reports them all (up to kMaxErrors), not
/// the first one per run. A loader runs each independent check (a key's type and range, an
/// unknown key) through `check`, keeps going, and calls throw_if_any at the end: one
/// InputError whose message holds one "file:line: key ..." line per error.
class ErrorList {
 public:
  /// The most errors one message lists; the rest are counted ("... and 3 more errors").
  static constexpr size_t kMaxErrors = 20;

  /// Runs `f`; an InputError it throws is kept (each line of its message an error) and false
  /// returned. Other exceptions pass.
  bool check(const std::function<void()>& f);
  /// Keeps an error (each line of `message` one error; a repeated line is kept once).
  void add(const std::string& message);
  bool empty() const { return messages_.empty(); }
  /// How many errors are kept (at most kMaxErrors).
  size_t size() const { return messages_.size() + more_; }
  /// Throws InputError with every error, one per line, when there is any.
  void throw_if_any() const;

 private:
  std::vector<std::string> messages_;
  size_t more_ = 0;  // errors beyond kMaxErrors
};

/// `message` with `suffix` appended to each of its lines (a message of an ErrorList holds one
/// error per line): "(vehicle of scenario.yaml:3)" names where each error's file was used.
std::string each_line_with(const std::string& message, const std::string& suffix);

using Check = std::function<bool(double)>;
extern const Check kAny;
extern const Check kPositive;
extern const Check kNonNegative;

/// A number that passes `ok`, else fail(w, node, expected).
double checked_number(const Where& w, const YAML::Node& node, const Check& ok,
                      const std::string& expected);

}  // namespace uuvtrack::yaml_reading
