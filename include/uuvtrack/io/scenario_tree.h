#pragma once
/// A scenario as a YAML tree that can be edited (by `--set` or a study) and then loaded.
///
/// A self-contained tree holds everything the scenario needs: its `vehicle:` file is read and
/// inlined as a map (checked as a vehicle file first, so its errors name that file), and the
/// scenario's name is written in, so a changed copy loads anywhere and keeps its name.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/io/scenario_loader.h"

namespace uuvtrack {

/// Replaces a tree's `vehicle: PATH` (a file name, relative to `base_dir` or absolute) by the
/// vehicle file's contents, checked first (its own messages, naming its file). Also for a path
/// set by `--set vehicle=PATH`, which then resolves as the file's own key does.
void inline_vehicle_file(YAML::Node& tree, const std::string& origin,
                         const std::filesystem::path& base_dir,
                         const FileReader& reader = read_text_file);

/// The tree of a scenario's text, made self-contained: a `vehicle:` path (relative to
/// `base_dir`) is read with `reader` and inlined; a missing `name:` becomes the stem of
/// `origin`. A syntax error or an unreadable or invalid vehicle file is an InputError.
YAML::Node self_contained_scenario_tree(const std::string& text, const std::string& origin,
                                        const std::filesystem::path& base_dir,
                                        const FileReader& reader = read_text_file);

/// The self-contained tree of a scenario file.
YAML::Node scenario_tree_file(const std::filesystem::path& path);

/// The scenario of a self-contained tree, checked and loaded by load_scenario_node (its
/// `source_text`, copied into output folders, is the tree's YAML). `origin` names it in
/// messages.
Scenario scenario_from_tree(const YAML::Node& tree, const std::string& origin);
/// The same without `source_text` (empty): for a scenario that is run and never written, as a
/// study's runs are. Emitting the tree's YAML took a quarter of a study's work per run outside
/// the simulation.
Scenario scenario_from_tree_without_text(const YAML::Node& tree, const std::string& origin);

/// A scenario file with `--set KEY=VALUE` assignments applied (none: the file as it is,
/// loaded exactly as load_scenario_file does).
Scenario load_scenario_file_with(const std::filesystem::path& path,
                                 const std::vector<std::string>& assignments);

}  // namespace uuvtrack
