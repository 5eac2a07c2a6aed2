// The uuvtrack command line: parse, load and validate, call the library, write.
// Exit codes: 0 ok, 2 bad input, 3 a run diverged (its results are still written), 4 the
// output could not be written, 130/143 interrupted by SIGINT/SIGTERM (--out left as it was).

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "compare_command.h"
#include "console_messages.h"
#include "figures.h"
#include "interrupt.h"
#include "progress.h"
#include "study_command.h"
#include "tune_command.h"
#include "uuvtrack/io/atomic_file.h"
#include "uuvtrack/io/folder_lock.h"
#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/io/output_folder.h"
#include "uuvtrack/paper/paper_tables.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/io/scenario_tree.h"
#include "uuvtrack/simulation/scalar_metrics.h"
#include "uuvtrack/simulation/shared_inputs.h"
#include "uuvtrack/simulation/simulation.h"
#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/core/names.h"
#include "uuvtrack/core/parallel.h"
#include "uuvtrack/core/version.h"
#include "uuvtrack/study/study_file.h"

namespace fs = std::filesystem;
using namespace uuvtrack;

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;
constexpr int kExitWriteFailed = 4;

/// The staging folder of `out` (output_folder.h), registered for removal on SIGINT/SIGTERM.
struct Staging {
  StagedFolder folder;
  explicit Staging(const fs::path& out) : folder(out, "--out") { cli::set_staging(folder.path()); }
  /// Swaps the staging folder in, with signals held off until it is in place.
  void commit() {
    const cli::CommitLock lock;
    folder.commit();
  }
};

/// A controller `--controller` adds: `TYPE` (named by its type) or `NAME=TYPE`, of a registered
/// type, at the type's documented defaults, computing with the plant's vehicle in its DOF set.
ControllerConfig added_controller(const Scenario& s, const std::string& name,
                                  const std::string& type, const std::string& given) {
  if (!is_identifier(name))
    throw InputError(fmt::format("--controller '{}': the name '{}': expected {}", given, name,
                                 kIdentifierRule));
  if (!is_controller_type(type)) {
    std::string known;
    for (const ControllerConfig& k : s.controllers) known += (known.empty() ? "" : ", ") + k.name;
    std::string types;
    for (const std::string& t : controller_types()) types += (types.empty() ? "" : ", ") + t;
    throw InputError(fmt::format(
        "--controller '{}': no such controller in {} ({}) and no registered type '{}': expected "
        "one of the scenario's, a type ({}), NAME=TYPE or all",
        given, s.file, known, type, types));
  }
  if (s.find_controller(name))
    throw InputError(fmt::format("--controller '{}': {} already has a controller named '{}'",
                                 given, s.file, name));
  ControllerConfig c = default_controller_config(type, s.vehicle);
  c.name = name;
  return c;
}

/// The controllers to run, by `--controller` (none: the scenario's). A name the scenario lists
/// selects it; a registered type it lacks, `NAME=TYPE` or `all` (every registered type it
/// lacks) adds one, also to `s.controllers`, so that metrics.json lists it with its gains.
/// Selections run in the order named; with additions only, the scenario's controllers all run
/// first.
std::vector<ControllerConfig> selected_controllers(Scenario& s,
                                                   const std::vector<std::string>& names) {
  if (names.empty()) return s.controllers;
  std::vector<ControllerConfig> selected, added;
  for (const std::string& given : names) {
    if (std::count(names.begin(), names.end(), given) > 1)
      throw InputError(fmt::format("--controller '{}': named more than once", given));
    const size_t eq = given.find('=');
    if (given == "all") {
      for (const ControllerType& t : controller_registry()) {
        bool present = s.find_controller(t.name) != nullptr;
        for (const ControllerConfig& c : s.controllers) present = present || c.type == t.name;
        for (const ControllerConfig& c : added) present = present || c.name == t.name;
        if (!present) added.push_back(added_controller(s, t.name, t.name, given));
      }
    } else if (eq != std::string::npos) {
      added.push_back(added_controller(s, given.substr(0, eq), given.substr(eq + 1), given));
    } else if (const ControllerConfig* c = s.find_controller(given)) {
      selected.push_back(*c);
    } else {
      added.push_back(added_controller(s, given, given, given));
    }
    for (size_t i = 0; i + 1 < added.size(); ++i)
      if (added[i].name == added.back().name)
        throw InputError(fmt::format("--controller '{}': '{}' is added twice", given,
                                     added.back().name));
  }
  std::vector<ControllerConfig> out = selected.empty() ? s.controllers : selected;
  for (const ControllerConfig& c : added) {
    s.controllers.push_back(c);
    out.push_back(c);
  }
  return out;
}

