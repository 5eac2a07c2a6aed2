#pragma once
// The `study` and `merge` subcommands, and `--set KEY=VALUE` for `run` and `paper`.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uuvtrack/simulation/scenario.h"

namespace uuvtrack::cli {

struct StudyCommands;

/// Adds `study` and `merge` to `app`; the result holds their options (keep it until run).
std::shared_ptr<StudyCommands> add_study_commands(CLI::App& app);

/// Runs `study` or `merge` if one was chosen and returns its exit code (0 ok, 2 bad input);
/// nullopt otherwise. Throws InputError for bad input (main prints it and exits 2).
std::optional<int> run_study_commands(const StudyCommands& commands);

/// Adds the repeatable `--set KEY=VALUE` option to a subcommand.
void add_set_option(CLI::App* command, std::vector<std::string>& assignments);

/// Paper condition n (1-3) from `scenarios_dir` (empty: the built-in files), with `--set`
/// assignments applied (none: exactly as before).
Scenario paper_scenario(int condition, const std::filesystem::path& scenarios_dir,
                        const std::vector<std::string>& assignments);

}  // namespace uuvtrack::cli
