#include "uuvtrack/study/tuner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/paper/paper_tables.h"
#include "simulation/shared_input_tables.h"

namespace uuvtrack {

const char* metric_name(TuneObjective::Metric metric) {
  switch (metric) {
    case TuneObjective::Metric::kIAE:
      return "IAE";
    case TuneObjective::Metric::kITAE:
      return "ITAE";
    case TuneObjective::Metric::kISE:
      return "ISE";
  }
  return "";
}

TuneObjective::Metric parse_metric(const std::string& text) {
  std::string upper = text;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "IAE") return TuneObjective::Metric::kIAE;
  if (upper == "ITAE") return TuneObjective::Metric::kITAE;
  if (upper == "ISE") return TuneObjective::Metric::kISE;
  throw InputError(fmt::format("--objective '{}': expected one of: IAE, ITAE, ISE", text));
}

double objective_of(const RunResult& run, const TuneObjective& o, double horizon_s) {
  if (run.status == RunStatus::Diverged)
    return kDivergedPenalty * (2.0 - std::clamp(run.diverged_at_s / horizon_s, 0.0, 1.0));
  const Metrics& m = run.metrics;
  if (o.match_targets) {
    double j = 0;
    for (int i : run.dofs) {
      const double a = std::log(std::max(m.IAE[i], 1e-300) / o.target_IAE[i]);
      const double b = std::log(std::max(m.ITAE[i], 1e-300) / o.target_ITAE[i]);
      j += o.weights[i] * (a * a + b * b);
    }
    return std::isfinite(j) ? j : 2.0 * kDivergedPenalty;
  }
  const Vec6& metric = o.metric == TuneObjective::Metric::kIAE    ? m.IAE
                       : o.metric == TuneObjective::Metric::kITAE ? m.ITAE
                                                                  : m.ISE;
  double j = 0;
  for (int i : run.dofs)
    j += o.weights[i] * metric[i] + o.effort_weight * m.control_effort[i] +
         o.chattering_weight * m.tau_total_variation[i];
  return std::isfinite(j) ? j : 2.0 * kDivergedPenalty;
}

TuneObjective paper_table_objective(int table, const std::string& name) {
  TuneObjective o;
  o.match_targets = true;
  int found = 0;
  for (const PaperValue& v : paper_table_values()) {
    if (v.table != table || v.controller != name) continue;
    for (int i = 0; i < kMaxDofs; ++i)
      if (kPoseNames[static_cast<size_t>(i)] == v.dof) {
        (v.metric == "IAE" ? o.target_IAE : o.target_ITAE)[i] = v.value;
        ++found;
      }
  }
  if (found != 2 * DofSet::paper().size())
    throw InputError(fmt::format(
        "--match-paper {}: the paper's Tables 1-3 have no IAE and ITAE of '{}': expected a table "
        "1-3 and one of fdo-ntsmc, ntsmc, bsmc",
        table, name));
  return o;
}

std::string TuneParameter::name() const {
  return dof < 0 ? fmt::format("{}.{}", section, key)
                 : fmt::format("{}.{}[{}]", section, key, kPoseNames[static_cast<size_t>(dof)]);
}

std::vector<TuneParameter> tune_parameters(const ControllerConfig& config, DofSet dofs,
                                           bool per_dof) {
  const ControllerType* type = find_controller_type(config.type);
  if (!type) throw std::invalid_argument("unknown controller type '" + config.type + "'");
  std::vector<TuneParameter> out;
  for (const GainSectionSpec& section : type->sections)
    for (const GainSpec& spec : section.gains) {
      if (spec.is_integer()) continue;
      const Vec6 v = config.gains.contains(section.name, spec.key)
                         ? config.gains.at(section.name, spec.key)
                         : Vec6::Constant(spec.default_value);
      TuneParameter p;
      p.section = section.name;
      p.key = spec.key;
      p.lower = spec.lower;
      p.upper = spec.upper;
      p.log_scale = spec.lower > 0;
      p.unit = spec.unit;
      if (per_dof) {
        for (int i : dofs) {
          p.dof = i;
          p.start = std::clamp(v[i], p.lower, p.upper);
          out.push_back(p);
        }
      } else {
        p.start = std::clamp(v[dofs[0]], p.lower, p.upper);
        out.push_back(p);
      }
    }
  return out;
}

