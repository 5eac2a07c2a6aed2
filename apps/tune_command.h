#pragma once
/// `uuvtrack tune`: tunes one controller of a scenario (src/study/tuner.cpp) and writes the best
/// gains (tuned.yaml), the objective's history (history.csv) and a report (report.md).

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <string>

#include "uuvtrack/simulation/scenario.h"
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

  void add_to(CLI::App& app);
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
};

/// Adds the subcommand to `app`. The command object holds the parsed options (keep it alive).
std::unique_ptr<TuneCommand> add_tune_command(CLI::App& app);

/// Writes DIR/tuned.yaml, DIR/history.csv and DIR/report.md of a tuning result, and returns
/// the tuned run (the start run is `start_run`).
RunResult write_tune_outputs(const std::filesystem::path& dir, const Scenario& s,
                             const TuneResult& result, const RunResult& start_run);

}  // namespace uuvtrack::cli
