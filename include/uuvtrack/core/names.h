#pragma once
/// Names that become file names or lines of files (controller names, a scenario's `name:`):
/// identifiers, so that a shared scenario file cannot write outside the output folder
/// ("../../x", "/abs/path"), cut a file name short (a NUL), inject lines into a CSV header
/// (a newline) or write a hidden file (an empty name).

#include <string>
#include <string_view>

namespace uuvtrack {

/// The longest name accepted, characters.
inline constexpr std::size_t kMaxNameLength = 64;

/// The rule in words, for messages: what is_identifier accepts.
inline constexpr const char* kIdentifierRule =
    "a name of 1 to 64 characters from A-Z a-z 0-9 . _ -, starting with a letter or a digit";

/// Whether `name` matches [A-Za-z0-9][A-Za-z0-9._-]{0,63}.
bool is_identifier(std::string_view name);

/// `text` quoted for a message, with every byte outside printable ASCII written as \xNN
/// (a newline or a NUL in a name is shown, not acted upon).
std::string quoted_for_message(std::string_view text);

/// Throws std::invalid_argument "<what> 'NAME': expected <rule>" unless is_identifier(name):
/// the last check of a writer before a name becomes a file name.
void require_identifier(std::string_view name, const std::string& what);

}  // namespace uuvtrack
