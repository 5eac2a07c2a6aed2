#pragma once
/// Gain tuning: minimises a weighted tracking objective of one controller of a scenario over
/// its gains, with NLopt (Johnson, The NLopt nonlinear-optimization package,
/// https://github.com/stevengj/nlopt): a global stochastic search, GN_ISRES (Runarsson & Yao
/// 2005, "Search biases in constrained evolutionary optimization", IEEE TSMC-C 35(2)), then a
/// bounded local one from the best point, LN_BOBYQA (Powell 2009; LN_SBPLX for one gain). The
/// bounds are each gain's tuning bounds in the controller registry; integer gains (NTSMC's odd
/// p and q) are fixed at the scenario's values. Positive gains are searched on a log scale. A
/// run that diverges is an evaluation with a penalty, not a failure. Deterministic by seed.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {

/// What a run costs: sum_i w_i m_i + effort * sum_i int |tau_i| dt + chattering * sum_i TV_i,
/// with m the IAE, ITAE or ISE of DOF i (docs/controllers.md, "Tuning").
struct TuneObjective {
  enum class Metric { kIAE, kITAE, kISE };
  Metric metric = Metric::kITAE;
  Vec6 weights = Vec6::Ones();   ///< per DOF (outside the DOF set ignored), 1 / metric unit
  double effort_weight = 0;      ///< per N s (N m s)
  double chattering_weight = 0;  ///< per N (N m) of total variation of tau
  /// Calibration instead: J = sum_i w_i [ln(IAE_i / IAE*_i)^2 + ln(ITAE_i / ITAE*_i)^2], the
  /// distance to target metrics (e.g. a paper's table), relative on every DOF.
  bool match_targets = false;
  Vec6 target_IAE = Vec6::Ones();   ///< m s and rad s
  Vec6 target_ITAE = Vec6::Ones();  ///< m s^2 and rad s^2
};

/// "IAE", "ITAE", "ISE".
const char* metric_name(TuneObjective::Metric metric);
/// Parses "IAE", "ITAE", "ISE" (any case); throws InputError otherwise.
TuneObjective::Metric parse_metric(const std::string& text);

/// How the objectives of several draws (a study's, `tune --study`) make the one the search
/// minimises: their mean, their 90th percentile (numpy's "linear" rule: the value at rank
/// 0.9 (n - 1) of the sorted values, interpolated), or their maximum. Of one value, all three
/// are that value (a scenario's tuning is unchanged).
enum class TuneAggregate { kMean, kP90, kMax };
/// "mean", "p90", "max".
const char* aggregate_name(TuneAggregate aggregate);
/// Parses "mean", "p90", "max"; throws InputError naming --aggregate otherwise.
TuneAggregate parse_aggregate(const std::string& text);
/// The aggregate of `values` (not empty).
double aggregate_of(std::vector<double> values, TuneAggregate aggregate);

/// A gain's tuning bounds given by the user (`--bounds SECTION.KEY=LO:HI`) in place of the
/// registry's: for every controller whose type has SECTION.KEY.
struct TuneBound {
  std::string section, key;
  double lower = 0, upper = 0;
  std::string text;  ///< as given, for messages
};

/// Objective of a diverged run: kDivergedPenalty * (2 - t_diverged / T), above any run that
/// finishes (and lower the longer it lasted, so that the search can climb out).
inline constexpr double kDivergedPenalty = 1e6;

/// The targets of the paper's Table `table` (1-3) for the paper's controller `name`
/// ("fdo-ntsmc", "ntsmc", "bsmc"), on the paper's DOF set. Throws InputError otherwise.
TuneObjective paper_table_objective(int table, const std::string& name);

/// The objective of a finished run (or the penalty when it diverged or is not finite).
double objective_of(const RunResult& run, const TuneObjective& objective, double horizon_s);

struct TuneOptions {
  TuneObjective objective;
  int budget = 100;           ///< simulations in all (the scenario's gains count as the first)
  unsigned seed = 1;          ///< NLopt's random seed (GN_ISRES)
  double global_share = 0.6;  ///< share of the budget for the global search
  bool per_dof = false;       ///< one parameter per gain and DOF (default: one per gain, all DOFs)
  TuneAggregate aggregate = TuneAggregate::kMean;  ///< over the draws (one draw: its objective)
  std::vector<TuneBound> bounds;  ///< replace the registry's bounds of these gains
  int jobs = 1;                   ///< threads simulating the draws of one evaluation
  /// Polled before each simulation: true stops the search, and tune() throws TuneCancelled.
  std::function<bool()> cancelled;
};

/// A search stopped by TuneOptions::cancelled (e.g. Ctrl-C in Python).
class TuneCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One searched parameter: a gain (on one DOF, or all of the set).
struct TuneParameter {
  std::string section, key;
  int dof = -1;  ///< -1: every DOF of the set
  double lower = 0, upper = 0, start = 0;
  bool log_scale = false;
  std::string unit;
  std::string name() const;  ///< "ntsmc.kappa" or "ntsmc.kappa[x]"
};

struct TuneEvaluation {
  int index = 0;
  std::string stage;           ///< "start", "global", "local"
  std::vector<double> values;  ///< the parameters' values
  double objective = 0;  ///< the aggregate over the draws
  bool diverged = false;  ///< a draw diverged (or its metrics were not finite)
  int diverged_draws = 0;
};

