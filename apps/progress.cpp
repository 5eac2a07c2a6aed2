#include "progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace uuvtrack::cli {

Progress::Progress()
    : enabled_(::isatty(STDERR_FILENO) == 1), begin_(std::chrono::steady_clock::now()) {}

void Progress::start(const std::string& label) {
  if (!enabled_) return;
  fmt::print(stderr, "\r\x1b[K{} running...", label);
  std::fflush(stderr);
}

void Progress::done(const std::string& label, const std::string& outcome, double seconds) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
  fmt::print(stderr, "\r\x1b[K{} {} in {:.3f} s (elapsed {:.1f} s)\n", label, outcome, seconds,
             elapsed);
}

}  // namespace uuvtrack::cli
