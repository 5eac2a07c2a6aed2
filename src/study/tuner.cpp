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
#include "uuvtrack/core/parallel.h"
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

const char* aggregate_name(TuneAggregate aggregate) {
  switch (aggregate) {
    case TuneAggregate::kMean:
      return "mean";
    case TuneAggregate::kP90:
      return "p90";
    case TuneAggregate::kMax:
      return "max";
  }
  return "";
}

TuneAggregate parse_aggregate(const std::string& text) {
  if (text == "mean") return TuneAggregate::kMean;
  if (text == "p90") return TuneAggregate::kP90;
  if (text == "max") return TuneAggregate::kMax;
  throw InputError(fmt::format("--aggregate '{}': expected one of: mean, p90, max", text));
}

double aggregate_of(std::vector<double> values, TuneAggregate aggregate) {
  if (values.empty()) throw std::invalid_argument("aggregate_of: no values");
  std::sort(values.begin(), values.end());
  switch (aggregate) {
    case TuneAggregate::kMean: {
      double sum = 0;
      for (double v : values) sum += v;
      return sum / static_cast<double>(values.size());
    }
    case TuneAggregate::kP90: {
      const double rank = 0.9 * static_cast<double>(values.size() - 1);
      const size_t below = static_cast<size_t>(std::floor(rank));
      const size_t above = std::min(below + 1, values.size() - 1);
      const double share = rank - static_cast<double>(below);
      return values[below] + share * (values[above] - values[below]);
    }
    case TuneAggregate::kMax:
      return values.back();
  }
  return 0;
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

namespace {

/// The user's bound of `spec` in `section`, checked, or nullptr.
const TuneBound* user_bound(const std::vector<TuneBound>& bounds, const std::string& section,
                            const GainSpec& spec) {
  for (const TuneBound& b : bounds) {
    if (b.section != section || b.key != spec.key) continue;
    if (spec.is_integer())
      throw InputError(fmt::format("--bounds '{}': {}.{} is an integer gain, fixed when tuning",
                                   b.text, b.section, b.key));
    if (!(std::isfinite(b.lower) && std::isfinite(b.upper) && b.lower < b.upper &&
          spec.allows(b.lower) && spec.allows(b.upper)))
      throw InputError(fmt::format(
          "--bounds '{}': expected finite LO < HI, each {} (the rule of {}.{})", b.text,
          spec.expected_text(), b.section, b.key));
    return &b;
  }
  return nullptr;
}

}  // namespace

std::vector<TuneParameter> tune_parameters(const ControllerConfig& config, DofSet dofs,
                                           bool per_dof, const std::vector<TuneBound>& bounds) {
  const ControllerType* type = find_controller_type(config.type);
  if (!type) throw std::invalid_argument("unknown controller type '" + config.type + "'");
  std::vector<TuneParameter> out;
  for (const GainSectionSpec& section : type->sections)
    for (const GainSpec& spec : section.gains) {
      const TuneBound* bound = user_bound(bounds, section.name, spec);
      if (spec.is_integer()) continue;
      const Vec6 v = config.gains.contains(section.name, spec.key)
                         ? config.gains.at(section.name, spec.key)
                         : Vec6::Constant(spec.default_value);
      TuneParameter p;
      p.section = section.name;
      p.key = spec.key;
      p.lower = bound ? bound->lower : spec.lower;
      p.upper = bound ? bound->upper : spec.upper;
      p.log_scale = p.lower > 0;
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


void check_bounds_match(const std::vector<TuneBound>& bounds,
                        const std::vector<std::string>& types) {
  std::vector<std::string> known;  // SECTION.KEY of every gain to tune, once each
  for (const std::string& type : types)
    for (const GainSectionSpec& section : find_controller_type(type)->sections)
      for (const GainSpec& g : section.gains) {
        const std::string name = section.name + "." + g.key;
        if (!g.is_integer() && std::find(known.begin(), known.end(), name) == known.end())
          known.push_back(name);
      }
  for (const TuneBound& b : bounds)
    if (std::find(known.begin(), known.end(), b.section + "." + b.key) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(fmt::format(
          "--bounds '{}': {}.{} is no gain to tune here: expected one of: {}", b.text, b.section,
          b.key, list));
    }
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

/// A draw as the search runs it: metrics only, its inputs shared across evaluations.
struct PreparedDraw {
  Scenario scenario;
  std::uint64_t run_index = 0;
  SharedInputs shared;
  const ControllerConfig* config = nullptr;  // in `scenario`
};

/// Sharing costs about 200 bytes per plant step and draw (shared_inputs.h); above this total
/// the draws compute their inputs themselves (slower, the same bits).
constexpr double kMaxSharedBytes = 1024.0 * 1024 * 1024;

std::vector<PreparedDraw> prepare(const std::vector<TuneDraw>& draws,
                                  const std::string& controller) {
  std::vector<PreparedDraw> out(draws.size());
  double steps = 0;
  for (const TuneDraw& d : draws)
    steps += d.scenario.simulation.horizon_s / d.scenario.simulation.plant_step_s;
  const bool share = 200.0 * steps <= kMaxSharedBytes;
  for (size_t k = 0; k < draws.size(); ++k) {
    out[k].scenario = draws[k].scenario;
    out[k].scenario.simulation.log_decimation = std::numeric_limits<int>::max();
    out[k].run_index = draws[k].run_index;
    if (share) out[k].shared = make_shared_inputs(out[k].scenario);
  }
  for (PreparedDraw& d : out) {
    d.config = d.scenario.find_controller(controller);
    if (!d.config) {
      std::string known;
      for (const ControllerConfig& c : d.scenario.controllers)
        known += fmt::format("{}{}", known.empty() ? "" : ", ", c.name);
      throw InputError(fmt::format(
          "--controller '{}': no such controller in {}: expected one of: {}", controller,
          d.scenario.file, known));
    }
  }
  return out;
}

/// Every draw's objective for the parameters' `values` (empty: each draw's own config).
DrawScores score(const std::vector<PreparedDraw>& draws,
                 const std::vector<TuneParameter>& parameters, const std::vector<double>& values,
                 const TuneOptions& options) {
  DrawScores s;
  s.objectives.resize(draws.size());
  s.diverged.resize(draws.size());
  s.runs.resize(draws.size());
  parallel_for(draws.size(), options.jobs, [&](size_t k) {
    const PreparedDraw& d = draws[k];
    const ControllerConfig c =
        values.empty() ? *d.config
                       : with_parameters(*d.config, parameters, values, d.scenario.dofs());
    s.runs[k] = simulate(d.scenario, c, d.run_index, d.shared);
    s.objectives[k] = objective_of(s.runs[k], options.objective, d.scenario.simulation.horizon_s);
  });
  for (size_t k = 0; k < draws.size(); ++k)
    s.diverged[k] = s.runs[k].status == RunStatus::Diverged ||
                    !(s.objectives[k] < 2.0 * kDivergedPenalty);
  s.aggregate = aggregate_of(s.objectives, options.aggregate);
  return s;
}

struct Search {
  const std::vector<PreparedDraw>* draws = nullptr;
  const TuneOptions* options = nullptr;
  bool stopped = false;
  const std::vector<TuneParameter>* parameters = nullptr;
  int budget = 0;
  std::string stage;
  std::vector<TuneEvaluation>* history = nullptr;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_u;

  double evaluate(const std::vector<double>& u) {
    std::vector<double> values(u.size());
    for (size_t k = 0; k < u.size(); ++k) values[k] = to_gain((*parameters)[k], u[k]);
    const DrawScores s = score(*draws, *parameters, values, *options);
    TuneEvaluation e;
    e.index = static_cast<int>(history->size());
    e.stage = stage;
    e.values = values;
    e.objective = s.aggregate;
    e.diverged_draws = s.diverged_count();
    e.diverged = e.diverged_draws > 0;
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
  if (search->options->cancelled && search->options->cancelled()) {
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

void check_options(const Scenario& scenario, const TuneOptions& options) {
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
}

}  // namespace

int DrawScores::diverged_count() const {
  return static_cast<int>(std::count(diverged.begin(), diverged.end(), true));
}

DrawScores score_draws(const std::vector<TuneDraw>& draws, const std::string& controller,
                       const std::vector<TuneParameter>& parameters,
                       const std::vector<double>& values, const TuneOptions& options) {
  if (draws.empty()) throw std::invalid_argument("score_draws: no draws");
  return score(prepare(draws, controller), parameters, values, options);
}

TuneResult tune(const Scenario& scenario, const std::string& controller,
                const TuneOptions& options) {
  return tune_draws({TuneDraw{scenario, 0}}, controller, options);
}

TuneResult tune_draws(const std::vector<TuneDraw>& draw_list, const std::string& controller,
                      const TuneOptions& options) {
  if (draw_list.empty()) throw std::invalid_argument("tune_draws: no draws");
  const Scenario& first = draw_list.front().scenario;
  const ControllerConfig* config = first.find_controller(controller);
  if (!config) {
    std::string known;
    for (const ControllerConfig& c : first.controllers)
      known += fmt::format("{}{}", known.empty() ? "" : ", ", c.name);
    throw InputError(fmt::format("--controller '{}': no such controller in {}: expected one of: {}",
                                 controller, first.file, known));
  }
  check_options(first, options);
  TuneResult r;
  r.controller = controller;
  r.options = options;
  r.start = *config;
  r.draws = draw_list.size();
  r.parameters = tune_parameters(*config, first.dofs(), options.per_dof, options.bounds);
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

  const std::vector<PreparedDraw> draws = prepare(draw_list, controller);
  Search search;
  search.draws = &draws;
  search.options = &options;
  search.parameters = &r.parameters;
  search.budget = options.budget;
  search.history = &r.history;
  // Evaluation 0: each draw's own gains, as written (not their projection on the search
  // space), so that "best <= start" compares with what the user had.
  const DrawScores start = score(draws, r.parameters, {}, options);
  r.start_objective = start.aggregate;
  std::vector<double> u0(n);
  for (size_t k = 0; k < n; ++k) u0[k] = to_unit(r.parameters[k], r.parameters[k].start);
  {
    TuneEvaluation e;
    e.index = 0;
    e.stage = "start";
    for (const TuneParameter& p : r.parameters) e.values.push_back(p.start);
    e.objective = r.start_objective;
    e.diverged_draws = start.diverged_count();
    e.diverged = e.diverged_draws > 0;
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
    r.best_values.resize(n);
    for (size_t k = 0; k < n; ++k) r.best_values[k] = to_gain(r.parameters[k], search.best_u[k]);
    r.best = with_parameters(*config, r.parameters, r.best_values, first.dofs());
    r.best_objective = search.best;
    r.improved = true;
  } else {
    r.best = *config;  // nothing better found: keep the scenario's gains
    r.best_objective = r.start_objective;
    r.best_values = r.history.front().values;
  }
  // The best evaluation (the first of the lowest objective) diverged, or its metrics were not
  // finite (objective_of scores those 2 x the penalty).
  const auto best = std::min_element(
      r.history.begin(), r.history.end(),
      [](const TuneEvaluation& a, const TuneEvaluation& b) { return a.objective < b.objective; });
  r.best_diverged = best->diverged || !(best->objective < 2.0 * kDivergedPenalty);
  return r;
}

std::vector<BoundHit> bound_hits(const TuneResult& r) {
  std::vector<BoundHit> out;
  if (!r.improved) return out;  // the start's gains, not the search's
  for (size_t k = 0; k < r.parameters.size(); ++k) {
    const TuneParameter& p = r.parameters[k];
    const double u = to_unit(p, r.best_values[k]);
    if (u <= 0.01) out.push_back({p.name(), false, r.best_values[k], p.lower});
    if (u >= 0.99) out.push_back({p.name(), true, r.best_values[k], p.upper});
  }
  return out;
}

std::string bound_hit_text(const BoundHit& h) {
  const std::string gain = h.parameter.substr(0, h.parameter.find('['));
  if (!h.upper && h.bound == 0)  // every gain's rule is >= 0 or > 0: 0 cannot be widened
    return fmt::format("{} = {:.6g} is at its lower bound 0, the least its rule allows",
                       h.parameter, h.value);
  return fmt::format("{} = {:.6g} is at its {} bound {:.6g}: widen `bounds`? (--bounds {}=LO:HI)",
                     h.parameter, h.value, h.upper ? "upper" : "lower", h.bound, gain);
}

std::string objective_label(const TuneObjective& o, bool diverged) {
  if (diverged) return "divergence penalty";
  if (o.match_targets) return "distance to the paper's table";
  std::string label = metric_name(o.metric);
  bool weighted = false;
  for (int i = 0; i < kMaxDofs; ++i)
    weighted = weighted || (o.weights[i] != 0 && o.weights[i] != 1);
  if (weighted) label = "weighted " + label;
  if (o.effort_weight > 0) label += fmt::format(" + {:g} x effort", o.effort_weight);
  if (o.chattering_weight > 0) label += fmt::format(" + {:g} x chattering", o.chattering_weight);
  return label;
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

std::string gains_table_markdown(const TuneResult& r, DofSet dofs) {
  const std::vector<BoundHit> hits = bound_hits(r);
  std::string out =
      "| gain | unit | lower | upper | start | tuned | at a bound |\n|---|---|---|---|---|---|---|\n";
  for (const TuneParameter& p : r.parameters) {
    const Vec6& v = r.best.gains.at(p.section, p.key);
    std::string flag = "-";
    for (const BoundHit& h : hits)
      if (h.parameter == p.name()) flag = h.upper ? "**upper**" : "**lower**";
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", p.name(), p.unit,
                       number_text(p.lower), number_text(p.upper), number_text(p.start),
                       number_text(v[p.dof >= 0 ? p.dof : dofs[0]]), flag);
  }
  for (const BoundHit& h : hits) out += fmt::format("\n**{}**\n", bound_hit_text(h));
  return out;
}

size_t diverged_evaluations(const TuneResult& r) {
  return static_cast<size_t>(std::count_if(r.history.begin(), r.history.end(),
                                           [](const TuneEvaluation& e) { return e.diverged; }));
}

namespace {

std::string bound_comments(const TuneResult& r) {
  std::string out;
  for (const BoundHit& h : bound_hits(r)) out += "# " + bound_hit_text(h) + "\n";
  return out;
}

}  // namespace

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
      "any, is not repeated).\n{}controllers:\n{}",
      r.controller, r.global_method, r.local_method, r.options.budget, r.options.seed,
      number_text(r.start_objective), number_text(r.best_objective),
      bound_comments(r), config_yaml(r.best, dofs, "  "));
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
  out += gains_table_markdown(r, s.dofs());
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