/// Runs each controller on `jobs` threads (the results do not depend on it: each run is its
/// own, and several share only the reference and disturbance, computed once for all of them);
/// prints a line as each finishes and one line per diverged run. The results are in the
/// controllers' order.
std::vector<RunResult> run_all(const Scenario& s, const std::vector<ControllerConfig>& controllers,
                               int jobs, cli::Progress& progress, bool& any_diverged) {
  const SharedInputs shared = shared_inputs_for_controllers(s, controllers.size());
  std::vector<RunResult> results(controllers.size());
  std::vector<std::exception_ptr> errors(controllers.size());
  std::mutex print_mutex;
  parallel_for(controllers.size(), jobs, [&](size_t i) {
    const ControllerConfig& c = controllers[i];
    const std::string label = fmt::format("[{}] {}", s.name, c.name);
    try {
      {
        const std::lock_guard<std::mutex> lock(print_mutex);
        progress.start(label);
      }
      results[i] = simulate(s, c, 0, shared);
    } catch (...) {
      errors[i] = std::current_exception();  // the others still run; the first is thrown
      return;
    }
    const RunResult& r = results[i];
    const bool diverged = r.status == RunStatus::Diverged;
    const std::lock_guard<std::mutex> lock(print_mutex);
    progress.done(label, diverged ? "DIVERGED" : "ok", r.wall_time_s);
    if (diverged)
      fmt::print(stderr,
                 "{}: controller '{}' diverged at t = {:.3f} s: {}; what it computed is "
                 "written\n",
                 s.file, c.name, r.diverged_at_s, r.divergence_cause);
  });
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  for (const RunResult& r : results) any_diverged = any_diverged || r.status == RunStatus::Diverged;
  return results;
}

/// One line per controller: per-DOF IAE and ITAE, then the scalar metrics (kScalarMetrics: the
/// IAE of the position and attitude errors' norms, m s, rad s), each to 4 significant figures.
void print_summary(const std::vector<RunResult>& results) {
  const auto list = [](const RunResult& r, const Vec6& v) {
    std::string out;
    for (int i : r.dofs) out += fmt::format("{}{}", out.empty() ? "" : " ", significant(v[i]));
    return out;
  };
  for (const RunResult& r : results) {
    std::string line = fmt::format("  {:<10} {:<8} IAE [{}]  ITAE [{}]", r.controller,
                                   r.status == RunStatus::Ok ? "ok" : "DIVERGED",
                                   list(r, r.metrics.IAE), list(r, r.metrics.ITAE));
    for (const ScalarMetric& m : kScalarMetrics)
      line += fmt::format("  {} {}", m.label, significant(r.metrics.*m.member));
    fmt::print("{}\n", line);
  }
}

int command_run(const fs::path& scenario_file, const fs::path& out,
                const std::vector<std::string>& names, bool plots,
                const std::vector<std::string>& sets, int jobs,
                const cli::FigureOptions& figures) {
  Scenario s = load_scenario_file_with(scenario_file, sets);
  cli::print_warnings(s.warnings);
  const std::vector<ControllerConfig> controllers = selected_controllers(s, names);
  Staging staging(out);  // everything is written there, then swapped in as a whole
  cli::Progress progress;
  bool any_diverged = false;
  const std::vector<RunResult> results = run_all(s, controllers, jobs, progress, any_diverged);
  write_run_folder(staging.folder.path(), s, results);
  fmt::print("{} -> {}\n", s.file, out.string());
  print_summary(results);
  if (plots) cli::render_figures(staging.folder.path(), out, figures);
  staging.commit();
  return any_diverged ? kExitDiverged : kExitOk;
}

int command_paper(const fs::path& out, const fs::path& scenarios_dir, bool plots,
                  const std::vector<std::string>& sets, int jobs,
                  const cli::FigureOptions& figures) {
  std::vector<Scenario> scenarios;
  for (int n = 1; n <= 3; ++n) scenarios.push_back(cli::paper_scenario(n, scenarios_dir, sets));
  Staging staging(out);
  const fs::path& dir = staging.folder.path();
  cli::Progress progress;
  bool any_diverged = false;
  ConditionResults all;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& s = scenarios[i];
    std::vector<RunResult> results = run_all(s, s.controllers, jobs, progress, any_diverged);
    const std::string condition = fmt::format("condition{}", i + 1);
    write_run_folder(dir / condition, s, results);
    fmt::print("condition {} ({}) -> {}\n", i + 1, s.file, (out / condition).string());
    print_summary(results);
    all.push_back(std::move(results));
  }
  write_file_atomic(dir / "tables.csv", tables_csv(all));
  write_file_atomic(dir / "tables.md", tables_markdown(all));
  fmt::print("Tables 1-3, ours beside the paper's -> {}\n", (out / "tables.md").string());
  if (plots) cli::render_figures(dir, out, figures);
  staging.commit();
  return any_diverged ? kExitDiverged : kExitOk;
}

