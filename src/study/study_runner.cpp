#include "uuvtrack/study/study_runner.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <system_error>
#include <thread>
#include <tuple>
#include <vector>

#include "simulation/simulation_lanes.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/parallel.h"
#include "uuvtrack/io/atomic_file.h"
#include "uuvtrack/io/input_file.h"
#include "uuvtrack/io/folder_lock.h"
#include "uuvtrack/io/output_folder.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/io/scenario_tree.h"
#include "simulation/shared_input_tables.h"
#include "simulation/simulation_lanes.h"
#include "simulation/simulation_loop.h"
#include "uuvtrack/study/study_output.h"
#include "uuvtrack/study/study_rows.h"
#include "study/worker_trees.h"

namespace uuvtrack {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// A study folder is written in place (runs.csv grows as runs complete, --resume continues
/// it), not staged: `out` must be new, empty or a study's folder (not a run's, nor a user's);
/// it is created with uuvtrack's study marker, so that a later --resume or a re-run may write
/// it again, and locked, so that one process at a time writes it. Returns the lock.
std::unique_ptr<FolderLock> open_study_folder(const fs::path& out) {
  check_output_folder(out, "--out", OutputKind::Study);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec)
    throw OutputError(fmt::format("--out {}: cannot create the folder: {}", out.string(),
                                  ec.message()));
  write_file_atomic(out / kOutputMarker, kStudyMarkerText);
  return std::make_unique<FolderLock>(out);
}

/// Whether `path`, a file the study writes in its folder, exists; it must be a regular file
/// when it does (a planted symlink is never followed, a folder of that name never taken).
bool file_in_folder(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (!fs::exists(st)) return false;
  if (!fs::is_regular_file(st))
    throw InputError(fmt::format(
        "{}: {}: refusing to follow or replace it (a study's folder holds regular files only)",
        path.string(), fs::is_symlink(st) ? "a symbolic link" : "not a regular file"));
  return true;
}

/// The largest runs.csv read: a study's kMaxStudyRows rows of up to 4 kB of text each (a row of
/// the paper's study is about 1.2 kB). The input files' 16 MiB limit held only some 13,000 rows:
/// a 10,000-run study of three controllers failed at its last step.
constexpr std::size_t kMaxRunsCsvBytes = static_cast<std::size_t>(kMaxStudyRows) * 4096;

std::string read_or_fail(const fs::path& path, const std::string& what) {
  std::optional<std::string> text = read_regular_file(path, what, kMaxRunsCsvBytes);
  if (!text) throw InputError(fmt::format("{}: cannot read the {}", path.string(), what));
  return *text;
}

/// Appends to a file with a flush after each write, so that a killed process loses at most
/// the line it was writing.
class Appender {
 public:
  /// Opened without following a symlink (O_NOFOLLOW); the file must be a regular one.
  explicit Appender(const fs::path& path) : path_(path) {
    const int fd =
        ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0)
      throw OutputError(fmt::format("cannot append to {}: {}", path.string(),
                                    errno == ELOOP ? "a symbolic link (never followed)"
                                                   : std::strerror(errno)));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || !(f_ = ::fdopen(fd, "ab"))) {
      ::close(fd);
      throw OutputError(fmt::format("cannot append to {}: not a regular file", path.string()));
    }
  }
  ~Appender() {
    if (f_) std::fclose(f_);
  }
  Appender(const Appender&) = delete;
  Appender& operator=(const Appender&) = delete;
  void write(const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), f_) != text.size() || std::fflush(f_) != 0)
      throw std::runtime_error(fmt::format("cannot write {} (disk full?)", path_.string()));
  }

 private:
  fs::path path_;
  std::FILE* f_ = nullptr;
};

