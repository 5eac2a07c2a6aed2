#include "console_messages.h"

#include <fmt/format.h>

#include <cstdio>

namespace uuvtrack::cli {

void print_lines(const std::string& prefix, const std::string& message) {
  size_t start = 0;
  do {
    const size_t end = std::min(message.find('\n', start), message.size());
    fmt::print(stderr, "{}: {}\n", prefix, message.substr(start, end - start));
    start = end + 1;
  } while (start < message.size());
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) print_lines("warning", w);
}

}  // namespace uuvtrack::cli
