#include "uuvtrack/study/study_tuning.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "uuvtrack/core/input_error.h"

namespace uuvtrack {

std::vector<TuneDraw> study_draws(const Study& study, long first, long count) {
  std::vector<TuneDraw> out;
  out.reserve(static_cast<size_t>(count));
  for (long i = first; i < first + count; ++i)
    out.push_back({study_run_scenario(study, study_run(study, i)), static_cast<std::uint64_t>(i)});
  return out;
}

void check_held_out_split(const Study& study, long train, long test) {
  for (const Variation& v : study.vary)
    if (v.is_grid())
      throw InputError(fmt::format(
          "{}:{}: `{}` is a grid axis: tuning out of sample needs draws of one distribution; "
          "expected `vary:` entries with uniform, normal, truncated_normal or log_uniform only",
          study.file, v.line, v.key));
  if (train < 1) throw InputError(fmt::format("--train {}: expected at least 1 draw", train));
  if (test < 1) throw InputError(fmt::format("--test {}: expected at least 1 draw", test));
  if (train + test > study.run_count())
    throw InputError(fmt::format(
        "--train {} --test {}: {} draws, but {} has runs: {}: expected train + test <= {} "
        "(or raise the study's `runs:`)",
        train, test, train + test, study.file, study.runs, study.run_count()));
}

HeldOutTuning tune_held_out(const Study& study, const std::string& controller,
                            const TuneOptions& options, long train, long test) {
  check_held_out_split(study, train, test);
  const auto begin = std::chrono::steady_clock::now();
  HeldOutTuning h;
  h.train = train;
  h.test = test;
  h.result = tune_draws(study_draws(study, 0, train), controller, options);
  const std::vector<TuneDraw> held_out = study_draws(study, train, test);
  h.test_default = score_draws(held_out, controller, h.result.parameters, {}, options);
  h.test_tuned = h.result.improved ? score_draws(held_out, controller, h.result.parameters,
                                                 h.result.best_values, options)
                                   : h.test_default;
  h.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return h;
}

std::string held_out_objective_label(const TuneOptions& o) {
  return fmt::format("{} over the draws of {}", aggregate_name(o.aggregate),
                     objective_label(o.objective));
}

std::string percent_change(double from, double to) {
  if (!(from > 0) || !std::isfinite(from) || !std::isfinite(to)) return "-";
  return fmt::format("{:+.1f} %", 100 * (to - from) / from);
}

std::string held_out_change(const HeldOutTuning& h) {
  if (h.test_default.diverged_count() > 0 || h.test_tuned.diverged_count() > 0)
    return "- (runs diverged)";
  return percent_change(h.test_default.aggregate, h.test_tuned.aggregate);
}

std::string held_out_csv(const HeldOutTuning& h) {
  std::string out = "run,default_objective,default_diverged,tuned_objective,tuned_diverged\n";
  for (size_t k = 0; k < h.test_default.objectives.size(); ++k)
    out += fmt::format("{},{:.10g},{},{:.10g},{}\n", h.train + static_cast<long>(k),
                       h.test_default.objectives[k], h.test_default.diverged[k] ? 1 : 0,
                       h.test_tuned.objectives[k], h.test_tuned.diverged[k] ? 1 : 0);
  return out;
}

namespace {

std::string score_text(double value, int diverged, long draws) {
  return diverged ? fmt::format("{:.6g} ({} of {} diverged: penalties)", value, diverged, draws)
                  : fmt::format("{:.6g}", value);
}

}  // namespace

std::string held_out_report_markdown(const Study& study, const HeldOutTuning& h) {
  const TuneResult& r = h.result;
  const TuneOptions& o = r.options;
  const TuneEvaluation& start = r.history.front();
  const TuneEvaluation* best = &start;
  for (const TuneEvaluation& e : r.history)
    if (e.objective < best->objective) best = &e;
  std::string out = fmt::format(
      "# Tuning `{}` ({}) on study `{}`, scored out of sample\n\n"
      "Study file `{}`, scenario `{}`, seed {}. Objective: the **{}** (a diverged run scores {} "
      "x (2 - t_diverged / T)).\n\n"
      "Training draws: runs 0-{} ({}); held-out draws: runs {}-{} ({}), which the search never "
      "saw. A run's draw depends only on the study, its seed and the run index: the split is "
      "disjoint and reproducible, and `uuvtrack study` makes the same draws under those "
      "indices.\n\n"
      "Search: {} evaluations (budget) of {} simulations each, seed {}: NLopt {} then {} on "
      "the unit cube, positive gains on a log scale; {} parameter(s), {}. {:.1f} s in all.\n\n",
      r.controller, r.start.type, study.file, study.file, study.scenario_file.string(),
      study.seed, held_out_objective_label(o), kDivergedPenalty, h.train - 1, h.train, h.train,
      h.train + h.test - 1, h.test, o.budget, r.draws, o.seed, r.global_method, r.local_method,
      r.parameters.size(), o.per_dof ? "one per gain and DOF" : "one per gain, shared by every DOF",
      h.seconds);
  out += fmt::format(
      "| draws | runs | default gains | tuned gains | change |\n|---|---|---:|---:|---:|\n"
      "| training (in sample) | 0-{} | {} | {} | {} |\n"
      "| **held out** | {}-{} | **{}** | **{}** | **{}** |\n\n",
      h.train - 1, score_text(r.start_objective, start.diverged_draws, h.train),
      score_text(r.best_objective, best->diverged_draws, h.train),
      percent_change(r.start_objective, r.best_objective), h.train, h.train + h.test - 1,
      score_text(h.test_default.aggregate, h.test_default.diverged_count(), h.test),
      score_text(h.test_tuned.aggregate, h.test_tuned.diverged_count(), h.test),
      held_out_change(h));
  if (!r.improved) out += "The search found nothing better than the scenario's gains.\n\n";
  out += gains_table_markdown(r, study.dofs);
  for (const std::string& f : r.fixed) out += fmt::format("\nFixed: {}.", f);
  out += "\n\n## Held-out draws (held-out.csv)\n\n| run | default gains | tuned gains |\n|---:|---:|---:|\n";
  for (size_t k = 0; k < h.test_default.objectives.size(); ++k) {
    const auto one = [](double v, bool diverged) {
      return diverged ? fmt::format("diverged (penalty {:.4g})", v) : fmt::format("{:.6g}", v);
    };
    out += fmt::format("| {} | {} | {} |\n", h.train + static_cast<long>(k),
                       one(h.test_default.objectives[k], h.test_default.diverged[k]),
                       one(h.test_tuned.objectives[k], h.test_tuned.diverged[k]));
  }
  out += fmt::format("\n## The tuned gains (tuned.yaml)\n\n```yaml\n{}```\n",
                     tuned_gains_yaml(r, study.dofs));
  return out;
}

}  // namespace uuvtrack