/// What makes two study.json the same study: everything but where the files were (a shard
/// run on another machine, or from another folder, names them differently).
bool same_study(const std::optional<std::string>& a, const std::string& b) {
  if (!a) return false;
  try {
    nlohmann::json ja = nlohmann::json::parse(*a), jb = nlohmann::json::parse(b);
    for (nlohmann::json* j : {&ja, &jb}) {
      j->erase("study_file");
      j->erase("scenario_file");
    }
    return ja == jb;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

/// A worker's shared inputs (shared_inputs.h), kept while the keys they depend on keep their
/// values: the reference while `reference`, `initial.eta_d`, `initial.nu_d`, `simulation` (and,
/// for an Eq. 11 reference without a vehicle of its own, `vehicle`) are unchanged; the
/// disturbance while `disturbance` and `simulation` are. A reference whose keys change is
/// made anew. A disturbance whose keys change is shared only between the run's controllers
/// when there are several, refilled in place (fresh memory costs more than computing delta).
class SharedInputsCache {
 public:
  SharedInputs get(const YAML::Node& tree, const Scenario& s) {
    if (!shared_inputs_fit(s.simulation, true, true)) return {};
    const YAML::Node reference = tree["reference"], initial = tree["initial"];
    const std::string timing = fmt::format("{}|{}|", dump(tree["simulation"]), s.dofs().bits());
    std::string reference_key = fmt::format("{}{}|{}|{}", timing, dump(reference),
                                            dump(initial["eta_d"]), dump(initial["nu_d"]));
    if (reference.IsMap() && !reference["vehicle"])
      reference_key += fmt::format("|{}", dump(tree["vehicle"]));
    const std::string disturbance_key = fmt::format("{}{}", timing, dump(tree["disturbance"]));
    if (!reference_ || reference_key != reference_key_) {
      reference_ = make_shared_reference(s);
      reference_key_ = reference_key;
    }
    const bool changed = disturbance_key != disturbance_key_;
    disturbance_key_ = disturbance_key;
    if (changed) {
      disturbance_filled_ = false;
      // A disturbance that differs from the last run's (a study varying its amplitudes or
      // phases) is evaluated from oscillators that every run of the same frequencies shares;
      // seen again in the next run, it is worth a table of delta itself.
      if (std::shared_ptr<const SharedOscillators> o = oscillators(s, timing))
        return {reference_, nullptr, o};
      // Otherwise, with one controller, computed as it goes (a table read once gains nothing).
      if (s.controllers.size() < 2) return {reference_, nullptr, nullptr};
    }
    if (!disturbance_filled_) {
      if (!disturbance_ || disturbance_.use_count() > 1)
        disturbance_ = std::make_shared<SharedDisturbance>();
      fill_shared_disturbance(s, *disturbance_);
      disturbance_filled_ = true;
    }
    return {reference_, disturbance_, nullptr};
  }

 private:
  std::shared_ptr<const SharedOscillators> oscillators(const Scenario& s,
                                                       const std::string& timing) {
    const std::optional<std::vector<double>> w = oscillator_frequencies(s.disturbance);
    if (!w || w->empty()) return nullptr;
    const std::string key = fmt::format("{}{}", timing, fmt::join(*w, ","));
    if (key != oscillators_key_) {
      oscillators_ = make_shared_oscillators(s);
      oscillators_key_ = key;
    }
    return oscillators_;
  }

  /// The node's structure and scalars in an unambiguous text (scalars length-prefixed): two
  /// nodes have the same key when, and only when, YAML::Dump would write them alike (up to
  /// style), at a fraction of its cost (no emitter, which tests each scalar for quoting).
  static std::string dump(const YAML::Node& node) {
    std::string key;
    append_key(node, key);
    return key;
  }
  static void append_key(const YAML::Node& node, std::string& key) {
    if (!node) {
      key += '~';
    } else if (node.IsScalar()) {
      const std::string& v = node.Scalar();
      fmt::format_to(std::back_inserter(key), "{}'{}", v.size(), v);
    } else if (node.IsSequence()) {
      key += '[';
      for (const YAML::Node& item : node) append_key(item, key);
      key += ']';
    } else if (node.IsMap()) {
      key += '{';
      for (const auto& item : node) {
        append_key(item.first, key);
        append_key(item.second, key);
      }
      key += '}';
    } else {
      key += '0';  // null
    }
  }
  std::shared_ptr<const SharedReference> reference_;
  std::shared_ptr<SharedDisturbance> disturbance_;  // refilled in place when no run holds it
  bool disturbance_filled_ = false;                  // holds the values of disturbance_key_
  std::shared_ptr<const SharedOscillators> oscillators_;
  std::string reference_key_, disturbance_key_, oscillators_key_;
};

/// The controllers of a study's run by name: the run's scenario's, or the extra ones (with the
/// base scenario's vehicle as their model).
class RunControllers {
 public:
  RunControllers(const Study& study, const std::vector<ExtraController>& extra) : extra_(extra) {
    if (extra.empty()) return;
    const Scenario base = scenario_from_tree(study.base_tree, study.file);
    for (const ExtraController& x : extra) {
      ControllerConfig c;
      c.name = x.name;
      c.type = "extra";
      c.model = base.vehicle;
      c.model_description = "the base scenario's vehicle (a controller given to the study)";
      configs_.push_back(c);
    }
  }

  /// Runs the controller `name` on the run's scenario.
  RunResult simulate(const Scenario& scenario, const std::string& name, long index,
                     const SharedInputs& inputs) const {
    const auto start = Clock::now();
    std::unique_ptr<SimulationLoop> sim = simulation(scenario, name, index, inputs);
    while (sim->step()) {
    }
    RunResult r = sim->take_result();
    r.wall_time_s = seconds_since(start);
    return r;
  }

  /// Whether `name` is a controller given to the study rather than the scenario's.
  bool is_extra(const std::string& name) const {
    return std::any_of(extra_.begin(), extra_.end(),
                       [&](const ExtraController& x) { return x.name == name; });
  }

  /// The simulation of the controller `name` on the run's scenario, not yet started.
  std::unique_ptr<SimulationLoop> simulation(const Scenario& scenario, const std::string& name,
                                         long index, const SharedInputs& inputs) const {
    const auto run_index = static_cast<std::uint64_t>(index);
    if (const ControllerConfig* c = scenario.find_controller(name))
      return std::make_unique<SimulationLoop>(scenario, *c, run_index, inputs);
    for (size_t k = 0; k < extra_.size(); ++k) {
      if (extra_[k].name == name)
        return std::make_unique<SimulationLoop>(scenario, configs_[k], extra_[k].make(configs_[k]),
                                            run_index, inputs);
    }
    throw std::logic_error("study: no controller named " + name);
  }

 private:
  const std::vector<ExtraController>& extra_;
  std::vector<ControllerConfig> configs_;
};

/// The best and worst k runs of each controller by summed ITAE, simulated again with their
/// logs written to dir/logs/<controller>/ (see keep_study_logs).
long keep_logs_of(const Study& study, const fs::path& dir, const RunsTable& table, int k, int jobs,
                  const std::vector<ExtraController>& extra_controllers) {
  const RunControllers run_controllers(study, extra_controllers);
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(table.columns.begin(), table.columns.end(), name) -
                               table.columns.begin());
  };
  const size_t status = column("status"), diverged_at = column("diverged_at_s");
  std::vector<size_t> itae;
  for (size_t c = 0; c < table.columns.size(); ++c)
    if (table.columns[c].starts_with("ITAE_")) itae.push_back(c);

  struct Kept {
    std::string controller, rank;
    long index;
    bool diverged;
    double score;
  };
  std::vector<Kept> kept;
  for (const std::string& controller : study.controllers) {
    // (diverged, key, index): key is -diverged_at for diverged runs, the ITAE sum otherwise;
    // ascending order is best first.
    std::vector<std::tuple<bool, double, long>> ranked;
    for (const RunsTable::Row& r : table.rows) {
      if (r.controller != controller) continue;
      const bool div = r.fields[status] != "ok";
      double key = 0;
      if (div) {
        key = -std::stod(r.fields[diverged_at]);
      } else {
        for (size_t c : itae) key += r.fields[c].empty() ? 0.0 : std::stod(r.fields[c]);
      }
      ranked.emplace_back(div, key, r.index);
    }
    std::sort(ranked.begin(), ranked.end());
    const size_t n = ranked.size();
    const size_t best = std::min<size_t>(static_cast<size_t>(k), n);
    const size_t worst = std::min<size_t>(static_cast<size_t>(k), n - best);
    for (size_t i = 0; i < best; ++i) {
      const auto& [div, key, index] = ranked[i];
      kept.push_back({controller, fmt::format("best-{}", i + 1), index, div, div ? -key : key});
    }
    for (size_t i = 0; i < worst; ++i) {
      const auto& [div, key, index] = ranked[n - 1 - i];
      kept.push_back({controller, fmt::format("worst-{}", i + 1), index, div, div ? -key : key});
    }
  }
  // Logs of an earlier ranking (before a --resume) must not stay beside the new ones.
  fs::remove_all(dir / "logs");
  for (const std::string& controller : study.controllers)
    fs::create_directories(dir / "logs" / controller);
  const size_t workers = std::min<size_t>(static_cast<size_t>(std::max(jobs, 1)), kept.size());
  WorkerTrees trees(study, static_cast<int>(workers));
  const auto keep = [&](int worker, const Kept& kp) {
    const StudyRun run = study_run(study, kp.index);
    const Scenario scenario = study_run_scenario(study, run, trees.tree_of(worker, run));
    const RunResult r = run_controllers.simulate(scenario, kp.controller, kp.index, {});
    write_file_atomic(dir / "logs" / kp.controller / fmt::format("run-{}.csv", kp.index),
                      log_csv(scenario, r));
  };
  // A controller given to the study may be one object (a Python one): its runs on this thread,
  // one after another, after the others' on the workers.
  parallel_for_by_worker(kept.size(), jobs, [&](int worker, size_t i) {
    if (!run_controllers.is_extra(kept[i].controller)) keep(worker, kept[i]);
  });
  for (const Kept& kp : kept)
    if (run_controllers.is_extra(kp.controller)) keep(0, kp);  // the workers have ended
  for (const std::string& controller : study.controllers) {
    std::string list =
        "# score: ITAE summed over the DOFs; for a diverged run, the divergence time in s\n"
        "rank,index,status,score\n";
    for (const Kept& kp : kept)
      if (kp.controller == controller)
        list += fmt::format("{},{},{},{}\n", kp.rank, kp.index, kp.diverged ? "diverged" : "ok",
                            kp.score);
    write_file_atomic(dir / "logs" / controller / "kept.csv", list);
  }
  return static_cast<long>(kept.size());
}