ControllerConfig with_parameters(const ControllerConfig& config,
                                 const std::vector<TuneParameter>& parameters,
                                 const std::vector<double>& values, DofSet dofs) {
  ControllerConfig c = config;
  for (size_t k = 0; k < parameters.size(); ++k) {
    const TuneParameter& p = parameters[k];
    Vec6 v = c.gains.contains(p.section, p.key)
                 ? c.gains.at(p.section, p.key)
                 : find_controller_type(c.type)->defaults().at(p.section, p.key);
    if (p.dof >= 0) {
      v[p.dof] = values[k];
    } else {
      for (int i : dofs) v[i] = values[k];
    }
    c.gains.set(p.section, p.key, v);
  }
  return c;
}

namespace {

/// The unit cube [0, 1]^n <-> the gains: log scale for positive bounds, linear otherwise.
double to_gain(const TuneParameter& p, double u) {
  u = std::clamp(u, 0.0, 1.0);
  return p.log_scale ? p.lower * std::pow(p.upper / p.lower, u) : p.lower + u * (p.upper - p.lower);
}
double to_unit(const TuneParameter& p, double g) {
  g = std::clamp(g, p.lower, p.upper);
  return p.log_scale ? std::log(g / p.lower) / std::log(p.upper / p.lower)
                     : (g - p.lower) / (p.upper - p.lower);
}

struct Search {
  const Scenario* scenario = nullptr;  // metrics only: the objective needs no log
  SharedInputs shared;                 // its reference and disturbance, once for all
  std::function<bool()> cancelled;
  bool stopped = false;
  const ControllerConfig* start = nullptr;
  const std::vector<TuneParameter>* parameters = nullptr;
  TuneObjective objective;
  int budget = 0;
  std::string stage;
  std::vector<TuneEvaluation>* history = nullptr;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_u;

  double evaluate(const std::vector<double>& u) {
    std::vector<double> values(u.size());
    for (size_t k = 0; k < u.size(); ++k) values[k] = to_gain((*parameters)[k], u[k]);
    const ControllerConfig c = with_parameters(*start, *parameters, values, scenario->dofs());
    const RunResult run = simulate(*scenario, c, 0, shared);
    TuneEvaluation e;
    e.index = static_cast<int>(history->size());
    e.stage = stage;
    e.values = values;
    e.objective = objective_of(run, objective, scenario->simulation.horizon_s);
    e.diverged = run.status == RunStatus::Diverged;
    history->push_back(e);
    if (e.objective < best) {
      best = e.objective;
      best_u = u;
    }
    return e.objective;
  }
};

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free methods only
  auto* search = static_cast<Search*>(data);
  if (static_cast<int>(search->history->size()) >= search->budget) throw nlopt::forced_stop();
  if (search->cancelled && search->cancelled()) {
    search->stopped = true;
    throw nlopt::forced_stop();
  }
  return search->evaluate(std::vector<double>(x, x + n));
}

void run_stage(nlopt::algorithm algorithm, Search& search, std::vector<double> x, int evaluations,
               unsigned seed) {
  if (evaluations <= 0) return;
  const unsigned n = static_cast<unsigned>(x.size());
  nlopt::opt opt(algorithm, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(nlopt_objective, &search);
  opt.set_maxeval(evaluations);
  opt.set_xtol_rel(1e-4);
  if (algorithm == nlopt::GN_ISRES)
    opt.set_population(static_cast<unsigned>(std::clamp(4 * (static_cast<int>(n) + 1), 8, 40)));
  else
    opt.set_initial_step(std::vector<double>(n, 0.1));
  nlopt::srand(seed);  // ISRES's only source of randomness
  double value = 0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {
  }
}

}  // namespace

