#include "io/yaml_reading.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/signal.h"

namespace uuvtrack::yaml_reading {

Where Where::child(const std::string& name) const {
  return {file, key.empty() ? name : key + "." + name, lines};
}

Where Where::index(size_t i) const { return {file, fmt::format("{}[{}]", key, i), lines}; }

std::string location(const Where& w, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (w.lines && mark.line >= 0) return fmt::format("{}:{}", w.file, mark.line + 1);
  return w.file;
}

/// The node's value as the user wrote it, shortened.
std::string shown(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(nothing)";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  std::string text = YAML::Dump(node);
  std::replace(text.begin(), text.end(), '\n', ' ');
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return node.IsSequence() ? "a list " + text : "a map " + text;
}

[[noreturn]] void fail(const Where& w, const YAML::Node& node, const std::string& expected) {
  throw InputError(fmt::format("{}: key '{}': value {}: expected {}", location(w, node), w.key,
                               shown(node), expected));
}

[[noreturn]] void fail_missing(const Where& parent, const YAML::Node& parent_node,
                               const std::string& name, const std::string& expected) {
  const Where w = parent.child(name);
  throw InputError(fmt::format("{}: key '{}' is missing: expected {}",
                               location(parent, parent_node), w.key, expected));
}

void require_map(const Where& w, const YAML::Node& node) {
  if (!node.IsMap()) fail(w, node, "a map of keys");
}

/// A map key, which must be a plain name (not a list or a map).
std::string key_name(const Where& w, const YAML::Node& key) {
  if (!key.IsScalar())
    throw InputError(fmt::format("{}: under '{}': key {}: expected a plain name", location(w, key),
                                 w.key.empty() ? "(top level)" : w.key, shown(key)));
  return key.Scalar();
}

/// A text value (a scalar; numbers are taken as written).
std::string text_value(const Where& w, const YAML::Node& node) {
  if (!node.IsScalar()) fail(w, node, "a text");
  return node.Scalar();
}

namespace {

/// The edit distance between a and b, ignoring case (insertions, deletions, substitutions and
/// swaps of neighbours each count 1).
size_t edit_distance(const std::string& a, const std::string& b) {
  const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

/// The allowed key nearest to a mistyped `key` ("horzion" -> "horizon"), or "" when none is
/// near: at most one edit in four characters, and a single nearest one.
std::string nearest_key(const std::string& key, const std::vector<std::string>& allowed) {
  if (key.size() > 64) return "";  // not a typo of a key, and not worth the table
  std::string best;
  size_t best_distance = std::max<size_t>(1, key.size() / 4) + 1;
  bool tie = false;
  for (const std::string& a : allowed) {
    const size_t d = edit_distance(key, a);
    if (d < best_distance) {
      best = a;
      best_distance = d;
      tie = false;
    } else if (d == best_distance && !best.empty()) {
      tie = true;
    }
  }
  return tie ? "" : best;
}

}  // namespace

/// Rejects keys outside `allowed` (typos must not be silently ignored), naming the nearest
/// allowed key when there is one.
void check_keys(const Where& w, const YAML::Node& node, const std::vector<std::string>& allowed) {
  require_map(w, node);
  ErrorList errors;  // every unknown key of the map, not the first only
  for (const auto& item : node) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : shown(item.first);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const std::string near = item.first.IsScalar() ? nearest_key(key, allowed) : "";
      errors.add(fmt::format("{}: unknown key '{}': {}expected one of: {}",
                             location(w, item.first), w.child(key).key,
                             near.empty() ? "" : fmt::format("did you mean '{}'? ", near), list));
    }
  }
  errors.throw_if_any();
}

/// A finite number, written as a number or a constant expression such as "0.2*pi".
double number(const Where& w, const YAML::Node& node) {
  if (!node.IsScalar()) fail(w, node, "a number");
  const std::string& written = node.Scalar();
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    // A literal beyond the double range (1e999) is a number, just not a finite one.
    char* end = nullptr;
    const double literal = std::strtod(written.c_str(), &end);
    if (end != written.c_str() && *end == '\0' && !std::isfinite(literal))
      fail(w, node, "a finite number");
    try {
      value = evaluate_constant(written);
    } catch (const std::invalid_argument&) {
      fail(w, node, "a number (or a constant expression such as 0.2*pi)");
    }
  }
  if (!std::isfinite(value)) fail(w, node, "a finite number");
  return value;
}

bool ErrorList::check(const std::function<void()>& f) {
  try {
    f();
    return true;
  } catch (const InputError& e) {
    add(e.what());
    return false;
  }
}

void ErrorList::add(const std::string& message) {
  size_t start = 0;
  while (start <= message.size()) {
    size_t end = message.find('\n', start);
    if (end == std::string::npos) end = message.size();
    const std::string line = message.substr(start, end - start);
    start = end + 1;
    if (line.empty() || std::find(messages_.begin(), messages_.end(), line) != messages_.end())
      continue;
    if (line.starts_with("... and ") && line.ends_with(" more errors")) {  // a nested list's count
      more_ += std::strtoul(line.c_str() + 8, nullptr, 10);
      continue;
    }
    if (messages_.size() < kMaxErrors)
      messages_.push_back(line);
    else
      ++more_;
  }
}

namespace {

/// The "file" and line of a message "file:line: ...", or (message, 0) without a line.
std::pair<std::string, long> file_and_line(const std::string& message) {
  for (size_t colon = message.find(':'); colon != std::string::npos;
       colon = message.find(':', colon + 1)) {
    size_t end = colon + 1;
    while (end < message.size() && std::isdigit(static_cast<unsigned char>(message[end]))) ++end;
    if (end > colon + 1 && end < message.size() && message[end] == ':')
      return {message.substr(0, colon), std::strtol(message.c_str() + colon + 1, nullptr, 10)};
  }
  return {message, 0};
}

}  // namespace

void ErrorList::throw_if_any() const {
  if (messages_.empty()) return;
  // In the order of the file's lines, each file where it first appears (checks run key by key,
  // not line by line); messages without a line keep their place after their file's.
  std::vector<std::string> ordered = messages_;
  std::vector<std::string> files;
  for (const std::string& m : ordered) {
    const std::string file = file_and_line(m).first;
    if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
  }
  const auto rank = [&](const std::string& m) {
    const auto [file, line] = file_and_line(m);
    return std::pair{std::find(files.begin(), files.end(), file) - files.begin(), line};
  };
  std::stable_sort(ordered.begin(), ordered.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  std::string text;
  for (const std::string& m : ordered) text += (text.empty() ? "" : "\n") + m;
  if (more_ > 0) text += fmt::format("\n... and {} more errors", more_);
  throw InputError(text);
}

std::string each_line_with(const std::string& message, const std::string& suffix) {
  std::string out;
  size_t start = 0;
  while (start <= message.size()) {
    size_t end = message.find('\n', start);
    if (end == std::string::npos) end = message.size();
    const std::string line = message.substr(start, end - start);
    out += (out.empty() ? "" : "\n") + line + (line.starts_with("... and ") ? "" : suffix);
    start = end + 1;
  }
  return out;
}

const Check kAny = [](double) { return true; };
const Check kPositive = [](double v) { return v > 0; };
const Check kNonNegative = [](double v) { return v >= 0; };

double checked_number(const Where& w, const YAML::Node& node, const Check& ok,
                      const std::string& expected) {
  const double v = number(w, node);
  if (!ok(v)) fail(w, node, expected);
  return v;
}

}  // namespace uuvtrack::yaml_reading
