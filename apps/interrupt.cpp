#include "interrupt.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace uuvtrack::cli {

namespace {

std::mutex g_mutex;               // guards the two below and the commit of a staging folder
std::filesystem::path g_staging;  // the staging folder being written, or empty
pid_t g_child = 0;                // the figure-drawing child, or 0
std::string g_note;               // what the message says of --out, if not the default

sigset_t handled_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

/// Removes `dir` even while the main thread is still writing into it: first renamed away (so
/// that no new file can appear in it by its old path), then removed, retried while files
/// appear through descriptors opened just before.
void remove_staging(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::path gone = dir;
  gone += "-interrupted";
  if (std::rename(dir.c_str(), gone.c_str()) != 0) gone = dir;
  for (int attempt = 0; attempt < 50; ++attempt) {
    ec.clear();
    std::filesystem::remove_all(gone, ec);
    if (!ec && !std::filesystem::exists(gone, ec)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

[[noreturn]] void waiter() {
  const sigset_t set = handled_signals();
  int sig = 0;
  while (sigwait(&set, &sig) != 0) {
  }
  const std::lock_guard<std::mutex> lock(g_mutex);  // waits for a commit under way
  if (g_child > 0) {
    ::kill(-g_child, SIGTERM);  // the figures child's process group: it and its workers
    ::waitpid(g_child, nullptr, 0);
  }
  if (!g_staging.empty()) remove_staging(g_staging);
  std::fprintf(stderr, "\nuuvtrack: %s: stopped; %s\n",
               sig == SIGINT ? "interrupted" : "terminated",
               g_note.empty() ? "--out is left as it was" : g_note.c_str());
  std::fflush(stderr);
  ::_exit(sig == SIGINT ? kExitInterrupted : kExitTerminated);
}

}  // namespace

void install_interrupt_handling() {
  ::signal(SIGXFSZ, SIG_IGN);
  const sigset_t set = handled_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread(waiter).detach();
}

void set_staging(const std::filesystem::path& staging) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_staging = staging;
}

void set_interrupt_note(const std::string& note) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_note = note;
}

void set_child(pid_t child) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_child = child;
}

int claim_exit(int code) {
  g_mutex.lock();  // held to the end: the waiting thread can no longer clean up or exit
  return code;
}

CommitLock::CommitLock() : lock_(g_mutex) {}
CommitLock::~CommitLock() { g_staging.clear(); }

void reset_signals_for_child(sigset_t& mask, sigset_t& defaults) {
  sigemptyset(&mask);
  defaults = handled_signals();
  sigaddset(&defaults, SIGXFSZ);
}

}  // namespace uuvtrack::cli
