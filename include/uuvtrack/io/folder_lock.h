#pragma once
/// One writer at a time in a folder written in place (a study's: runs.csv grows as runs end,
/// --resume continues it, merge rewrites it). Two writers would interleave their rows, so each
/// holds an advisory lock (flock) on DIR/.uuvtrack-lock while it writes; a second one is
/// refused at once, naming the first.

#include <filesystem>
#include <stdexcept>

namespace uuvtrack {

/// The lock file in a folder written in place; it holds the process id of its last holder.
inline constexpr const char* kLockFile = ".uuvtrack-lock";

/// The folder is being written by another process (or another writer in this one).
class FolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Holds the lock of `dir` (an existing folder) for as long as it lives. The lock file is
/// opened without following a symlink and must be a regular file. Throws FolderBusy "DIR is
/// being written by process N" when another holds it, OutputError when it cannot be made.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// Holds a shared lock of `dir`, a folder read whole (merge's inputs), for as long as it lives:
/// readers do not exclude each other, a writer (FolderLock) excludes them. Throws FolderBusy "DIR
/// is being written by process N" when a writer holds it. A folder without a lock file was
/// never written under a lock, and is read without one.
class FolderReadLock {
 public:
  explicit FolderReadLock(const std::filesystem::path& dir);
  ~FolderReadLock();
  FolderReadLock(const FolderReadLock&) = delete;
  FolderReadLock& operator=(const FolderReadLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace uuvtrack
