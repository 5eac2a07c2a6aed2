#pragma once
/// The files built into the library: the paper's scenarios, its vehicle and its tables.

#include <optional>
#include <string>
#include <string_view>

#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/io/scenario_loader.h"

namespace uuvtrack {

/// The text of a built-in file by its path in the source tree
/// (e.g. "scenarios/paper/condition1.yaml"), or nullopt.
std::optional<std::string_view> builtin_file(const std::string& relative_path);

/// A FileReader over the built-in files (paths relative to the source tree, normalised), for
/// load_scenario_text on built-in or edited built-in scenarios.
FileReader builtin_file_reader();

/// The paper's condition n (1, 2 or 3) from the built-in scenario files.
Scenario builtin_paper_scenario(int condition);

}  // namespace uuvtrack