TuneResult tune(const Scenario& scenario, const std::string& controller,
                const TuneOptions& options) {
  const ControllerConfig* config = scenario.find_controller(controller);
  if (!config) {
    std::string known;
    for (const ControllerConfig& c : scenario.controllers)
      known += fmt::format("{}{}", known.empty() ? "" : ", ", c.name);
    throw InputError(fmt::format("--controller '{}': no such controller in {}: expected one of: {}",
                                 controller, scenario.file, known));
  }
  if (options.budget < 2)
    throw std::invalid_argument("the tuning budget must be at least 2 simulations");
  const TuneObjective& o = options.objective;
  for (const auto& [name, w] : {std::pair{"effort", o.effort_weight},
                                 std::pair{"chattering", o.chattering_weight}})
    if (!(std::isfinite(w) && w >= 0))
      throw InputError(fmt::format("penalty {}={}: expected a finite weight >= 0", name, w));
  for (int i : scenario.dofs())
    if (!(std::isfinite(o.weights[i]) && o.weights[i] >= 0))
      throw InputError(fmt::format("weight of {} {}: expected a finite number >= 0",
                                   kPoseNames[static_cast<size_t>(i)], o.weights[i]));
  TuneResult r;
  r.controller = controller;
  r.options = options;
  r.start = *config;
  r.parameters = tune_parameters(*config, scenario.dofs(), options.per_dof);
  if (r.parameters.empty())
    throw InputError(
        fmt::format("--controller '{}': type {} has no gain to tune", controller, config->type));
  const ControllerType* type = find_controller_type(config->type);
  for (const GainSectionSpec& section : type->sections)
    for (const GainSpec& spec : section.gains)
      if (spec.is_integer())
        r.fixed.push_back(fmt::format("{}.{} (an integer gain: fixed at the scenario's value)",
                                      section.name, spec.key));
  const size_t n = r.parameters.size();
  r.global_method = "GN_ISRES";
  r.local_method = n >= 2 ? "LN_BOBYQA" : "LN_SBPLX";

  Scenario metrics_only = scenario;
  metrics_only.simulation.log_decimation = std::numeric_limits<int>::max();
  Search search;
  search.scenario = &metrics_only;
  search.shared = make_shared_inputs(metrics_only);
  search.cancelled = options.cancelled;
  search.start = config;
  search.parameters = &r.parameters;
  search.objective = options.objective;
  search.budget = options.budget;
  search.history = &r.history;
  // Evaluation 0: the scenario's own gains, as written (not their projection on the search
  // space), so that "best <= start" compares with what the user had.
  const RunResult start_run = simulate(metrics_only, *config, 0, search.shared);
  r.start_objective = objective_of(start_run, options.objective, scenario.simulation.horizon_s);
  std::vector<double> u0(n);
  for (size_t k = 0; k < n; ++k) u0[k] = to_unit(r.parameters[k], r.parameters[k].start);
  {
    TuneEvaluation e;
    e.index = 0;
    e.stage = "start";
    for (const TuneParameter& p : r.parameters) e.values.push_back(p.start);
    e.objective = r.start_objective;
    e.diverged = start_run.status == RunStatus::Diverged;
    r.history.push_back(e);
  }
  search.best = std::numeric_limits<double>::infinity();
  search.best_u = u0;
  const int remaining = options.budget - 1;
  const int global = static_cast<int>(std::floor(options.global_share * remaining));
  search.stage = "global";
  run_stage(nlopt::GN_ISRES, search, u0, global, options.seed);
  search.stage = "local";
  const int used = static_cast<int>(r.history.size());
  if (!search.stopped)
    run_stage(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, search, search.best_u,
              options.budget - used, options.seed);
  if (search.stopped)
    throw TuneCancelled(fmt::format("tuning '{}' cancelled after {} of {} simulations",
                                    controller, r.history.size(), options.budget));

  if (search.best < r.start_objective) {
    std::vector<double> values(n);
    for (size_t k = 0; k < n; ++k) values[k] = to_gain(r.parameters[k], search.best_u[k]);
    r.best = with_parameters(*config, r.parameters, values, scenario.dofs());
    r.best_objective = search.best;
  } else {
    r.best = *config;  // nothing better found: keep the scenario's gains
    r.best_objective = r.start_objective;
  }
  // The best evaluation (the first of the lowest objective) diverged, or its metrics were not
  // finite (objective_of scores those 2 x the penalty).
  const auto best = std::min_element(
      r.history.begin(), r.history.end(),
      [](const TuneEvaluation& a, const TuneEvaluation& b) { return a.objective < b.objective; });
  r.best_diverged = best->diverged || !(best->objective < 2.0 * kDivergedPenalty);
  return r;
}