/// summary.md, summary-detail.md and summary.json of the study described by `json` (its study.json) with the rows
/// of `table` (its runs.csv), checked against it.
void write_summaries(const fs::path& dir, const std::string& json, const RunsTable& table,
                     int resamples, int jobs) {
  const StudyInfo info = study_info_from_json(json, (dir / "study.json").string());
  check_study_rows(table, study_rows_from_json(json, (dir / "study.json").string()),
                   (dir / "runs.csv").string());
  const StudySummary summary = summarize_study(table, info, resamples, jobs);
  write_file_atomic(dir / "summary.md", summary_markdown(summary));
  write_file_atomic(dir / "summary-detail.md", summary_detail_markdown(summary));
  write_file_atomic(dir / "summary.json", summary_json(summary));
}

}  // namespace

void check_merge_options(int resamples, int jobs) {
  if (jobs < 1 || jobs > kMaxJobs)
    throw InputError(
        fmt::format("--jobs {}: expected a number of threads from 1 to {}", jobs, kMaxJobs));
  if (resamples < kMinimumResamples || resamples > kMaxBootstrapResamples)
    throw InputError(fmt::format(
        "--bootstrap {}: expected a number of resamples from {} to {} (fewer make the CIs' "
        "endpoints noisy; each statistic's bootstrap holds one number per resample: {:.3g} MB "
        "on each thread at {})",
        resamples, kMinimumResamples, kMaxBootstrapResamples, 8.0 * resamples / 1e6, resamples));
}

