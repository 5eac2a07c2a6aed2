#pragma once
/// Reading a scenario's `reference:` section into a geometric reference (docs/references.md):
/// one of `circle`, `helix`, `lemniscate`, `waypoints` or `csv`; or `tau_d`, the paper's
/// Eq. 11 input, which the scenario loader reads itself. Every problem is an InputError
/// "file:line: key 'reference.helix.radius': value V: expected E".

#include <filesystem>
#include <memory>
#include <string>

#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/reference/trajectory.h"

namespace YAML {
class Node;
}

namespace uuvtrack {

namespace yaml_reading {
struct Where;
}

/// The reference described by `reference` (the section's node, `w` its place, e.g. key
/// "reference"), or nullptr when it is the paper's `tau_d` kind. A CSV's path is relative to
/// `base_dir` and read with `reader`.
std::shared_ptr<const Trajectory> load_trajectory(const yaml_reading::Where& w,
                                                  const YAML::Node& reference,
                                                  const std::filesystem::path& base_dir,
                                                  const FileReader& reader);

/// The same from the YAML text of the section's body, e.g. "helix: {center: [0, 0, 5],
/// radius: 2, period: 40, vertical_speed: 0.02}"; `origin` names it in messages, whose keys
/// start with "reference.".
std::shared_ptr<const Trajectory> load_trajectory_text(const std::string& text,
                                                       const std::string& origin,
                                                       const std::filesystem::path& base_dir,
                                                       const FileReader& reader = read_text_file);

}  // namespace uuvtrack