/// Redraws the figures and report(s) of an earlier output folder from its files: nothing is
/// simulated. Each file is replaced atomically.
int command_plot(const fs::path& dir, const cli::FigureOptions& figures) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || !fs::exists(dir / kOutputMarker, ec))
    throw InputError(fmt::format(
        "{}: not an output folder of uuvtrack run, paper or study (it has no {}): expected "
        "the --out folder of an earlier run",
        dir.string(), kOutputMarker));
  return cli::render_figures(dir, dir, figures) ? kExitOk : kExitBadInput;
}

int command_validate(const std::vector<fs::path>& files) {
  int status = kExitOk;
  for (const fs::path& file : files) {
    try {
      const std::string kind = detect_file_kind(file);
      if (kind == "vehicle") {
        std::vector<std::string> warnings;
        const VehicleParameters v = load_vehicle_file(file, &warnings);
        cli::print_warnings(warnings);
        std::string dofs;
        for (int i : v.dofs) dofs += fmt::format("{}{}", dofs.empty() ? "" : ", ", kPoseNames[static_cast<size_t>(i)]);
        std::string actuators;  // a torpedo AUV's fins and propeller (docs/auv.md)
        for (const FinParams& f : v.fins) actuators += fmt::format(", fin {}", f.name);
        if (v.propeller) actuators += ", a propeller";
        fmt::print("{}: ok (vehicle file: '{}', m = {} kg, DOF set [{}]{}{})\n", file.string(),
                   v.name, v.m, dofs, v.hull ? ", torpedo hull" : "", actuators);
      } else if (kind == "study") {
        const Study st = load_study_file(file);  // its scenario is loaded and checked too
        cli::print_warnings(st.warnings);
        std::string names;
        for (const std::string& c : st.controllers) names += (names.empty() ? "" : ", ") + c;
        fmt::print("{}: ok (study file: scenario {}, {} runs ({} grid point(s) x {} draw(s)), "
                   "controllers {})\n",
                   file.string(), st.scenario_file.string(), st.run_count(), st.grid_points(),
                   st.runs, names);
      } else {
        const Scenario s = load_scenario_file(file);
        cli::print_warnings(s.warnings);
        std::string names;
        for (const ControllerConfig& c : s.controllers)
          names += (names.empty() ? "" : ", ") + c.name;
        fmt::print("{}: ok (scenario file: '{}', vehicle '{}', T = {} s, controllers {})\n",
                   file.string(), s.name, s.vehicle.name, s.simulation.horizon_s, names);
      }
    } catch (const InputError& e) {
      cli::print_lines("error", e.what());
      status = kExitBadInput;
    }
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  cli::install_interrupt_handling();  // first: before any thread exists
  CLI::App app{
      "uuvtrack: trajectory-tracking control of underwater vehicles under disturbances.\n"
      "Reproduces FDO-NTSMC vs NTSMC vs BSMC (see README.md).\n"
      "Exit codes: 0 ok, 2 bad input, 3 a run diverged (its results are still written),\n"
      "4 the output could not be written (disk full, permissions; --out is left as it was),\n"
      "130 interrupted (SIGINT), 143 terminated (SIGTERM): --out is left as it was.\n"
      "--out is replaced as a whole, and only when it is missing, empty or an earlier uuvtrack\n"
      "output folder (it holds a .uuvtrack-output file)."};
  app.set_version_flag("--version", fmt::format("uuvtrack {} (git {})", version(),
                                                git_commit().empty() ? "unknown" : git_commit()));
  app.require_subcommand(1);

  fs::path scenario_file, run_out;
  std::vector<std::string> controller_names;
  bool run_no_plots = false;
  CLI::App* run = app.add_subcommand(
      "run", "Run a scenario's controllers; write CSV, metrics.json, metrics.md (and figures)");
  run->add_option("scenario", scenario_file, "Scenario YAML file")->required();
  run->add_option("--out", run_out,
                  "Output folder: created, or replaced as a whole when it is an earlier output")
      ->required();
  run->add_option("--controller", controller_names,
                  "Repeatable. A controller of the scenario: run only those named. A registered "
                  "type it lacks (e.g. pid), NAME=TYPE, or 'all' (every registered type it "
                  "lacks): add it at the type's documented defaults (with only additions, the "
                  "scenario's controllers run too)");
  run->add_flag("--no-plots", run_no_plots, "Do not draw figures or report.html");
  int run_jobs = 1;
  run->add_option("--jobs", run_jobs, "Threads for the controllers (results do not depend on it)")
      ->check(CLI::PositiveNumber);
  std::vector<std::string> run_sets, paper_sets;
  cli::add_set_option(run, run_sets);
  cli::FigureOptions run_figures, paper_figures, plot_figures;
  cli::add_figure_options(*run, run_figures);

  fs::path paper_out, paper_scenarios;
  bool paper_no_plots = false;
  CLI::App* paper = app.add_subcommand(
      "paper", "Reproduce the paper: conditions 1-3 and Tables 1-3 beside the paper's");
  paper
      ->add_option("--out", paper_out,
                   "Output folder (condition1/, condition2/, condition3/, tables.md, tables.csv)")
      ->required();
  paper->add_option(
      "--scenarios", paper_scenarios,
      "Folder with condition1.yaml..condition3.yaml to use instead of the built-in ones");
  paper->add_flag("--no-plots", paper_no_plots, "Do not draw figures or report.html");
  int paper_jobs = 1;
  paper
      ->add_option("--jobs", paper_jobs,
                   "Threads for each condition's controllers (results do not depend on it)")
      ->check(CLI::PositiveNumber);
  cli::add_set_option(paper, paper_sets);
  cli::add_figure_options(*paper, paper_figures);
  fs::path plot_dir;
  CLI::App* plot = app.add_subcommand(
      "plot", "Redraw the figures and report.html of an earlier output folder from its CSVs and "
              "metrics.json, without simulating (other --formats or --labels)");
  plot->add_option("dir", plot_dir, "Output folder of uuvtrack run or paper")->required();
  cli::add_figure_options(*plot, plot_figures);
  const auto study_commands = cli::add_study_commands(app);

  std::vector<fs::path> validate_files;
  CLI::App* validate =
      app.add_subcommand("validate",
                         "Check scenario, study or vehicle files: say which kind each is (told "
                         "from its keys) and what is wrong, or ok");
  validate->add_option("files", validate_files, "Scenario, study or vehicle YAML files")
      ->required();

  const std::unique_ptr<cli::TuneCommand> tune = cli::add_tune_command(app);
  const std::unique_ptr<cli::CompareCommand> compare = cli::add_compare_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    cli::claim_exit(0);
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  try {
    if (*run)
      return cli::claim_exit(
          command_run(scenario_file, run_out, controller_names, !run_no_plots, run_sets, run_jobs,
                      run_figures));
    if (*paper)
      return cli::claim_exit(command_paper(paper_out, paper_scenarios, !paper_no_plots,
                                           paper_sets, paper_jobs, paper_figures));
    if (*plot) return cli::claim_exit(command_plot(plot_dir, plot_figures));
    if (const std::optional<int> code = cli::run_study_commands(*study_commands)) return *code;
    if (*validate) return cli::claim_exit(command_validate(validate_files));
    if (*tune->app) return cli::claim_exit(tune->run());
    if (*compare->app) return cli::claim_exit(compare->run());
  } catch (const InputError& e) {
    cli::claim_exit(0);
    cli::print_lines("error", e.what());
    return kExitBadInput;
  } catch (const FolderBusy& e) {
    cli::claim_exit(0);
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitWriteFailed;
  } catch (const OutputError& e) {
    cli::claim_exit(0);
    fmt::print(stderr, "error: {}; --out is left as it was\n", e.what());
    return kExitWriteFailed;
  } catch (const fs::filesystem_error& e) {
    cli::claim_exit(0);
    fmt::print(stderr, "error: cannot write {}: {}; --out is left as it was\n", e.path1().string(),
               e.code().message());
    return kExitWriteFailed;
  } catch (const std::bad_alloc&) {
    cli::claim_exit(0);
    // The load-time estimate (run_limits.h) should prevent this; the message must not be the
    // library's exception text.
    fmt::print(stderr,
               "error: out of memory: the run needs more memory than is free; raise "
               "simulation.log_decimation, shorten simulation.horizon, or run fewer controllers "
               "at once (--controller)\n");
    return kExitBadInput;
  } catch (const std::exception& e) {
    cli::claim_exit(0);
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  return kExitOk;
}