void check_study_options(const StudyOptions& options) {
  check_merge_options(options.resamples, options.jobs);
  if (options.shards < 1 || options.shard < 1 || options.shard > options.shards)
    throw InputError(
        fmt::format("--shard {}/{}: expected K/N with 1 <= K <= N", options.shard, options.shards));
  if (options.keep_logs < 0 || options.keep_logs > kMaxKeptLogs)
    throw InputError(fmt::format(
        "--keep-logs {}: expected a number of runs from 0 to {} (each kept run is simulated "
        "again and its whole time series written, for every controller, best and worst)",
        options.keep_logs, kMaxKeptLogs));
}

size_t indices_per_take(size_t todo, int jobs) {
  const size_t per_worker = todo / static_cast<size_t>(std::max(1, jobs));
  return std::clamp<size_t>(per_worker, 1, kRunLanes);
}

StudyOutcome run_study(const Study& study, const fs::path& out, const StudyOptions& options) {
  const Clock::time_point t0 = Clock::now();
  check_study_options(options);
  const std::unique_ptr<FolderLock> folder_lock = open_study_folder(out);
  const fs::path csv = out / "runs.csv";
  const std::string description = study_json(study);
  const std::string header = runs_csv_header(study);

  StudyOutcome outcome;
  std::set<std::pair<long, std::string>> done;
  bool need_header = true;
  // runs.csv's text as it stands in the file, kept in memory while the study runs: the sort,
  // the summaries and the kept logs read it from here, not from the file again.
  std::string csv_text;
  std::error_code ec;
  for (const char* name : {"study.json", "study.yaml", "timing.json", "summary.json",
                           "summary.md", "summary-detail.md"})
    file_in_folder(out / name);
  if (file_in_folder(csv)) {
    if (!options.resume && !file_in_folder(out / "summary.json"))
      throw InputError(fmt::format(
          "--out {}: holds an unfinished study (runs.csv but no summary.json): add --resume to "
          "continue it, or choose another folder",
          out.string()));
    if (!options.resume) {
      // An earlier, complete study: replaced as a whole, as `run` replaces its folder. The new
      // one is written beside it and swapped in when complete; until then (and when it fails or
      // is cancelled) --out holds the earlier study, locked against other writers.
      StagedFolder staged(out, "--out", OutputKind::Study);
      StudyOutcome o;
      try {
        o = run_study(study, staged.path(), options);
      } catch (const StudyCancelled&) {
        throw StudyCancelled(fmt::format(
            "study cancelled: {} is left as it was (the earlier study; the new one, written "
            "beside it, is removed)",
            out.string()));
      }
      staged.commit();
      return o;
    }
    const std::optional<std::string> old = read_text_file(out / "study.json");
    if (!same_study(old, description))
      throw InputError(fmt::format(
          "--resume: {} was written by a different study (its study.json differs from this "
          "one's: the same study file, --runs, --seed, --controller and --set are needed)",
          out.string()));
    std::string text = read_or_fail(csv, "runs.csv");
    const size_t last_newline = text.rfind('\n');
    const size_t valid = last_newline == std::string::npos ? 0 : last_newline + 1;
    if (valid < text.size()) {  // a line torn by a kill: drop it, its run is done again
      fs::resize_file(csv, valid);
      text.resize(valid);
    }
    if (!text.empty()) {
      need_header = false;
      const RunsTable table = parse_runs_csv(text, csv.string());
      if (text.substr(0, text.find('\n') + 1) != header)
        throw InputError(
            fmt::format("--resume: {}: the header differs from this study's", csv.string()));
      check_study_rows(table, study, csv.string());
      for (const RunsTable::Row& r : table.rows) done.insert({r.index, r.controller});
      csv_text = std::move(text);
    }
  }
  write_file_atomic(out / "study.json", description);
  write_file_atomic(out / "study.yaml", study.source_text);

  // The indices of this shard that still miss a row.
  std::vector<long> todo;
  for (long i = options.shard - 1; i < study.run_count(); i += options.shards) {
    bool complete = true;
    for (const std::string& c : study.controllers) {
      if (done.count({i, c}))
        ++outcome.rows_skipped;
      else
        complete = false;
    }
    if (!complete) todo.push_back(i);
  }

  const RunControllers run_controllers(study, options.extra_controllers);
  std::map<std::string, double> simulated_s;  // per controller, this session
  {
    Appender appender(csv);
    if (need_header) {
      appender.write(header);
      csv_text = header;
    }
    std::mutex write_mutex;
    std::atomic<bool> stop{false}, polled_cancel{false};
    std::exception_ptr error;
    const int jobs = std::max(1, options.jobs);
    const size_t take = indices_per_take(todo.size(), jobs);
    // With options.poll, the study's own controllers run on `jobs` workers and the extra ones
    // on this thread (which polls between their runs and, once done, while it waits); without
    // it, every worker runs every controller. An index is done when all its parts are.
    const bool split = static_cast<bool>(options.poll);
    const bool has_extra = !options.extra_controllers.empty();
    std::vector<int> parts_left(todo.size(), split && has_extra ? 2 : 1);
    const auto cancelled = [&] {
      return polled_cancel.load() || (options.cancel && options.cancel->load());
    };
    enum class Part { All, Builtin, Extra };
    // Worker w sets its runs' values in trees.tree_of(w, run) (worker 0 is this thread).
    WorkerTrees trees(study, split ? jobs + 1 : jobs);
    const auto worker = [&](int w, Part part, std::atomic<size_t>& next, size_t per_take) {
      SharedInputsCache shared;
      while (!stop) {
        if (cancelled()) return;
        if (part == Part::Extra && options.poll && options.poll()) {
          polled_cancel = true;
          return;
        }
        // `take` indices at a time: each controller's runs on them are stepped together,
        // their plants in vector lanes (simulation_lanes.h), with the bits of each run alone.
        const size_t k0 = next.fetch_add(per_take);
        if (k0 >= todo.size()) return;
        const size_t count = std::min(todo.size() - k0, per_take);
        try {
          std::vector<StudyRun> runs;
          std::vector<Scenario> scenarios;
          std::vector<SharedInputs> inputs;
          scenarios.reserve(count);  // the simulations hold references to them
          for (size_t b = 0; b < count; ++b) {
            runs.push_back(study_run(study, todo[k0 + b]));
            YAML::Node& tree = trees.tree_of(w, runs[b]);
            scenarios.push_back(study_run_scenario(study, runs[b], tree));
            // Metrics only: the log keeps the first and last rows (metrics use every step).
            scenarios[b].simulation.log_decimation = std::numeric_limits<int>::max();
            inputs.push_back(shared.get(tree, scenarios[b]));
          }
          std::vector<std::string> rows(count);
          std::vector<std::vector<std::pair<std::string, double>>> times(count);
          std::vector<long> diverged(count, 0);
          for (const std::string& name : study.controllers) {
            const bool extra = run_controllers.is_extra(name);
            if ((part == Part::Builtin && extra) || (part == Part::Extra && !extra)) continue;
            if (extra) {
              // A controller given to the study may be one object serving run after run (a
              // Python one is, reset at each run's start): its runs one after another, never
              // interleaved in lanes.
              for (size_t b = 0; b < count; ++b) {
                if (done.count({runs[b].index, name})) continue;
                const RunResult r =
                    run_controllers.simulate(scenarios[b], name, runs[b].index, inputs[b]);
                rows[b] += runs_csv_row(runs[b], r);
                times[b].push_back({name, r.wall_time_s});
                diverged[b] += r.status == RunStatus::Diverged;
              }
              continue;
            }
            std::vector<std::unique_ptr<SimulationLoop>> sims;
            std::vector<SimulationLoop*> group;
            std::vector<size_t> of;  // sims[i] runs on runs[of[i]]
            for (size_t b = 0; b < count; ++b) {
              if (done.count({runs[b].index, name})) continue;
              sims.push_back(run_controllers.simulation(scenarios[b], name, runs[b].index,
                                                        inputs[b]));
              group.push_back(sims.back().get());
              of.push_back(b);
            }
            if (sims.empty()) continue;
            const auto start = Clock::now();
            run_in_lanes(group);
            // The group's time, shared evenly: its runs took their steps together.
            const double each = seconds_since(start) / static_cast<double>(sims.size());
            for (size_t i = 0; i < sims.size(); ++i) {
              RunResult r = sims[i]->take_result();
              r.wall_time_s = each;
              rows[of[i]] += runs_csv_row(runs[of[i]], r);
              times[of[i]].push_back({name, each});
              diverged[of[i]] += r.status == RunStatus::Diverged;
            }
          }
          std::lock_guard<std::mutex> lock(write_mutex);
          for (size_t b = 0; b < count; ++b) {
            appender.write(rows[b]);
            csv_text += rows[b];
            outcome.rows_written += static_cast<long>(times[b].size());
            outcome.rows_diverged += diverged[b];
            for (const auto& [name, t] : times[b]) simulated_s[name] += t;
            if (--parts_left[k0 + b] > 0) continue;
            ++outcome.indices_run;
            if (options.progress)
              options.progress(
                  {outcome.indices_run, static_cast<long>(todo.size()), seconds_since(t0)});
          }
        } catch (...) {
          std::lock_guard<std::mutex> lock(write_mutex);
          if (!error) error = std::current_exception();
          stop = true;
        }
      }
    };
    std::atomic<size_t> next{0}, next_extra{0};
    if (!split) {
      run_workers(jobs, [&](int w) { worker(w, Part::All, next, take); });
    } else {
      // Worker 0 is this thread: the extra controllers, then polling while the others run.
      std::atomic<int> running{jobs};
      run_workers(jobs + 1, [&](int w) {
        if (w > 0) {
          worker(w, Part::Builtin, next, take);
          --running;
          return;
        }
        if (has_extra) worker(0, Part::Extra, next_extra, 1);
        while (running > 0) {
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          if (!polled_cancel && options.poll()) polled_cancel = true;
        }
      });
    }
    if (error) std::rethrow_exception(error);
    if (cancelled())
      throw StudyCancelled(
          fmt::format("study cancelled: {} of {} run indices done; continue with "
                      "--resume in {}",
                      outcome.indices_run, todo.size(), out.string()));
  }

  // The canonical, sorted runs.csv, then the summaries.
  RunsTable table = parse_runs_csv(csv_text, csv.string());
  csv_text = std::string();
  sort_runs_table(table);
  write_file_atomic(csv, sorted_runs_csv(table));
  outcome.rows_total = static_cast<long>(table.rows.size());
  const Clock::time_point summary_t0 = Clock::now();
  write_summaries(out, description, table, options.resamples, options.jobs);
  if (options.keep_logs > 0)
    keep_logs_of(study, out, table, options.keep_logs, options.jobs, options.extra_controllers);
  outcome.wall_time_s = seconds_since(t0);

  nlohmann::ordered_json per_controller = nlohmann::ordered_json::object();
  for (const auto& [name, t] : simulated_s) per_controller[name] = t;
  const nlohmann::ordered_json timing{
      {"wall_time_s", outcome.wall_time_s},
      {"summary_time_s", seconds_since(summary_t0)},
      {"jobs", options.jobs},
      {"shard", fmt::format("{}/{}", options.shard, options.shards)},
      {"indices_run", outcome.indices_run},
      {"rows_written", outcome.rows_written},
      {"rows_skipped", outcome.rows_skipped},
      {"simulation_time_s", per_controller},
      {"runs_per_s", outcome.indices_run / std::max(outcome.wall_time_s, 1e-9)}};
  write_file_atomic(out / "timing.json", timing.dump(2) + "\n");
  return outcome;
}

