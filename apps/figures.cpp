#include "figures.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "interrupt.h"

extern char** environ;

namespace uuvtrack::cli {

namespace {

/// The interpreter with Debian's python3-* packages; UUVTRACK_PYTHON overrides it.
std::string python() {
  if (const char* p = std::getenv("UUVTRACK_PYTHON"); p && *p) return p;
  return "/usr/bin/python3";
}

/// Single-quoted for /bin/sh (for the command shown to the user).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Runs `args` (no shell) with PYTHONPATH set, its output to ours or to /dev/null; returns
/// its exit status, or -1 when it could not run or was killed. The child is registered with
/// the interrupt handling, and gets default signal handling (we block SIGINT and SIGTERM).
int run_child(const std::vector<std::string>& args, bool quiet) {
  std::vector<std::string> env_strings{std::string("PYTHONPATH=") + UUVTRACK_PYTHON_DIR};
  for (char** e = environ; *e; ++e)
    if (std::string_view(*e).substr(0, 11) != "PYTHONPATH=") env_strings.emplace_back(*e);
  std::vector<char*> env, argv;
  for (std::string& s : env_strings) env.push_back(s.data());
  env.push_back(nullptr);
  std::vector<std::string> args_copy = args;
  for (std::string& a : args_copy) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  if (quiet) {
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t mask, defaults;
  reset_signals_for_child(mask, defaults);
  posix_spawnattr_setsigmask(&attr, &mask);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  // Its own process group, so that an interrupt stops its worker processes too (interrupt.cpp
  // signals the whole group).
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, argv[0], &files, &attr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (error != 0) return -1;
  set_child(pid);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  set_child(0);
  if (!WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace

std::vector<std::string> FigureOptions::render_arguments() const {
  std::vector<std::string> args;
  if (!formats.empty()) args.insert(args.end(), {"--formats", formats});
  if (!labels.empty()) {
    args.emplace_back("--labels");
    args.insert(args.end(), labels.begin(), labels.end());
  }
  return args;
}

void add_formats_option(CLI::App& app, std::string& formats) {
  app.add_option("--formats", formats,
                 "Figure formats, comma-separated: png, svg, pdf (default png,svg; PNG is always "
                 "drawn, for the report)")
      ->check([](const std::string& text) -> std::string {
        std::string rest = text;
        while (!rest.empty()) {
          const size_t comma = rest.find(',');
          const std::string item = rest.substr(0, comma);
          if (item != "png" && item != "svg" && item != "pdf")
            return "'" + item + "' is not a figure format: expected png, svg or pdf";
          rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
        }
        return text.empty() ? "expected png, svg or pdf" : "";
      });
}

void add_figure_options(CLI::App& app, FigureOptions& options) {
  add_formats_option(app, options.formats);
  app.add_option("--labels", options.labels,
                 "NAME=LABEL: the legend label of controller NAME, e.g. "
                 "fdo-ntsmc='FDO-NTSMC (ours)' (repeatable; default: the type's display name)")
      ->check([](const std::string& item) -> std::string {
        const size_t eq = item.find('=');
        return eq == std::string::npos || eq == 0 || eq + 1 == item.size()
                   ? "'" + item + "': expected NAME=LABEL"
                   : "";
      });
}

bool render_figures(const std::filesystem::path& dir, const std::filesystem::path& shown,
                    const FigureOptions& options) {
  std::fflush(stdout);  // our lines first, then the child's
  const std::vector<std::string> extra = options.render_arguments();
  std::string later = "PYTHONPATH=" + quoted(UUVTRACK_PYTHON_DIR) + " " + quoted(python()) +
                      " -m uuvtrack.render " + quoted(shown.string());
  for (const std::string& a : extra) later += " " + quoted(a);
  if (run_child({python(), "-c", "import matplotlib, numpy"}, true) != 0) {
    fmt::print(stderr,
               "note: figures and report.html skipped: {} with numpy and matplotlib is needed "
               "(Debian: apt-get install python3-numpy python3-matplotlib). CSV, JSON and tables "
               "are complete; draw the figures later with:\n  {}\n",
               python(), later);
    return false;
  }
  std::vector<std::string> args{python(), "-m", "uuvtrack.render", dir.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  if (run_child(args, false) != 0) {
    fmt::print(
        stderr,
        "warning: drawing the figures failed (see above); CSV, JSON and tables are complete. "
        "Retry with:\n  {}\n",
        later);
    return false;
  }
  return true;
}

}  // namespace uuvtrack::cli
