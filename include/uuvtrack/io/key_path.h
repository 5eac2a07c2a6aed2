#pragma once
/// Dotted key paths into a scenario's YAML tree, shared by `--set KEY=VALUE` and a study's
/// `vary:` keys: `vehicle.m`, `simulation.horizon`, `initial.eta[2]`,
/// `disturbance.delta[0].cos.phi`, `controllers.fdo-ntsmc.fdo.L[1]`.
///
/// A path is map keys separated by dots, each optionally followed by list indices `[i]`
/// (0-based). Rules:
/// - Every step must exist, except that the last key may be created in a map that exists when
///   the scenario loader accepts that key there (e.g. `simulation.settling_time` in a
///   `simulation:` map that lacks it). Anything else is an InputError naming the key, the
///   nearest existing prefix and what that prefix holds.
/// - A per-DOF gain written as one number (`L: 30`) and addressed with an index
///   (`controllers.fdo-ntsmc.fdo.L[1]`) reads as that number, and setting it first expands the
///   number to a list of one copy per DOF of the scenario's vehicle (its DOF set: the paper's
///   five, all six, ...), then sets the element.
/// - Values of `--set` are YAML: `--set initial.eta=[1,2,3,0,0]` sets a list.

#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// One step of a path: a map key, or a list index.
struct KeyStep {
  std::string key;  ///< the map key (empty for an index step)
  int index = -1;   ///< the list index (-1 for a key step)
};

/// A parsed path. `where` names the path's origin in messages ("--set", "study.yaml:7").
std::vector<KeyStep> parse_key_path(const std::string& path, const std::string& where);

/// The number at `path` (written as a number or a constant expression such as -pi/3).
double key_number(const YAML::Node& root, const std::string& path, const std::string& where);

/// Whether `path` names a number that exists (or, for an index into a one-number gain, its
/// number); false for anything else, including a path that does not exist.
bool has_key_number(const YAML::Node& root, const std::string& path);

/// Sets `path` in `root` to a copy of `value` (see the rules in the header).
void set_key(YAML::Node root, const std::string& path, const YAML::Node& value,
             const std::string& where);

/// Splits "KEY=VALUE" and parses VALUE as YAML. `where` names it in messages ("--set").
std::pair<std::string, YAML::Node> parse_assignment(const std::string& assignment,
                                                    const std::string& where);

/// Applies each "KEY=VALUE" in order.
void apply_assignments(YAML::Node root, const std::vector<std::string>& assignments,
                       const std::string& where = "--set");

}  // namespace uuvtrack