bool study_replaces_folder(const fs::path& out, bool resume) {
  std::error_code ec;
  return !resume &&
         fs::is_regular_file(fs::symlink_status(out / "runs.csv", ec)) &&
         fs::is_regular_file(fs::symlink_status(out / "summary.json", ec));
}

long keep_study_logs(const Study& study, const fs::path& dir, int k, int jobs,
                     const std::vector<ExtraController>& extra_controllers) {
  const RunsTable table =
      parse_runs_csv(read_or_fail(dir / "runs.csv", "runs.csv"), (dir / "runs.csv").string());
  return keep_logs_of(study, dir, table, k, jobs, extra_controllers);
}


void write_study_summaries(const fs::path& dir, int resamples, int jobs) {
  write_summaries(dir, read_or_fail(dir / "study.json", "study.json"),
                  parse_runs_csv(read_or_fail(dir / "runs.csv", "runs.csv"),
                                 (dir / "runs.csv").string()),
                  resamples, jobs);
}

long merge_study_dirs(const std::vector<fs::path>& dirs, const fs::path& out, int resamples,
                      int jobs, bool replace_same_study) {
  if (dirs.empty()) throw InputError("merge: expected at least one study folder");
  check_merge_options(resamples, jobs);
  std::string description, header;
  std::map<std::pair<long, std::string>, std::pair<std::string, fs::path>> rows;
  RunsTable merged;
  std::error_code ec;
  // Each folder read stays locked until the merge ends: a study still writing it (a shard not
  // done, a --resume) is refused, and none can start meanwhile.
  std::vector<std::unique_ptr<FolderReadLock>> read_locks;
  for (const fs::path& dir : dirs) {
    if (fs::exists(out, ec) && fs::equivalent(dir, out, ec))
      throw InputError(fmt::format(
          "merge: --out {}: is one of the folders merged: the merged study needs a folder of "
          "its own (a shard's timing.json and logs/ would stay beside it); choose a new one",
          out.string()));
    const fs::path json = dir / "study.json";
    const fs::path csv = dir / "runs.csv";
    if (fs::is_directory(dir, ec)) read_locks.push_back(std::make_unique<FolderReadLock>(dir));
    if (!fs::exists(json, ec) || !fs::exists(csv, ec))
      throw InputError(
          fmt::format("merge: {}: not a study folder (expected study.json and "
                      "runs.csv)",
                      dir.string()));
    const std::string d = read_or_fail(json, "study.json");
    if (description.empty()) description = d;
    if (!same_study(d, description))
      throw InputError(fmt::format("merge: {}: a different study from {} (study.json differs)",
                                   json.string(), (dirs[0] / "study.json").string()));
    const std::string text = read_or_fail(csv, "runs.csv");
    const RunsTable table = parse_runs_csv(text, csv.string());
    check_study_rows(table, study_rows_from_json(description, json.string()), csv.string());
    const std::string h = text.substr(0, text.find('\n') + 1);
    if (header.empty()) {
      header = h;
      merged.columns = table.columns;
    }
    if (h != header)
      throw InputError(fmt::format("merge: {}: the header differs from {}'s", csv.string(),
                                   (dirs[0] / "runs.csv").string()));
    for (const RunsTable::Row& r : table.rows) {
      const auto key = std::make_pair(r.index, r.controller);
      const auto it = rows.find(key);
      if (it == rows.end()) {
        rows.emplace(key, std::make_pair(r.line, dir));
        merged.rows.push_back(r);
      } else if (it->second.first != r.line) {
        throw InputError(fmt::format(
            "merge: run {} of '{}' differs between {} and {}: the same run must give the same "
            "row (different builds?)",
            r.index, r.controller, it->second.second.string(), csv.string()));
      }
    }
  }
  const std::unique_ptr<FolderLock> folder_lock = open_study_folder(out);
  const bool replaceable =
      replace_same_study && same_study(read_text_file(out / "study.json"), description);
  if (!replaceable && file_in_folder(out / "runs.csv"))
    throw InputError(fmt::format(
        "--out {}: holds a runs.csv that is not among the folders merged: choose an empty "
        "folder",
        out.string()));
  write_file_atomic(out / "study.json", description);
  if (const std::optional<std::string> yaml = read_text_file(dirs[0] / "study.yaml"))
    write_file_atomic(out / "study.yaml", *yaml);
  sort_runs_table(merged);
  write_file_atomic(out / "runs.csv", sorted_runs_csv(merged));
  write_summaries(out, description, merged, resamples, jobs);
  return static_cast<long>(merged.rows.size());
}

}  // namespace uuvtrack
