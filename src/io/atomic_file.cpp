#include "uuvtrack/io/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace uuvtrack {

namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path, int error) {
  throw OutputError(fmt::format("cannot {} {}: {}", what, path.string(), std::strerror(error)));
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  // mkostemps creates the file with O_CREAT | O_EXCL under a fresh random name: it never
  // opens an existing file or follows a symlink planted there.
  std::string tmp = path.parent_path().string();
  if (!tmp.empty()) tmp += '/';
  tmp += '.';
  tmp += path.filename().string();
  tmp += ".XXXXXX.tmp";
  const int fd = ::mkostemps(tmp.data(), 4, O_CLOEXEC);
  if (fd < 0) fail("write", path, errno);
  const auto give_up = [&](const char* what, int error) {
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(what, path, error);
  };
  if (::fchmod(fd, 0644) != 0) give_up("write", errno);  // mkostemps gives 0600
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) give_up("write", errno);
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail("write", path, error);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail("rename a temporary file to", path, error);
  }
}

}  // namespace uuvtrack
