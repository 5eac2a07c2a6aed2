#pragma once
// Checks of a parsed YAML document as a whole, before any key is read: what YAML itself
// forbids (a key twice in one map) and what no uuvtrack file needs (deep nesting, huge
// alias expansions, text that is not UTF-8). Private to the library (not installed).

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace uuvtrack::yaml_reading {

/// Lists and maps nested deeper than this are refused ("nested too deeply").
inline constexpr int kMaxNesting = 32;
/// Documents with more nodes than this (counting every use of an alias) are refused.
inline constexpr std::size_t kMaxNodes = 100000;

/// Whether `text` is valid UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
bool is_valid_utf8(const std::string& text);

/// Throws InputError "<origin>:<line>: ..." for the first of: a key that appears twice in
/// one map (naming both lines), nesting deeper than kMaxNesting, more than kMaxNodes nodes,
/// a key or value that is not valid UTF-8.
void check_document(const YAML::Node& root, const std::string& origin, bool lines = true);

/// YAML (or JSON) text as a node of any kind, checked by check_document: the one parse of
/// every file uuvtrack reads (scenarios, vehicles, studies). A syntax error is an InputError
/// "<origin>:<line>:<column>: YAML syntax error: ...".
YAML::Node parse_yaml_node(const std::string& text, const std::string& origin);

/// The message for a document nested beyond what the parser takes (yaml-cpp's own limit).
std::string nested_too_deeply(const std::string& where);

}  // namespace uuvtrack::yaml_reading
