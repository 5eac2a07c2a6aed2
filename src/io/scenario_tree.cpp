#include "uuvtrack/io/scenario_tree.h"

#include <fmt/format.h>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/key_path.h"
#include "io/yaml_reading.h"
#include "io/read_input.h"

namespace uuvtrack {

namespace {

YAML::Node parse(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: {}", origin, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
}


}  // namespace

void inline_vehicle_file(YAML::Node& tree, const std::string& origin,
                         const std::filesystem::path& base_dir, const FileReader& reader) {
  if (!tree.IsMap()) return;
  const YAML::Node vehicle = tree["vehicle"];
  if (!vehicle || !vehicle.IsScalar()) return;
  const std::filesystem::path path = (base_dir / vehicle.Scalar()).lexically_normal();
  const std::string vehicle_text = read_input_or_fail(path, reader, "vehicle file");
  try {
    load_vehicle_text(vehicle_text, path.string());  // its own messages, naming its file
  } catch (const InputError& e) {
    throw InputError(
        yaml_reading::each_line_with(e.what(), fmt::format(" (vehicle of {}:{})", origin, vehicle.Mark().line + 1)));
  }
  YAML::Node inlined = parse(vehicle_text, path.string());
  if (!inlined["name"]) inlined["name"] = path.stem().string();
  tree["vehicle"] = inlined;
}

YAML::Node self_contained_scenario_tree(const std::string& text, const std::string& origin,
                                        const std::filesystem::path& base_dir,
                                        const FileReader& reader) {
  YAML::Node tree = parse(text, origin);
  if (!tree.IsMap()) return tree;  // the loader says what is wrong
  if (!tree["name"]) tree["name"] = std::filesystem::path(origin).stem().string();
  inline_vehicle_file(tree, origin, base_dir, reader);
  return tree;
}

YAML::Node scenario_tree_file(const std::filesystem::path& path) {
  return self_contained_scenario_tree(read_input_or_fail(path, read_text_file, "scenario file"),
                                      path.string(), path.parent_path());
}

namespace {

Scenario load_tree(const YAML::Node& tree, const std::string& text, const std::string& origin) {
  // No file is read: the tree is self-contained (a leftover relative path fails clearly).
  return load_scenario_node(tree, text, origin, "/",
                            [](const std::filesystem::path&) { return std::nullopt; });
}

}  // namespace

Scenario scenario_from_tree(const YAML::Node& tree, const std::string& origin) {
  YAML::Emitter out;
  out << tree;
  return load_tree(tree, std::string(out.c_str()) + "\n", origin);  // kept, not parsed again
}

Scenario scenario_from_tree_without_text(const YAML::Node& tree, const std::string& origin) {
  return load_tree(tree, "", origin);
}

Scenario load_scenario_file_with(const std::filesystem::path& path,
                                 const std::vector<std::string>& assignments) {
  if (assignments.empty()) return load_scenario_file(path);
  YAML::Node tree = scenario_tree_file(path);
  apply_assignments(tree, assignments, fmt::format("--set (scenario {})", path.string()));
  // `--set vehicle=PATH` names a file as the scenario's own `vehicle:` key does: relative to
  // the scenario's folder (or absolute).
  inline_vehicle_file(tree, path.string() + " (with --set)", path.parent_path(), read_text_file);
  return scenario_from_tree(tree, path.string() + " (with --set)");
}

}  // namespace uuvtrack
