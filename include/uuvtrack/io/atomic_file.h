#pragma once
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace uuvtrack {

/// A file or folder that could not be written (disk full, permissions, a file-size limit):
/// not bad input. The message names the file and the operating system's reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `content` to a new temporary file beside `path` (created exclusively: O_EXCL, so a
/// planted file or symlink of that name is never followed or overwritten), then renames it
/// over `path`, so a reader never sees half a file. Throws OutputError naming the file and
/// the OS error (e.g. "No space left on device") on failure, leaving no temporary file.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace uuvtrack
