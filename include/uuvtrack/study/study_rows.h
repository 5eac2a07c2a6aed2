#pragma once
/// The rows of a runs.csv read back (by --resume, merge and the summaries) are checked against
/// the study before they are used: a forged, duplicated or foreign row is an error naming the
/// file, its line and why, never kept and never silently dropped.

#include <string>

#include "uuvtrack/study/study_file.h"
#include "uuvtrack/study/study_output.h"

namespace uuvtrack {

/// Checks `table` (read from `origin`) against `study`:
/// - the header's fixed columns and `vary:` keys are the study's;
/// - each row's index lies in the study (0 <= index < run_count()), its controller is one of
///   the study's, and it is the first row for its (index, controller);
/// - its grid point and drawn values are those study_run(study, index) gives;
/// - its status is ok or diverged, and every later field is empty or a number.
/// Throws InputError "ORIGIN:LINE: ..." on the first row that fails.
void check_study_rows(const RunsTable& table, const Study& study, const std::string& origin);

/// What fixes a study's rows (runs, seed, controllers, `vary:` entries with their grid
/// values and bases), read back from its study.json; the rest of the Study is left empty.
/// Throws InputError naming `origin` when the file is not a study.json written by uuvtrack.
Study study_rows_from_json(const std::string& text, const std::string& origin);

}  // namespace uuvtrack
