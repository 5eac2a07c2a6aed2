#pragma once
/// Tuning that is scored out of sample (`uuvtrack tune --study`, `compare --study`): the gains
/// are tuned on a study's first N draws (run indices 0 .. N-1, the training draws) and then
/// scored, beside the scenario's own gains, on the next M draws (run indices N .. N+M-1, the
/// held-out draws), which the search never saw. A study run's draw depends only on the study,
/// its seed and the run index (study_file.h), so the split is disjoint and reproducible, and
/// the held-out draws are the runs `uuvtrack study` makes with those indices.

#include <string>
#include <vector>

#include "uuvtrack/study/study_file.h"
#include "uuvtrack/study/tuner.h"

namespace uuvtrack {

/// The scenarios of run indices [first, first + count) of `study`, each with its run index.
std::vector<TuneDraw> study_draws(const Study& study, long first, long count);

/// Checks a split before anything runs: a study whose `vary:` has no grid axis (its draws are
/// of one distribution), train >= 1 and test >= 1, train + test <= the study's runs. InputError
/// naming --train or --test, the value and what was expected.
void check_held_out_split(const Study& study, long train, long test);

struct HeldOutTuning {
  TuneResult result;  ///< the search, on the training draws
  long train = 0;     ///< run indices 0 .. train - 1
  long test = 0;      ///< run indices train .. train + test - 1
  DrawScores test_default, test_tuned;  ///< the held-out draws' scores of both gains
  double seconds = 0;                   ///< wall time of the search and the scoring
};

/// Tunes `controller` of the study on its training draws and scores it on the held-out ones
/// (check_held_out_split first). Simulations: budget x train + 2 x test (test when nothing
/// better than the scenario's gains was found).
HeldOutTuning tune_held_out(const Study& study, const std::string& controller,
                            const TuneOptions& options, long train, long test);

/// How the score is named: "mean over the draws of ITAE + 0.0001 x chattering".
std::string held_out_objective_label(const TuneOptions& options);

/// The change from `from` to `to` as "-12.3 %", or "-" when it is no number (from <= 0).
std::string percent_change(double from, double to);

/// The held-out score's change from the default gains to the tuned ones, or "- (runs
/// diverged)" when a held-out run of either diverged (its score is then mostly a penalty).
std::string held_out_change(const HeldOutTuning& tuning);

/// One row per held-out draw: run index, the default and the tuned gains' objective and
/// whether each diverged.
std::string held_out_csv(const HeldOutTuning& tuning);
/// What was tuned on which draws, how, its bounds, and the scores in and out of sample.
std::string held_out_report_markdown(const Study& study, const HeldOutTuning& tuning);

}  // namespace uuvtrack
