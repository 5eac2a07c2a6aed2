#include "figures.h"

#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace uuvtrack::cli {

namespace {

/// The interpreter with Debian's python3-* packages; UUVTRACK_PYTHON overrides it.
std::string python() {
  if (const char* p = std::getenv("UUVTRACK_PYTHON"); p && *p) return p;
  return "/usr/bin/python3";
}

/// Single-quoted for /bin/sh.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace

bool render_figures(const std::filesystem::path& dir) {
  std::fflush(stdout);  // our lines first, then the child's
  const std::string env = "PYTHONPATH=" + quoted(UUVTRACK_PYTHON_DIR) + " ";
  const std::string render = env + quoted(python()) + " -m uuvtrack.render " + quoted(dir.string());
  if (run_shell(quoted(python()) + " -c 'import matplotlib, numpy' >/dev/null 2>&1") != 0) {
    fmt::print(stderr,
               "note: figures and report.html skipped: {} with numpy and matplotlib is needed "
               "(Debian: apt-get install python3-numpy python3-matplotlib). CSV, JSON and tables "
               "are complete; draw the figures later with:\n  {}\n",
               python(), render);
    return false;
  }
  if (run_shell(render) != 0) {
    fmt::print(
        stderr,
        "warning: drawing the figures failed (see above); CSV, JSON and tables are complete. "
        "Retry with:\n  {}\n",
        render);
    return false;
  }
  return true;
}

}  // namespace uuvtrack::cli
