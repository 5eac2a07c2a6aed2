#pragma once
/// Loading and validating scenario and vehicle files (YAML). Every problem is an InputError
/// naming the file, the key, the line, the value and what was expected; nothing is guessed.
/// The formats are documented in README.md ("Scenario files", "Vehicle files").

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/simulation/scenario.h"

namespace uuvtrack {

/// Returns a file's text, or nullopt when it cannot be read.
using FileReader = std::function<std::optional<std::string>(const std::filesystem::path&)>;

/// Reads a regular file from the file system (see input_file.h: no FIFO, device, or file
/// over 16 MiB).
std::optional<std::string> read_text_file(const std::filesystem::path& path);

/// A scenario from a file; its `vehicle:` path is relative to the file's folder.
Scenario load_scenario_file(const std::filesystem::path& path);

/// A scenario from YAML (or JSON) text. `origin` names it in messages; relative vehicle
/// paths are resolved against `base_dir` and read with `reader`.
Scenario load_scenario_text(const std::string& text, const std::string& origin,
                            const std::filesystem::path& base_dir,
                            const FileReader& reader = read_text_file);

/// The same from a YAML tree in memory (a study's run: its base scenario's tree with values
/// set), whose YAML is `text` (kept as source_text): checked as parsed text is (duplicate keys,
/// nesting, UTF-8), then loaded without parsing `text` again. Messages give no line numbers:
/// the tree has none of its own.
Scenario load_scenario_node(const YAML::Node& root, const std::string& text,
                            const std::string& origin, const std::filesystem::path& base_dir,
                            const FileReader& reader = read_text_file);

/// One controller from the text of its body in a scenario's `controllers:` map, YAML or JSON,
/// e.g. `{"type": "fdo-ntsmc", "ntsmc": {"kappa": 3.6}, "fdo": {"L": [30, 30, 30, 30, 30]}}`
/// (empty text: the defaults). `name` is its name, and its type unless the body has `type:`.
/// Checked by the code that checks a scenario's controllers, with the same messages, except
/// that keys are relative to the body ("<origin>: key 'ntsmc.q': value ...: expected ...")
/// and a one-line text gets no line numbers. `plant` gives the DOF set and the default model;
/// a `model: {vehicle: FILE}` is read relative to the current folder.
ControllerConfig load_controller_config_text(const std::string& name, const std::string& text,
                                             const std::string& origin,
                                             const VehicleParameters& plant);

/// A gain section of a controller's body (e.g. "ntsmc") and the gains it holds.
struct ControllerGainSection {
  std::string name;
  std::vector<std::string> keys;
};

/// The gain sections a controller of `type` takes, in order: fdo-ntsmc: ntsmc {p, q, k,
/// alpha, kappa} and fdo {beta1, beta2, beta3, L}; ntsmc: ntsmc; bsmc: bsmc {c1, c2, eps,
/// phi}. Empty for an unknown type.
std::vector<ControllerGainSection> controller_gain_sections(const std::string& type);

/// A vehicle file; its warnings (W far from m g without `W_differs_from_mg:`) are appended to
/// `warnings` when given.
VehicleParameters load_vehicle_file(const std::filesystem::path& path,
                                    std::vector<std::string>* warnings = nullptr);
VehicleParameters load_vehicle_text(const std::string& text, const std::string& origin,
                                    std::vector<std::string>* warnings = nullptr);

/// What a YAML file holds, judged by its top-level keys: "vehicle", "scenario" or "study"
/// (a study file names its scenario under `scenario:`).
/// Throws InputError when it is neither or does not parse.
std::string detect_file_kind(const std::filesystem::path& path);

}  // namespace uuvtrack