std::string objective_label(const TuneObjective& o, bool diverged) {
  if (diverged) return "divergence penalty";
  if (o.match_targets) return "distance to the paper's table";
  const std::string metric = metric_name(o.metric);
  return o.effort_weight > 0 || o.chattering_weight > 0 ? metric + " + penalty" : metric;
}

namespace {

std::string number_text(double v) { return fmt::format("{:.6g}", v); }

/// One value when all DOFs agree, else a list over the DOF set.
std::string gain_text(const Vec6& v, DofSet dofs) {
  bool same = true;
  for (int i : dofs) same = same && v[i] == v[dofs[0]];
  if (same) return number_text(v[dofs[0]]);
  std::string out = "[";
  for (int k = 0; k < dofs.size(); ++k)
    out += fmt::format("{}{}", k ? ", " : "", number_text(v[dofs[k]]));
  out += "]";
  return out;
}

std::string config_yaml(const ControllerConfig& c, DofSet dofs, const std::string& indent) {
  std::string out = fmt::format("{}{}:\n{}  type: {}\n", indent, c.name, indent, c.type);
  const ControllerType* type = find_controller_type(c.type);
  for (const GainSectionSpec& section : type->sections) {
    std::string body;
    for (const GainSpec& spec : section.gains)
      body += fmt::format("{}{}: {}", body.empty() ? "" : ", ", spec.key,
                          gain_text(c.gains.at(section.name, spec.key), dofs));
    out += fmt::format("{}  {}: {{{}}}\n", indent, section.name, body);
  }
  return out;
}

}  // namespace

size_t diverged_evaluations(const TuneResult& r) {
  return static_cast<size_t>(std::count_if(r.history.begin(), r.history.end(),
                                           [](const TuneEvaluation& e) { return e.diverged; }));
}

std::string tuned_gains_yaml(const TuneResult& r, DofSet dofs) {
  if (r.best_diverged)
    return fmt::format(
        "# uuvtrack tune: NOT a result: the best evaluation of '{}' diverged ({} of {} "
        "evaluations did; {} {}, budget {}, seed {}); the gains below are those whose run lasted "
        "longest, and their objective {} is a divergence penalty.\n# Replaces the scenario's "
        "controllers map (a model section, if any, is not repeated).\ncontrollers:\n{}",
        r.controller, diverged_evaluations(r), r.history.size(), r.global_method, r.local_method,
        r.options.budget, r.options.seed, number_text(r.best_objective),
        config_yaml(r.best, dofs, "  "));
  return fmt::format(
      "# uuvtrack tune: the best gains found for '{}' ({} {}, budget {}, seed {}); objective "
      "{} -> {}\n# Replaces the scenario's controllers map (a model section, if "
      "any, is not repeated).\ncontrollers:\n{}",
      r.controller, r.global_method, r.local_method, r.options.budget, r.options.seed,
      number_text(r.start_objective), number_text(r.best_objective),
      config_yaml(r.best, dofs, "  "));
}

std::string tune_history_csv(const TuneResult& r) {
  std::string out = "evaluation,stage,objective,diverged,best_so_far";
  for (const TuneParameter& p : r.parameters) out += fmt::format(",{}", p.name());
  out += "\n";
  double best = std::numeric_limits<double>::infinity();
  for (const TuneEvaluation& e : r.history) {
    best = std::min(best, e.objective);
    out += fmt::format("{},{},{:.10g},{},{:.10g}", e.index, e.stage, e.objective,
                       e.diverged ? 1 : 0, best);
    for (double v : e.values) out += fmt::format(",{:.10g}", v);
    out += "\n";
  }
  return out;
}

