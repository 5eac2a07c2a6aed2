#include "study_command.h"
#include "console_messages.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "figures.h"
#include "interrupt.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/atomic_file.h"
#include "uuvtrack/io/key_path.h"
#include "uuvtrack/io/output_folder.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/io/scenario_tree.h"
#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/study/study_file.h"
#include "uuvtrack/study/study_output.h"
#include "uuvtrack/study/study_runner.h"

#ifdef UUVTRACK_MPI
#include <mpi.h>
#endif

namespace fs = std::filesystem;

namespace uuvtrack::cli {

struct StudyCommands {
  CLI::App* study = nullptr;
  CLI::App* merge = nullptr;
  fs::path study_file, out;
  long runs = 0;
  CLI::Option* runs_option = nullptr;
  std::uint64_t seed = 0;
  CLI::Option* seed_option = nullptr;
  int jobs = 1;
  std::vector<std::string> controllers;
  bool resume = false;
  std::string shard = "1/1";
  bool no_plots = false;
  std::vector<std::string> assignments;
  int resamples = 1000;
  int keep_logs = 0;
  std::vector<fs::path> merge_dirs;
  fs::path merge_out;
  int merge_resamples = 1000;
  int merge_jobs = 1;
  bool merge_no_plots = false;
  FigureOptions figures, merge_figures;  ///< --formats (no --labels)
};

namespace {

/// "K/N" with 1 <= K <= N, each at most 9 digits.
std::pair<long, long> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 9 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (slash != std::string::npos) {
    const std::string k_text = text.substr(0, slash), n_text = text.substr(slash + 1);
    if (digits(k_text) && digits(n_text)) {
      const long k = std::stol(k_text), n = std::stol(n_text);
      if (k >= 1 && k <= n) return {k, n};
    }
  }
  throw InputError(
      fmt::format("--shard '{}': expected K/N with 1 <= K <= N, e.g. 2/8 (runs every N-th index "
                  "from K - 1)",
                  text));
}

/// The progress line on a terminal: runs done, rate, ETA.
class ProgressLine {
 public:
  ProgressLine() : enabled_(::isatty(STDERR_FILENO) == 1) {}
  void update(const StudyProgress& p) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (p.done < p.total && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double rate = p.elapsed_s > 0 ? static_cast<double>(p.done) / p.elapsed_s : 0;
    const double eta = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0;
    fmt::print(stderr, "\r\x1b[Kstudy: {}/{} runs ({:.0f} %), {:.1f} runs/s, ETA {:.0f} s", p.done,
               p.total, p.total ? 100.0 * static_cast<double>(p.done) / p.total : 100.0, rate, eta);
    if (p.done == p.total) fmt::print(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point last_{};
};

/// Prints the summary's headline tables (summary.md). For a study, returns 3
/// when runs diverged (their results are written), as `run` does; 0 otherwise.
int print_summary_headline(const fs::path& dir, bool divergence_exits) {
  const SummaryHeadline h = read_summary_headline(dir);
  fmt::print("\n{}\nsummary -> {}\n", h.text, (dir / "summary.md").string());
  if (!divergence_exits || h.rows_diverged == 0) return 0;
  fmt::print(stderr, "{} of {} rows diverged: exit code 3 (their results are written)\n",
             h.rows_diverged, h.rows);
  return 3;
}

#ifdef UUVTRACK_MPI
/// MPI for one `study` command (mpirun -n P uuvtrack study ...): initialised here, finalised
/// when the command ends.
class MpiWorld {
 public:
  MpiWorld() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiWorld() { MPI_Finalize(); }
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// The largest of every rank's `value`.
  int max(int value) const {
    int result = 0;
    MPI_Allreduce(&value, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return result;
  }
  void barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

 private:
  int rank_ = 0, size_ = 1;
};

/// The study over the MPI ranks: rank R (0-based) runs the indices with index % P == R into
/// DIR/mpi/rank-(R+1)-of-P (a shard folder, so --resume works per rank), then rank 0 merges
/// them into DIR: the same study.json, runs.csv and summaries as one process writes.
int command_study_mpi(const StudyCommands& c, const Study& study, StudyOptions options,
                      const MpiWorld& mpi) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.shards != 1)
    throw InputError("--shard: not with mpirun: the ranks share the run indices themselves");
  const fs::path ranks_dir = c.out / "mpi";
  const auto rank_dir = [&](int r) {
    return ranks_dir / fmt::format("rank-{}-of-{}", r + 1, mpi.size());
  };
  std::string error;
  if (mpi.rank() == 0) {
    try {
      // DIR holds the ranks' shard folders and then the merged study: ours from the start.
      check_output_folder(c.out, "--out", OutputKind::Study);
      fs::create_directories(ranks_dir);
      write_file_atomic(c.out / kOutputMarker, kStudyMarkerText);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (mpi.max(error.empty() ? 0 : 2) != 0) {
    if (!error.empty()) fmt::print(stderr, "error: {}\n", error);
    return 2;
  }
  options.shard = mpi.rank() + 1;
  options.shards = mpi.size();
  const int keep_logs = options.keep_logs;
  options.keep_logs = 0;  // chosen over all runs, by rank 0 after the merge
  if (mpi.rank() != 0) options.progress = nullptr;
  if (mpi.rank() == 0) {
    fmt::print("{}: {} runs x {} controllers on {} MPI ranks -> {}\n", study.file,
               study.run_count(), study.controllers.size(), mpi.size(), c.out.string());
    std::fflush(stdout);
  }
  try {
    run_study(study, rank_dir(mpi.rank()), options);
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (!error.empty()) fmt::print(stderr, "error: rank {}: {}\n", mpi.rank(), error);
  if (mpi.max(error.empty() ? 0 : 2) != 0) return 2;
  if (mpi.rank() != 0) return 0;
  std::vector<fs::path> dirs;
  for (int r = 0; r < mpi.size(); ++r) dirs.push_back(rank_dir(r));
  const long rows = merge_study_dirs(dirs, c.out, options.resamples, options.jobs, true);
  if (keep_logs > 0) keep_study_logs(study, c.out, keep_logs, options.jobs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::ordered_json timing{{"wall_time_s", wall},
                                      {"mpi_ranks", mpi.size()},
                                      {"jobs_per_rank", options.jobs},
                                      {"rows", rows},
                                      {"ranks", "see mpi/rank-*/timing.json"}};
  write_file_atomic(c.out / "timing.json", timing.dump(2) + "\n");
  fmt::print("{} rows from {} ranks in {} in {:.1f} s\n", rows, mpi.size(),
             (c.out / "runs.csv").string(), wall);
  if (!c.no_plots) render_figures(c.out, c.out, c.figures);
  return print_summary_headline(c.out, true);
}
#endif

int command_study(const StudyCommands& c) {
#ifdef UUVTRACK_MPI
  const MpiWorld mpi;
#endif
  StudyOverrides overrides;
  overrides.runs = c.runs;
  overrides.has_seed = c.seed_option->count() > 0;
  overrides.seed = c.seed;
  overrides.controllers = c.controllers;
  overrides.assignments = c.assignments;
  if (c.runs_option->count() && c.runs < 1)
    throw InputError(fmt::format("--runs {}: expected a whole number >= 1", c.runs));
  const auto [shard, shards] = parse_shard(c.shard);
  StudyOptions options;
  options.jobs = c.jobs;
  options.shard = shard;
  options.shards = shards;
  options.resume = c.resume;
  options.resamples = c.resamples;
  options.keep_logs = c.keep_logs;
  check_study_options(options);  // before the study loads: its first run's scenario is built
  const Study study = load_study_file(c.study_file, overrides);
  cli::print_warnings(study.warnings);
  bool first_process = true;  // messages once, not once per MPI rank
#ifdef UUVTRACK_MPI
  first_process = mpi.rank() == 0;
#endif
  if (first_process && study.varies_plant() && !kLoaderAcceptsControllerModel)
    fmt::print(stderr,
               "note: {} varies vehicle.* keys, but this build's controllers have no model of "
               "their own yet: the controllers see the varied plant (no model mismatch)\n",
               study.file);
  ProgressLine progress;
  options.progress = [&](const StudyProgress& p) { progress.update(p); };
#ifdef UUVTRACK_MPI
  if (mpi.size() > 1) return command_study_mpi(c, study, options, mpi);
#endif
  const long indices = (study.run_count() - (shard - 1) + shards - 1) / shards;
  fmt::print(
      "{}: {} runs x {} controllers{} -> {}\n", study.file, indices, study.controllers.size(),
      shards > 1 ? fmt::format(" (shard {}/{} of {} runs)", shard, shards, study.run_count()) : "",
      c.out.string());
  std::fflush(stdout);
  // The study's folder is written in place: a signal leaves the rows written so far. An
  // earlier, complete study in it is replaced whole: the new one is built beside it.
  if (study_replaces_folder(c.out, c.resume))
    set_interrupt_note(fmt::format(
        "{} is left as it was (the earlier study): the new one was being written beside it",
        c.out.string()));
  else
    set_interrupt_note(fmt::format(
        "{} keeps the rows written so far (a new study's folder too): run the same command with "
        "--resume to continue it",
        c.out.string()));
  const StudyOutcome o = run_study(study, c.out, options);
  fmt::print("{} rows written ({} diverged), {} already there; {} rows in {} in {:.1f} s\n",
             o.rows_written, o.rows_diverged, o.rows_skipped, o.rows_total,
             (c.out / "runs.csv").string(), o.wall_time_s);
  if (!c.no_plots) render_figures(c.out, c.out, c.figures);
  return print_summary_headline(c.out, true);
}

int command_merge(const StudyCommands& c) {
  check_merge_options(c.merge_resamples, c.merge_jobs);
  // The merged folder is written in place, file by file.
  set_interrupt_note(fmt::format(
      "{} may hold part of the merged study: merge again into a new folder", c.merge_out.string()));
  const long rows = merge_study_dirs(c.merge_dirs, c.merge_out, c.merge_resamples, c.merge_jobs);
  fmt::print("{} rows from {} folders -> {}\n", rows, c.merge_dirs.size(),
             (c.merge_out / "runs.csv").string());
  if (!c.merge_no_plots) render_figures(c.merge_out, c.merge_out, c.merge_figures);
  return print_summary_headline(c.merge_out, false);
}

}  // namespace

void add_set_option(CLI::App* command, std::vector<std::string>& assignments) {
  command->add_option("--set", assignments,
                      "Change one scenario value, KEY=VALUE with KEY a dotted path such as "
                      "simulation.horizon, initial.eta[2], disturbance.delta[0].cos.phi, "
                      "controllers.fdo-ntsmc.fdo.L, vehicle.m; VALUE is YAML (repeatable)");
}

std::shared_ptr<StudyCommands> add_study_commands(CLI::App& app) {
  auto c = std::make_shared<StudyCommands>();
  c->study = app.add_subcommand(
      "study",
      "Run a study (Monte Carlo draws and grids over a scenario); write runs.csv, "
      "summary.json, summary.md, summary-detail.md, timing.json");
  CLI::App* s = c->study;
  s->add_option("study", c->study_file, "Study YAML file (see docs/studies.md)")->required();
  s->add_option("--out", c->out, "Output folder (created if missing)")->required();
  c->runs_option =
      s->add_option("--runs", c->runs, "Draws per grid point (replaces the file's runs:)");
  c->seed_option = s->add_option("--seed", c->seed, "Seed (replaces the file's seed:)");
  s->add_option("--jobs", c->jobs, "Worker threads (results do not depend on it)");
  s->add_option("--controller", c->controllers,
                "Run only this controller (repeatable; replaces the file's controllers:)");
  s->add_flag("--resume", c->resume,
              "Continue the study in --out: rows present are kept, the rest are run");
  s->add_option("--shard", c->shard,
                "K/N: run only the indices with index % N == K - 1 (combine with merge)");
  s->add_option("--keep-logs", c->keep_logs,
                "Keep the time series of each controller's K best and K worst runs (by ITAE "
                "summed over the DOFs) in DIR/logs/");
  s->add_flag("--no-plots", c->no_plots, "Do not draw figures or report.html");
  add_formats_option(*s, c->figures.formats);
  add_set_option(s, c->assignments);
  s->add_option("--bootstrap", c->resamples,
                "Bootstrap resamples of the summary's CIs (at least 200)")
      ->capture_default_str();

  c->merge = app.add_subcommand("merge",
                                "Combine the runs.csv of a study's shards and write the summaries");
  c->merge->add_option("dirs", c->merge_dirs, "The shards' output folders")->required();
  c->merge->add_option("--out", c->merge_out, "Output folder")->required();
  c->merge->add_option("--bootstrap", c->merge_resamples, "Bootstrap resamples (at least 200)")
      ->capture_default_str();
  c->merge->add_option("--jobs", c->merge_jobs, "Threads for the summary");
  c->merge->add_flag("--no-plots", c->merge_no_plots, "Do not draw figures or report.html");
  add_formats_option(*c->merge, c->merge_figures.formats);
  return c;
}

std::optional<int> run_study_commands(const StudyCommands& commands) {
  if (*commands.study) return command_study(commands);
  if (*commands.merge) return command_merge(commands);
  return std::nullopt;
}

Scenario paper_scenario(int condition, const fs::path& scenarios_dir,
                        const std::vector<std::string>& assignments) {
  const fs::path file = fmt::format("condition{}.yaml", condition);
  if (scenarios_dir.empty()) {
    if (assignments.empty()) return builtin_paper_scenario(condition);
    const std::string path = (fs::path("scenarios/paper") / file).string();
    YAML::Node tree = self_contained_scenario_tree(std::string(*builtin_file(path)), path,
                                                   "scenarios/paper", builtin_file_reader());
    apply_assignments(tree, assignments, "--set (scenario " + path + ")");
    Scenario s = scenario_from_tree(tree, path + " (with --set)");
    return s;
  }
  return load_scenario_file_with(scenarios_dir / file, assignments);
}

}  // namespace uuvtrack::cli
