#pragma once
#include <filesystem>
#include <string_view>

namespace uuvtrack {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a
/// reader never sees half a file. Throws std::runtime_error naming the path on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace uuvtrack