std::string tune_report_markdown(const Scenario& s, const TuneResult& r, const RunResult& start,
                                 const RunResult& best) {
  const TuneObjective& o = r.options.objective;
  std::string weights;
  for (int i : s.dofs())
    weights += fmt::format("{}{} {}", weights.empty() ? "" : ", ",
                           kPoseNames[static_cast<size_t>(i)], number_text(o.weights[i]));
  int diverged = 0;
  for (const TuneEvaluation& e : r.history) diverged += e.diverged ? 1 : 0;
  std::string out =
      fmt::format("# Tuning `{}` ({}) on scenario `{}`\n\nScenario file `{}`, T = {} s. ",
                  r.controller, r.start.type, s.name, s.file, s.simulation.horizon_s);
  if (o.match_targets)
    out +=
        "**Calibration**: objective sum over DOFs of w_i [ln(IAE_i / IAE*_i)^2 + ln(ITAE_i / "
        "ITAE*_i)^2], the distance to the target table";
  else
    out += fmt::format("Objective: sum over DOFs of w_i {}_i", metric_name(o.metric));
  if (o.effort_weight > 0)
    out += fmt::format(" + {} x control effort", number_text(o.effort_weight));
  if (o.chattering_weight > 0)
    out += fmt::format(" + {} x total variation of tau", number_text(o.chattering_weight));
  out += fmt::format(
      ", weights {}. A diverged run scores {} x (2 - t_diverged / T).\n\n"
      "Search: {} simulations (budget), seed {}: NLopt {} (global, {:.0f} % of the budget) then "
      "{} (local, from the best point) on the unit cube, positive gains on a log scale; {} "
      "parameter(s), {}; {} evaluation(s) diverged.\n\n",
      weights, kDivergedPenalty, r.options.budget, r.options.seed, r.global_method,
      100 * r.options.global_share, r.local_method, r.parameters.size(),
      r.options.per_dof ? "one per gain and DOF" : "one per gain, shared by every DOF", diverged);
  out += fmt::format("**Objective: {} with the scenario's gains, {} tuned ({:+.1f} %).**\n\n",
                     number_text(r.start_objective), number_text(r.best_objective),
                     r.start_objective > 0
                         ? 100 * (r.best_objective - r.start_objective) / r.start_objective
                         : 0.0);
  out += "| gain | unit | lower | upper | start | tuned |\n|---|---|---|---|---|---|\n";
  for (const TuneParameter& p : r.parameters) {
    const Vec6& v = r.best.gains.at(p.section, p.key);
    out += fmt::format("| {} | {} | {} | {} | {} | {} |\n", p.name(), p.unit, number_text(p.lower),
                       number_text(p.upper), number_text(p.start),
                       number_text(v[p.dof >= 0 ? p.dof : s.dofs()[0]]));
  }
  for (const std::string& f : r.fixed) out += fmt::format("\nFixed: {}.", f);
  out += "\n\n## Metrics, scenario's gains -> tuned\n\n| metric |";
  for (int i : s.dofs()) out += fmt::format(" {} |", kPoseNames[static_cast<size_t>(i)]);
  out += "\n|---|";
  for (int k = 0; k < s.dofs().size(); ++k) out += "---|";
  out += "\n";
  const auto row = [&](const char* name, const Vec6& a, const Vec6& b) {
    out += fmt::format("| {} |", name);
    for (int i : s.dofs()) out += fmt::format(" {:.4g} -> {:.4g} |", a[i], b[i]);
    out += "\n";
  };
  row("IAE", start.metrics.IAE, best.metrics.IAE);
  row("ITAE", start.metrics.ITAE, best.metrics.ITAE);
  row("control effort", start.metrics.control_effort, best.metrics.control_effort);
  row("TV(tau)", start.metrics.tau_total_variation, best.metrics.tau_total_variation);
  out += fmt::format("\n## The tuned gains (tuned.yaml)\n\n```yaml\n{}```\n",
                     tuned_gains_yaml(r, s.dofs()));
  return out;
}

}  // namespace uuvtrack
