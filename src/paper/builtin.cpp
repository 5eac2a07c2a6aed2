#include "uuvtrack/paper/builtin.h"

#include <fmt/format.h>

#include <map>

#include "uuvtrack/io/scenario_loader.h"

namespace uuvtrack {

namespace detail {
const std::map<std::string, std::string_view>& builtin_files();  // generated
}

std::optional<std::string_view> builtin_file(const std::string& relative_path) {
  const auto& files = detail::builtin_files();
  const auto it = files.find(relative_path);
  if (it == files.end()) return std::nullopt;
  return it->second;
}

FileReader builtin_file_reader() {
  return [](const std::filesystem::path& p) -> std::optional<std::string> {
    const auto text = builtin_file(p.lexically_normal().generic_string());
    if (!text) return std::nullopt;
    return std::string(*text);
  };
}

Scenario builtin_paper_scenario(int condition) {
  const std::string path = fmt::format("scenarios/paper/condition{}.yaml", condition);
  const std::optional<std::string_view> text = builtin_file(path);
  if (!text)
    throw InputError(fmt::format("no built-in scenario for paper condition {}", condition));
  Scenario s = load_scenario_text(std::string(*text), "(built-in) " + path, "scenarios/paper",
                                  builtin_file_reader());
  s.file = path;
  return s;
}

}  // namespace uuvtrack
