#include "uuvtrack/core/names.h"

#include <fmt/format.h>

#include <stdexcept>

namespace uuvtrack {

namespace {

bool alnum(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
}

}  // namespace

bool is_identifier(std::string_view name) {
  if (name.empty() || name.size() > kMaxNameLength || !alnum(name.front())) return false;
  for (const char c : name)
    if (!alnum(c) && c != '.' && c != '_' && c != '-') return false;
  return true;
}

std::string quoted_for_message(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f && c != '\\')
      out += c;
    else if (c == '\\')
      out += "\\\\";
    else
      out += fmt::format("\\x{:02x}", u);
  }
  return out + "'";
}

void require_identifier(std::string_view name, const std::string& what) {
  if (!is_identifier(name))
    throw std::invalid_argument(
        fmt::format("{} {}: expected {}", what, quoted_for_message(name), kIdentifierRule));
}

}  // namespace uuvtrack
