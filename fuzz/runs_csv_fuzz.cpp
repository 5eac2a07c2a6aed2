// Fuzz target: a runs.csv read back (as --resume and merge read one) and checked against its
// study, on arbitrary text. Any outcome but a table or an InputError is a finding. The input's
// length picks whether a torn last line is dropped (odd, as --resume does) or refused (even, as
// merge does).

#include <cstddef>
#include <cstdint>
#include <string>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/study/study_file.h"
#include "uuvtrack/study/study_output.h"
#include "uuvtrack/study/study_rows.h"

namespace {

// fuzz/seeds/study_file/grid-and-draws.yaml, whose study (with --set simulation.horizon=1)
// wrote fuzz/seeds/runs_csv/grid-and-draws.csv.
const uuvtrack::Study& study() {
  static const uuvtrack::Study s = uuvtrack::load_study_text(
      "scenario: ../scenarios/paper/condition1.yaml\n"
      "controllers: [fdo-ntsmc, bsmc]\n"
      "runs: 2\n"
      "seed: 1\n"
      "vary:\n"
      "  - {key: controllers.fdo-ntsmc.fdo.L, values: [20, 30]}\n"
      "  - {key: vehicle.m, uniform: [0.8, 1.2], relative: true}\n"
      "  - {key: vehicle.X_u, normal: [1.0, 0.1], relative: true}\n",
      "<fuzz study>", "studies", {}, uuvtrack::builtin_file_reader());
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool drop_torn_last = size % 2 == 1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const uuvtrack::Study& s = study();  // outside the try: a study that fails to load is a finding
  try {
    size_t valid = 0;
    uuvtrack::RunsTable table = uuvtrack::parse_runs_csv(text, "<fuzz>", drop_torn_last, &valid);
    uuvtrack::check_study_rows(table, s, "<fuzz>");
    uuvtrack::sort_runs_table(table);
    (void)uuvtrack::sorted_runs_csv(table);
  } catch (const uuvtrack::InputError&) {
  }
  return 0;
}