struct TuneResult {
  std::string controller;  ///< the controller's name in the scenario
  TuneOptions options;
  std::vector<TuneParameter> parameters;
  std::vector<std::string> fixed;  ///< gains kept at their value, with why
  ControllerConfig start, best;    ///< the scenario's config, and the best one found
  double start_objective = 0, best_objective = 0;
  std::vector<TuneEvaluation> history;
  std::string global_method, local_method;
  /// The best evaluation diverged (or its metrics were not finite): best_objective is a
  /// divergence penalty, and `best` is no result.
  bool best_diverged = false;
  /// The best parameters' values (the start's when nothing better was found: improved false).
  std::vector<double> best_values;
  bool improved = false;
  size_t draws = 1;  ///< the scenarios each evaluation ran on
};

/// One scenario the search scores a config on: a study's draw, run with its run index (which
/// seeds its sensor noise and current, docs/studies.md).
struct TuneDraw {
  Scenario scenario;
  std::uint64_t run_index = 0;
};

/// A tuned parameter within 1 % of its search range from a bound (the range on the search's
/// scale: logarithmic for a positive lower bound): the search may have wanted to go further.
struct BoundHit {
  std::string parameter;  ///< TuneParameter::name()
  bool upper = false;
  double value = 0, bound = 0;
};
std::vector<BoundHit> bound_hits(const TuneResult& result);
/// "bsmc.c2 = 49.8 is at its upper bound 50: widen `bounds`? (--bounds bsmc.c2=LO:HI)".
std::string bound_hit_text(const BoundHit& hit);

/// How many of the result's evaluations diverged.
size_t diverged_evaluations(const TuneResult& result);

/// What the objective is, as the console and reports name it: "ITAE", "ITAE + 0.0001 x
/// chattering" (with effort or chattering weights: "effort" is int |tau| dt, "chattering" the
/// total variation of tau, both summed over the DOFs), "distance to the paper's table", or
/// "divergence penalty" when `diverged`. "weighted ITAE" when the DOFs' weights differ.
std::string objective_label(const TuneObjective& objective, bool diverged = false);

/// The parameters the tuner searches for `config` (its type's non-integer gains), within the
/// registry's bounds or the user's (`bounds`, those of this type's gains), each starting at
/// the config's value clamped into them. InputError naming --bounds when a bound breaks its
/// gain's rule, lower >= upper, or names an integer gain.
std::vector<TuneParameter> tune_parameters(const ControllerConfig& config, DofSet dofs,
                                           bool per_dof,
                                           const std::vector<TuneBound>& bounds = {});

/// InputError naming --bounds when a bound is of no gain to tune of any of `types`: expected
/// one of their SECTION.KEY.
void check_bounds_match(const std::vector<TuneBound>& bounds,
                        const std::vector<std::string>& types);

/// `config` with the parameters set to `values`.
ControllerConfig with_parameters(const ControllerConfig& config,
                                 const std::vector<TuneParameter>& parameters,
                                 const std::vector<double>& values, DofSet dofs);

/// Tunes the scenario's controller named `controller`. Throws InputError when it is not
/// there or has no gain to tune, or a weight or penalty is not a finite number >= 0;
/// std::invalid_argument for a budget below 2. The evaluations
/// keep metrics only and share the scenario's reference and disturbance (shared_inputs.h),
/// computed once for the whole search.
TuneResult tune(const Scenario& scenario, const std::string& controller,
                const TuneOptions& options);

/// Tunes the controller named `controller` on several scenarios at once (a study's training
/// draws, each with its own plant and its own config of the controller): each evaluation sets
/// the same parameter values in every draw's config, simulates every draw (on options.jobs
/// threads) and scores the aggregate of their objectives (options.aggregate). The parameters
/// and `start` / `best` are those of the first draw's config. With one draw it is tune().
TuneResult tune_draws(const std::vector<TuneDraw>& draws, const std::string& controller,
                      const TuneOptions& options);

/// The scores of `values` of `parameters` (set in each draw's config of `controller`), or of
/// each draw's own config when `values` is empty, on `draws`: each draw's objective, whether
/// it diverged, its run (metrics only), and their aggregate.
struct DrawScores {
  std::vector<double> objectives;
  std::vector<bool> diverged;
  std::vector<RunResult> runs;
  double aggregate = 0;
  int diverged_count() const;
};
DrawScores score_draws(const std::vector<TuneDraw>& draws, const std::string& controller,
                       const std::vector<TuneParameter>& parameters,
                       const std::vector<double>& values, const TuneOptions& options);

/// The best gains as a scenario snippet: `controllers: {NAME: {type: T, SECTION: {...}}}`.
std::string tuned_gains_yaml(const TuneResult& result, DofSet dofs);
/// The searched gains: unit, bounds, start, tuned and whether it ended at a bound (and the
/// bound notes), a Markdown table.
std::string gains_table_markdown(const TuneResult& result, DofSet dofs);
/// One row per evaluation: index, stage, objective, diverged, best so far, the parameters.
std::string tune_history_csv(const TuneResult& result);
/// What was tuned, how, within which bounds, and what it gained.
std::string tune_report_markdown(const Scenario& scenario, const TuneResult& result,
                                 const RunResult& start_run, const RunResult& best_run);

}  // namespace uuvtrack
