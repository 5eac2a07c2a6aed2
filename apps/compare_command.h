#pragma once
/// `uuvtrack compare`: tunes every controller of a scenario (or of the paper's three
/// conditions) with the same budget, objective and seed, then writes the usual run folder for
/// the scenario's gains (default/) and for the tuned ones (tuned/) side by side, each
/// controller's tuning (tune/NAME/) and a comparison table (comparison.md).

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>

#include "tune_command.h"

namespace uuvtrack::cli {

struct CompareCommand {
  CLI::App* app = nullptr;
  std::filesystem::path scenario, out;
  bool paper = false;
  bool all_types = false;
  TuneFlags flags;

  int run() const;
  /// `compare --study`: every controller tuned on the same training draws, with the same
  /// budget and seed, and scored on the same held-out draws.
  int run_study() const;
};

std::unique_ptr<CompareCommand> add_compare_command(CLI::App& app);

}  // namespace uuvtrack::cli
