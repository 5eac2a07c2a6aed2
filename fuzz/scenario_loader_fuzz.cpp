// Fuzz target: the scenario loader on arbitrary text. Any outcome but a Scenario or an
// InputError (another exception, a crash, a sanitizer report, a hang) is a finding.
// The vehicle path of a scenario resolves to the built-in paper vehicle (any path named
// paper-auv.yaml), so that inputs mutated from scenarios/paper/*.yaml reach every section.

#include <cstddef>
#include <cstdint>
#include <string>

#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const uuvtrack::FileReader reader =
      [](const std::filesystem::path& p) -> std::optional<std::string> {
    if (p.filename() != "paper-auv.yaml") return std::nullopt;
    const auto vehicle = uuvtrack::builtin_file("vehicles/paper-auv.yaml");
    return vehicle ? std::optional<std::string>(std::string(*vehicle)) : std::nullopt;
  };
  try {
    const uuvtrack::Scenario s = uuvtrack::load_scenario_text(text, "<fuzz>", "fuzz", reader);
    // A loaded scenario's signals evaluate (nothing may throw or trip a sanitizer there).
    (void)s.reference.tau_d(0.5);
    (void)s.disturbance(0.5);
  } catch (const uuvtrack::InputError&) {
  }
  return 0;
}
