#pragma once
// SIGINT and SIGTERM in the CLI: the staging folder of the output being written is removed,
// a figure-drawing child is stopped, and the program exits 130 (SIGINT) or 143 (SIGTERM),
// leaving --out as it was. The signals are blocked in every thread and taken by one thread
// that waits for them (sigwait), so that the cleanup may do anything, not only what a signal
// handler may.

#include <sys/types.h>

#include <filesystem>
#include <mutex>
#include <string>

namespace uuvtrack::cli {

inline constexpr int kExitInterrupted = 130;  ///< 128 + SIGINT
inline constexpr int kExitTerminated = 143;   ///< 128 + SIGTERM

/// Call first in main, before any thread exists. Also ignores SIGXFSZ, so that a file-size
/// limit is a write error (exit 4) rather than a crash.
void install_interrupt_handling();

/// The staging folder to remove on a signal (empty: none).
void set_staging(const std::filesystem::path& staging);
/// What the message on a signal says of --out (empty: "--out is left as it was", true of the
/// commands that stage their folder). A study writes its folder in place, and says so.
void set_interrupt_note(const std::string& note);
/// The child process to stop on a signal (0: none).
void set_child(pid_t child);

/// Holds signal handling off while the caller swaps a staging folder in (so that a signal
/// finds the old folder or the new one in place, never half), and forgets the staging folder.
class CommitLock {
 public:
  CommitLock();
  ~CommitLock();
  CommitLock(const CommitLock&) = delete;
  CommitLock& operator=(const CommitLock&) = delete;

 private:
  std::unique_lock<std::mutex> lock_;
};

/// Called on every way out of main, before anything is printed: from then on a signal no
/// longer acts (its handling would race with this exit); when a signal is being handled
/// already, waits for it to end the program. Returns `code`.
int claim_exit(int code);

/// Signal mask and dispositions for a child process: nothing blocked, defaults restored.
void reset_signals_for_child(sigset_t& mask, sigset_t& defaults);

}  // namespace uuvtrack::cli
