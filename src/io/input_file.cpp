#include "uuvtrack/io/input_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "uuvtrack/core/input_error.h"
#include "io/read_input.h"

namespace uuvtrack {

namespace {

/// What kind of file `mode` is, in words, for "it is a FIFO" and the like.
const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe), not a regular file";
  if (S_ISCHR(mode)) return "a character device, not a regular file";
  if (S_ISBLK(mode)) return "a block device, not a regular file";
  if (S_ISSOCK(mode)) return "a socket, not a regular file";
  return "not a regular file";
}

/// Closes the descriptor on every path out.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

[[noreturn]] void fail_size(const std::filesystem::path& path, const std::string& what,
                            std::size_t limit) {
  throw InputError(fmt::format("{}: cannot read the {}: it is larger than {} MiB", path.string(),
                               what, limit >> 20));
}

}  // namespace

void check_input_path(const std::filesystem::path& path, const std::string& what,
                      std::size_t limit) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;
  if (!S_ISREG(st.st_mode))
    throw InputError(
        fmt::format("{}: cannot read the {}: it is {}", path.string(), what, kind_of(st.st_mode)));
  if (static_cast<unsigned long long>(st.st_size) > limit) fail_size(path, what, limit);
}

std::optional<std::string> read_regular_file(const std::filesystem::path& path,
                                             const std::string& what, std::size_t limit) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer forever. It has
  // no effect on reading a regular file, the only kind read below.
  const Fd file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) {
    if (errno == ENOENT || errno == EACCES || errno == EPERM) return std::nullopt;
    throw InputError(
        fmt::format("{}: cannot read the {}: {}", path.string(), what, std::strerror(errno)));
  }
  struct stat st {};
  if (::fstat(file.fd, &st) != 0)
    throw InputError(
        fmt::format("{}: cannot read the {}: {}", path.string(), what, std::strerror(errno)));
  if (!S_ISREG(st.st_mode))
    throw InputError(
        fmt::format("{}: cannot read the {}: it is {}", path.string(), what, kind_of(st.st_mode)));
  if (static_cast<unsigned long long>(st.st_size) > limit) fail_size(path, what, limit);
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(file.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw InputError(
          fmt::format("{}: cannot read the {}: {}", path.string(), what, std::strerror(errno)));
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
    if (text.size() > limit) fail_size(path, what, limit);  // it grew while being read
  }
  return text;
}

std::string read_input_or_fail(const std::filesystem::path& path, const FileReader& reader,
                               const std::string& what) {
  check_input_path(path, what);  // a FIFO or /dev/zero is refused here, before any reading
  std::optional<std::string> text = reader(path);
  std::error_code ec;
  if (!text)
    throw InputError(fmt::format(
        "{}: cannot read the {}: {}", path.string(), what,
        std::filesystem::exists(path, ec) ? "permission denied or unreadable" : "no such file"));
  return *text;
}

}  // namespace uuvtrack
