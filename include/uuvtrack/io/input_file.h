#pragma once
/// Reading an input file (scenario, vehicle) so that a careless or hostile path cannot hang
/// or exhaust the program: only regular files are read (a FIFO, a device such as /dev/zero,
/// a socket or a directory is refused at once, naming the path), and only up to a size limit.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace uuvtrack {

/// The largest input file read, bytes (16 MiB: a scenario or vehicle file is a few kB).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{16} << 20;

/// The text of the regular file at `path`; nullopt when it does not exist or cannot be
/// opened (permissions). Throws InputError "<path>: cannot read the <what>: ..." when it is
/// not a regular file (checked on the opened file, without blocking on a FIFO) or is larger
/// than `limit` bytes (at most limit + 1 bytes are read).
std::optional<std::string> read_regular_file(const std::filesystem::path& path,
                                             const std::string& what,
                                             std::size_t limit = kMaxInputFileBytes);

/// Refuses at once, without opening it, a `path` that exists and is not a regular file or is
/// larger than `limit`: InputError "<path>: cannot read the <what>: it is a FIFO ...". A path
/// that does not exist passes (the reader says so, or finds it elsewhere: built-in files).
void check_input_path(const std::filesystem::path& path, const std::string& what,
                      std::size_t limit = kMaxInputFileBytes);

}  // namespace uuvtrack
