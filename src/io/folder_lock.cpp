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

/// Opens DIR's lock file with `flags` (never through a symlink; it must be a regular file) and
/// takes the flock `operation` (LOCK_EX or LOCK_SH) without waiting. Returns the descriptor, or
/// -1 when the file is missing and `flags` do not create it. Failures throw Error, a writer's
/// lost race FolderBusy naming the holder.
template <class Error>
int lock_file(const std::filesystem::path& dir, int flags, int operation,
              const std::string& busy_hint) {
  const std::filesystem::path path = dir / kLockFile;
  const int fd = ::open(path.c_str(), flags | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ENOENT && !(flags & O_CREAT)) return -1;
    throw Error(fmt::format("cannot open the lock file {}: {}", path.string(),
                            errno == ELOOP ? "it is a symbolic link (never followed)"
                                           : std::strerror(errno)));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(fmt::format("{}: the lock file is not a regular file", path.string()));
  }
  while (::flock(fd, operation | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int error = errno;
    const std::string who = error == EWOULDBLOCK ? holder(fd) : std::string();
    ::close(fd);
    if (error == EWOULDBLOCK)
      throw FolderBusy(fmt::format("{} is being written by {}{}", dir.string(), who, busy_hint));
    throw Error(fmt::format("cannot lock {}: {}", path.string(), std::strerror(error)));
  }
  return fd;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& dir)
    : fd_(lock_file<OutputError>(dir, O_RDWR | O_CREAT, LOCK_EX,
                                 ": wait until it ends, or choose another folder")) {
  const std::string pid = fmt::format("{}\n", ::getpid());
  // Should this fail, the lock is held all the same; only its holder's name is missing.
  [[maybe_unused]] const bool named =
      ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) > 0;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

// A folder without a lock file was never written under a lock: it is read without one (-1).
FolderReadLock::FolderReadLock(const std::filesystem::path& dir)
    : fd_(lock_file<InputError>(dir, O_RDONLY, LOCK_SH, ": wait until it ends")) {}

FolderReadLock::~FolderReadLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace uuvtrack
