#pragma once
/// Running a study into an output folder (study_output.h), on threads, in shards, resumably;
/// and merging shards' folders.
///
/// Each worker thread takes the next run indices (indices_per_take of them) from an atomic
/// counter, builds and loads those runs' scenarios itself (so no scenario, and no muParser expression with its mutable `t`, is
/// shared between threads), runs each controller, and appends the rows to runs.csv under a
/// lock, flushing after each. A run's rows depend only on (study, seed, index). When all runs
/// are done, runs.csv is rewritten sorted (sorted_runs_csv) and the summaries are written.
/// Studies keep metrics only: the runs' time series are not logged.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "uuvtrack/control/controller.h"
#include "uuvtrack/study/study_file.h"

namespace uuvtrack {

struct StudyProgress {
  long done = 0;   ///< run indices finished in this session
  long total = 0;  ///< run indices to do in this session
  double elapsed_s = 0;
};

/// A controller a study runs besides the scenario's (e.g. one written in Python): its name
/// (listed in Study::controllers too, after the scenario's) and a factory called for each run
/// with the config it runs under (its name, type "extra", and as its nominal model the base
/// scenario's vehicle, as the scenario's controllers have when the plant varies).
struct ExtraController {
  std::string name;
  std::function<std::unique_ptr<Controller>(const ControllerConfig&)> make;
};

struct StudyOptions {
  int jobs = 1;          ///< worker threads
  long shard = 1;        ///< K of --shard K/N (1-based): run the indices with index % N == K - 1
  long shards = 1;       ///< N
  bool resume = false;   ///< continue the runs.csv in the folder (skip rows present)
  int resamples = 1000;  ///< bootstrap resamples of the summary
  int keep_logs = 0;     ///< K: keep the time series of each controller's K best and K worst runs
  /// Called after each finished run index (from a worker, under the writer's lock).
  std::function<void(const StudyProgress&)> progress;
  /// When set and true, workers take no further run index and run_study throws
  /// StudyCancelled once the runs in progress are written (the folder can be resumed).
  const std::atomic<bool>* cancel = nullptr;
  /// Controllers not in the scenario, run after its controllers in each run.
  std::vector<ExtraController> extra_controllers;
  /// When set, the thread that calls run_study runs no controller of the scenario: `jobs`
  /// workers do, while it runs the extra controllers (one run after another, in index order)
  /// and calls `poll` before each of their runs and every 50 ms while it waits for the
  /// workers. `poll` returning true cancels the study as `cancel` does. (Python's study():
  /// its controllers run on the calling thread, which also checks for Ctrl-C.)
  std::function<bool()> poll;
};

/// Limits checked before any run (check_study_options): threads, and bootstrap resamples (each
/// statistic's bootstrap holds one double per resample, on each thread).
inline constexpr int kMaxJobs = 1024;
inline constexpr int kMaxBootstrapResamples = 1'000'000;
/// Kept logs per controller and end (best, worst): each is a run simulated again and its whole
/// time series written.
inline constexpr int kMaxKeptLogs = 1000;

/// Checks the options against those limits (and shard K/N), naming the CLI flag (--jobs,
/// --bootstrap, --keep-logs, --shard), the value, the limit and what it would take. InputError.
void check_study_options(const StudyOptions& options);
/// The same for a merge's --bootstrap and --jobs.
void check_merge_options(int resamples, int jobs);

/// How many run indices a worker takes at a time: kRunLanes (plant_lanes.h), so that each
/// controller's runs on them step in vector lanes, but fewer when `todo` indices would
/// otherwise leave some of the `jobs` workers idle (10 runs on 8 jobs: 1 at a time). At least 1.
/// A run's rows do not depend on it.
size_t indices_per_take(size_t todo, int jobs);

/// run_study stopped by StudyOptions::cancel.
class StudyCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StudyOutcome {
  long indices_run = 0;    ///< run indices simulated in this session
  long rows_written = 0;   ///< rows appended in this session
  long rows_skipped = 0;   ///< rows already present (--resume)
  long rows_diverged = 0;  ///< diverged rows appended in this session
  long rows_total = 0;     ///< rows in runs.csv at the end
  double wall_time_s = 0;
};

/// Runs the study into `out` (created if missing; refused when it is another kind of folder:
/// a run's, a user's). A folder that holds an earlier, complete study (runs.csv and
/// summary.json) is replaced as a whole unless `resume` (study_replaces_folder); one that holds
/// an unfinished study (no summary.json) is refused unless `resume`. Refuses a resume whose
/// study.json differs, and rows read back that are not this study's (check_study_rows).
/// Holds the folder's lock (folder_lock.h) while it writes: FolderBusy when another process
/// writes it. Never follows a symlink in the folder. A run whose scenario does
/// not load stops the study with an InputError naming the run (rows written so far stay, and
/// --resume continues).
StudyOutcome run_study(const Study& study, const std::filesystem::path& out,
                       const StudyOptions& options);

/// Whether run_study would replace `out` as a whole: not `resume`, and `out` holds a complete
/// study (regular runs.csv and summary.json). The new study is then built beside it (staged)
/// and swapped in when complete; a failure or a signal leaves `out` as it was.
bool study_replaces_folder(const std::filesystem::path& out, bool resume);

/// The union of the shards' runs.csv in `dirs` (same study.json, same header; each row checked
/// against the study as check_study_rows does; a row present in several must be identical)
/// into `out`, with the summaries. Returns the rows written. `out` may not be one of `dirs`,
/// and may hold a runs.csv only with `replace_same_study` when its study.json is the same
/// study's (an MPI run merging its ranks again after --resume). `out` is locked while written
/// (FolderBusy when another process writes it).
long merge_study_dirs(const std::vector<std::filesystem::path>& dirs,
                      const std::filesystem::path& out, int resamples = 1000, int jobs = 1,
                      bool replace_same_study = false);

/// Keeps the time series of each controller's `k` best and `k` worst runs of the folder's
/// runs.csv: ranked by the sum over the DOFs of ITAE, diverged runs counting as the worst
/// (earliest divergence first). The runs are simulated again (a run depends only on its index)
/// and written as DIR/logs/CONTROLLER/run-INDEX.csv (docs/output-format.md's CSV), with
/// DIR/logs/CONTROLLER/kept.csv listing rank, index, status and score. Returns the files written.
long keep_study_logs(const Study& study, const std::filesystem::path& dir, int k, int jobs,
                     const std::vector<ExtraController>& extra_controllers = {});

/// Rewrites the summaries of a folder from its runs.csv and study.json.
void write_study_summaries(const std::filesystem::path& dir, int resamples, int jobs);

}  // namespace uuvtrack
