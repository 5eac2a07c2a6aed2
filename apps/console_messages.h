#pragma once
// Errors and warnings on the console: one "error: " or "warning: " line per message line (an
// InputError of a file with several mistakes holds one "file:line: key ..." line for each).

#include <string>
#include <vector>

namespace uuvtrack::cli {

/// Prints each line of `message` to stderr as "<prefix>: <line>".
void print_lines(const std::string& prefix, const std::string& message);

/// Prints each warning to stderr as "warning: <text>".
void print_warnings(const std::vector<std::string>& warnings);

}  // namespace uuvtrack::cli
