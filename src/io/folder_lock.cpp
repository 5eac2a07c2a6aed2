#include "uuvtrack/io/folder_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/atomic_file.h"

namespace uuvtrack {

namespace {

/// The process id written in the lock file, or "another process" when it holds none yet.
std::string holder(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid;
  for (ssize_t i = 0; i < n && text[i] >= '0' && text[i] <= '9'; ++i) pid += text[i];
  return pid.empty() ? std::string("another process") : "process " + pid;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kLockFile;
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw OutputError(fmt::format("cannot open the lock file {}: {}", path.string(),
                                  errno == ELOOP ? "it is a symbolic link (never followed)"
                                                 : std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw OutputError(fmt::format("{}: the lock file is not a regular file", path.string()));
  }
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int error = errno;
    const std::string who = error == EWOULDBLOCK ? holder(fd_) : std::string();
    ::close(fd_);
    if (error == EWOULDBLOCK)
      throw FolderBusy(fmt::format(
          "{} is being written by {}: wait until it ends, or choose another folder",
          dir.string(), who));
    throw OutputError(fmt::format("cannot lock {}: {}", path.string(), std::strerror(error)));
  }
  const std::string pid = fmt::format("{}\n", ::getpid());
  // Should this fail, the lock is held all the same; only its holder's name is missing.
  [[maybe_unused]] const bool named =
      ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) > 0;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

FolderReadLock::FolderReadLock(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kLockFile;
  fd_ = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0) {
    if (errno == ENOENT) return;  // never written under a lock
    throw InputError(fmt::format("cannot open the lock file {}: {}", path.string(),
                                 errno == ELOOP ? "it is a symbolic link (never followed)"
                                                : std::strerror(errno)));
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw InputError(fmt::format("{}: the lock file is not a regular file", path.string()));
  }
  while (::flock(fd_, LOCK_SH | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int error = errno;
    const std::string who = error == EWOULDBLOCK ? holder(fd_) : std::string();
    ::close(fd_);
    if (error == EWOULDBLOCK)
      throw FolderBusy(fmt::format("{} is being written by {}: wait until it ends",
                                   dir.string(), who));
    throw InputError(fmt::format("cannot lock {}: {}", path.string(), std::strerror(error)));
  }
}

FolderReadLock::~FolderReadLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace uuvtrack
