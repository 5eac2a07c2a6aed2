#pragma once
/// Gain tuning: minimises a weighted tracking objective of one controller of a scenario over
/// its gains, with NLopt (Johnson, The NLopt nonlinear-optimization package,
/// https://github.com/stevengj/nlopt): a global stochastic search, GN_ISRES (Runarsson & Yao
/// 2005, "Search biases in constrained evolutionary optimization", IEEE TSMC-C 35(2)), then a
/// bounded local one from the best point, LN_BOBYQA (Powell 2009; LN_SBPLX for one gain). The
/// bounds are each gain's tuning bounds in the controller registry; integer gains (NTSMC's odd
/// p and q) are fixed at the scenario's values. Positive gains are searched on a log scale. A
/// run that diverges is an evaluation with a penalty, not a failure. Deterministic by seed.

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
  double objective = 0;
  bool diverged = false;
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
};

/// How many of the result's evaluations diverged.
size_t diverged_evaluations(const TuneResult& result);

/// What the objective is, as the console and reports name it: "ITAE", "ITAE + penalty" (with
/// effort or chattering weights), "distance to the paper's table", or "divergence penalty"
/// when `diverged`.
std::string objective_label(const TuneObjective& objective, bool diverged = false);

/// The parameters the tuner searches for `config` (its type's non-integer gains).
std::vector<TuneParameter> tune_parameters(const ControllerConfig& config, DofSet dofs,
                                           bool per_dof);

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

/// The best gains as a scenario snippet: `controllers: {NAME: {type: T, SECTION: {...}}}`.
std::string tuned_gains_yaml(const TuneResult& result, DofSet dofs);
/// One row per evaluation: index, stage, objective, diverged, best so far, the parameters.
std::string tune_history_csv(const TuneResult& result);
/// What was tuned, how, within which bounds, and what it gained.
std::string tune_report_markdown(const Scenario& scenario, const TuneResult& result,
                                 const RunResult& start_run, const RunResult& best_run);

}  // namespace uuvtrack
