// Fuzz target: the study-file loader on arbitrary text. Any outcome but a Study or an
// InputError (another exception, a crash, a sanitizer report, a hang) is a finding. The
// scenario a study names resolves to the built-in file of the same name (condition1.yaml ...,
// paper-auv.yaml), so inputs mutated from studies/*.yaml reach the scenario's keys. An accepted
// study's first and last runs are drawn and the first made into a scenario.

#include <cstddef>
#include <cstdint>
#include <string>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/study/study_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const uuvtrack::FileReader reader =
      [](const std::filesystem::path& p) -> std::optional<std::string> {
    const std::string name = p.filename().string();
    for (const char* builtin : {"scenarios/paper/condition1.yaml", "scenarios/paper/condition2.yaml",
                                "scenarios/paper/condition3.yaml", "vehicles/paper-auv.yaml"})
      if (std::filesystem::path(builtin).filename() == name)
        if (const auto file = uuvtrack::builtin_file(builtin)) return std::string(*file);
    return std::nullopt;
  };
  try {
    const uuvtrack::Study study = uuvtrack::load_study_text(text, "<fuzz>", "studies", {}, reader);
    (void)uuvtrack::study_run(study, study.run_count() - 1);
    (void)uuvtrack::study_run_scenario(study, uuvtrack::study_run(study, 0));
  } catch (const uuvtrack::InputError&) {
  }
  return 0;
}
