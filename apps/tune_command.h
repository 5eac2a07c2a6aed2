#pragma once
/// `uuvtrack tune`: tunes one controller of a scenario (src/study/tuner.cpp) and writes the best
/// gains (tuned.yaml), the objective's history (history.csv) and a report (report.md).

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <string>

#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/study/study_file.h"
#include "uuvtrack/study/tuner.h"

namespace uuvtrack::cli {

/// The options tune and compare share: objective, weights, penalties, budget, seed.
struct TuneFlags {
  std::string objective = "ITAE";
  std::string weights;  ///< "x,y,z,..." one per DOF of the set; empty: all 1
  std::string penalty;  ///< "effort=W,chattering=W"; empty: none
  int budget = 60;
  unsigned seed = 1;
  bool per_dof = false;
  std::string horizon;  ///< non-empty: replaces the scenario's horizon, s (checked as it is)
  int match_paper = 0;  ///< 1-3: calibrate to the paper's Table N (tune only)
  std::string bounds;   ///< "SECTION.KEY=LO:HI,..."; empty: the registry's
  int jobs = 1;         ///< threads simulating the draws of an evaluation
  // Out of sample (--study): tuned on the first `train` draws, scored on the next `test`.
  std::filesystem::path study;
  long train = 10, test = 20;
  std::string aggregate = "mean";
  CLI::Option* train_option = nullptr;
  CLI::Option* test_option = nullptr;
  CLI::Option* aggregate_option = nullptr;

  void add_to(CLI::App& app);
  /// InputError when --train, --test or --aggregate is given without --study.
  void check_study_flags() const;
  /// The study file with --horizon applied as `--set simulation.horizon=T`.
  Study load_study() const;
  /// The options for a scenario with this DOF set; InputError naming the flag otherwise.
  TuneOptions options(DofSet dofs) const;
  /// The scenario file, or the paper's condition N (1-3) when `file` is empty, loaded with the
  /// horizon replaced when --horizon was given: checked as the scenario's own horizon is
  /// (finite, positive, at least one period, within the run limits), InputError naming
  /// --horizon otherwise.
  Scenario load(const std::filesystem::path& file, int paper_condition = 0) const;
};

struct TuneCommand {
  CLI::App* app = nullptr;
  std::filesystem::path scenario, out;
  std::string controller;
  TuneFlags flags;

  int run() const;
  /// `tune --study`: tuned on the training draws, scored on the held-out ones.
  int run_study() const;
};

/// Prints each gain that ended at a bound, on stderr ("warning: ... widen `bounds`?").
void print_bound_hits(const TuneResult& result);

/// Adds the subcommand to `app`. The command object holds the parsed options (keep it alive).
std::unique_ptr<TuneCommand> add_tune_command(CLI::App& app);

/// Writes DIR/tuned.yaml, DIR/history.csv and DIR/report.md of a tuning result, and returns
/// the tuned run (the start run is `start_run`).
RunResult write_tune_outputs(const std::filesystem::path& dir, const Scenario& s,
                             const TuneResult& result, const RunResult& start_run);

}  // namespace uuvtrack::cli
