#include "tune_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>

#include "interrupt.h"
#include "uuvtrack/io/atomic_file.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/output_folder.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/io/scenario_tree.h"
#include "uuvtrack/paper/builtin.h"
#include "study_command.h"
#include "uuvtrack/study/study_runner.h"
#include "uuvtrack/study/study_tuning.h"

namespace uuvtrack::cli {

namespace {

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> out;
  size_t from = 0;
  while (true) {
    const size_t at = text.find(by, from);
    out.push_back(text.substr(from, at == std::string::npos ? std::string::npos : at - from));
    if (at == std::string::npos) return out;
    from = at + 1;
  }
}

double parse_number(const std::string& flag, const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || !std::isfinite(v) || v < 0)
    throw InputError(fmt::format("{} '{}': expected {}", flag, text, what));
  return v;
}

}  // namespace

void TuneFlags::add_to(CLI::App& app) {
  app.add_option("--objective", objective, "IAE, ITAE (default) or ISE, summed over the DOFs");
  app.add_option("--weights", weights,
                 "One weight per DOF of the scenario's set, e.g. 1,1,1,10,10 (default: all 1)");
  app.add_option("--penalty", penalty,
                 "Penalties added to the objective: effort=W (per N s of int |tau| dt), "
                 "chattering=W (per N of total variation of tau)");
  app.add_option("--budget", budget, "Simulations per controller (default 60)")
      ->check(CLI::Range(2, 1000000));
  app.add_option("--seed", seed, "Random seed of the global search (default 1)");
  app.add_flag("--per-dof", per_dof, "One parameter per gain and DOF (default: one per gain)");
  app.add_option("--horizon", horizon, "Replace the scenario's horizon (s), e.g. for quick tuning");
  app.add_option("--bounds", bounds,
                 "Tuning bounds in place of the registry's: SECTION.KEY=LO:HI[,...], e.g. "
                 "bsmc.c2=0.1:200");
  app.add_option("--jobs", jobs, "Threads simulating a study's draws at once (default 1)")
      ->check(CLI::Range(1, kMaxJobs));
  app.add_option("--study", study,
                 "Tune on a study's draws instead and score the gains on held-out draws "
                 "(docs/controllers.md, \"Tuning out of sample\")");
  train_option = app.add_option("--train", train,
                                "With --study: tune on the study's runs 0 .. N-1 (default 10)");
  test_option = app.add_option(
      "--test", test, "With --study: score on the held-out runs N .. N+M-1 (default 20)");
  aggregate_option = app.add_option(
      "--aggregate", aggregate,
      "With --study: the training draws' objectives make one as their mean (default), p90 or "
      "max");
}

void TuneFlags::check_study_flags() const {
  if (!study.empty()) return;
  for (const CLI::Option* o : {train_option, test_option, aggregate_option})
    if (o && o->count() > 0)
      throw InputError(fmt::format(
          "{} {}: only with --study STUDY.yaml (a scenario is one draw: nothing is held out)",
          o->get_name(), o->as<std::string>()));
}

Study TuneFlags::load_study() const {
  StudyOverrides overrides;
  if (!horizon.empty()) overrides.assignments.push_back("simulation.horizon=" + horizon);
  try {
    return load_study_file(study, overrides);
  } catch (const InputError& e) {
    if (horizon.empty()) throw;
    throw InputError(fmt::format("--horizon {}: {}", horizon, e.what()));
  }
}

TuneOptions TuneFlags::options(DofSet dofs) const {
  TuneOptions o;
  o.objective.metric = parse_metric(objective);
  if (!weights.empty()) {
    const std::vector<std::string> parts = split(weights, ',');
    if (static_cast<int>(parts.size()) != dofs.size())
      throw InputError(fmt::format(
          "--weights '{}': expected {} weights, one per DOF ({})", weights, dofs.size(), [&] {
            std::string n;
            for (int i : dofs)
              n += fmt::format("{}{}", n.empty() ? "" : " ", kPoseNames[static_cast<size_t>(i)]);
            return n;
          }()));
    o.objective.weights = Vec6::Zero();
    for (int k = 0; k < dofs.size(); ++k)
      o.objective.weights[dofs[k]] =
          parse_number("--weights", parts[static_cast<size_t>(k)], "numbers >= 0");
  }
  if (!penalty.empty())
    for (const std::string& part : split(penalty, ',')) {
      const size_t eq = part.find('=');
      const std::string key = part.substr(0, eq);
      if (eq == std::string::npos || (key != "effort" && key != "chattering"))
        throw InputError(
            fmt::format("--penalty '{}': expected effort=W and/or chattering=W", part));
      const double w = parse_number("--penalty", part.substr(eq + 1), "a weight >= 0");
      (key == "effort" ? o.objective.effort_weight : o.objective.chattering_weight) = w;
    }
  if (!bounds.empty())
    for (const std::string& part : split(bounds, ',')) {
      const size_t eq = part.find('='), dot = part.find('.'), colon = part.find(':', eq);
      if (eq == std::string::npos || dot == std::string::npos || dot > eq ||
          colon == std::string::npos)
        throw InputError(fmt::format("--bounds '{}': expected SECTION.KEY=LO:HI", part));
      TuneBound b;
      b.section = part.substr(0, dot);
      b.key = part.substr(dot + 1, eq - dot - 1);
      b.text = part;
      const auto number = [&](const std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v))
          throw InputError(fmt::format("--bounds '{}': '{}': expected a finite number", part, text));
        return v;
      };
      b.lower = number(part.substr(eq + 1, colon - eq - 1));
      b.upper = number(part.substr(colon + 1));
      if (!(b.lower < b.upper))
        throw InputError(fmt::format("--bounds '{}': expected LO < HI", part));
      o.bounds.push_back(b);
    }
  o.aggregate = parse_aggregate(aggregate);
  o.budget = budget;
  o.seed = seed;
  o.per_dof = per_dof;
  o.jobs = jobs;
  return o;
}

Scenario TuneFlags::load(const std::filesystem::path& file, int paper_condition) const {
  if (horizon.empty())
    return paper_condition ? builtin_paper_scenario(paper_condition) : load_scenario_file(file);
  // As `--set simulation.horizon=VALUE`: the scenario's own checks of its horizon apply.
  const std::vector<std::string> set{"simulation.horizon=" + horizon};
  try {
    Scenario s = paper_condition ? paper_scenario(paper_condition, {}, set)
                                 : load_scenario_file_with(file, set);
    s.source_text = fmt::format(
        "# uuvtrack: run with --horizon {} s (replacing the horizon written below)\n{}", horizon,
        s.source_text);
    return s;
  } catch (const InputError& e) {
    throw InputError(fmt::format("--horizon {}: {}", horizon, e.what()));
  }
}

RunResult write_tune_outputs(const std::filesystem::path& dir, const Scenario& s,
                             const TuneResult& result, const RunResult& start_run) {
  const RunResult best_run = simulate(s, result.best);
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "tuned.yaml", tuned_gains_yaml(result, s.dofs()));
  write_file_atomic(dir / "history.csv", tune_history_csv(result));
  write_file_atomic(dir / "report.md", tune_report_markdown(s, result, start_run, best_run));
  return best_run;
}

void print_bound_hits(const TuneResult& r) {
  std::fflush(stdout);  // after what was printed before
  for (const BoundHit& h : bound_hits(r))
    fmt::print(stderr, "uuvtrack {}: warning: {}\n", r.controller, bound_hit_text(h));
}

int TuneCommand::run_study() const {
  if (!scenario.empty())
    throw InputError(fmt::format(
        "--study {}: give either a scenario file ({}) or --study, not both", flags.study.string(),
        scenario.string()));
  if (flags.match_paper != 0)
    throw InputError(fmt::format(
        "--match-paper {}: calibrates on one scenario, not with --study", flags.match_paper));
  const Study study = flags.load_study();
  const TuneOptions options = flags.options(study.dofs);
  const Scenario base = study_run_scenario(study, study_run(study, 0));
  const ControllerConfig* config = base.find_controller(controller);
  if (!config) {
    std::string known;
    for (const std::string& k : study.controllers) known += (known.empty() ? "" : ", ") + k;
    throw InputError(fmt::format(
        "--controller '{}': no such controller in {}: expected one of: {}", controller,
        study.file, known));
  }
  check_bounds_match(options.bounds, {config->type});
  check_held_out_split(study, flags.train, flags.test);
  StagedFolder staging(out, "--out");
  set_staging(staging.path());
  fmt::print("{}: tuning '{}' on runs 0-{} ({} evaluations of {} simulations), scoring on runs "
             "{}-{}...\n",
             study.file, controller, flags.train - 1, options.budget, flags.train, flags.train,
             flags.train + flags.test - 1);
  std::fflush(stdout);
  const HeldOutTuning h = tune_held_out(study, controller, options, flags.train, flags.test);
  write_file_atomic(staging.path() / kOutputMarker,
                    "A uuvtrack tune folder (docs/controllers.md).\n");
  write_file_atomic(staging.path() / "tuned.yaml", tuned_gains_yaml(h.result, study.dofs));
  write_file_atomic(staging.path() / "history.csv", tune_history_csv(h.result));
  write_file_atomic(staging.path() / "held-out.csv", held_out_csv(h));
  write_file_atomic(staging.path() / "report.md", held_out_report_markdown(study, h));
  {
    const CommitLock lock;
    staging.commit();
  }
  const TuneResult& r = h.result;
  fmt::print("  objective: {} (lower is better); {:.1f} s\n", held_out_objective_label(options),
             h.seconds);
  fmt::print("  training draws (in sample), runs 0-{}: default {:.6g} -> tuned {:.6g} ({})\n",
             flags.train - 1, r.start_objective, r.best_objective,
             percent_change(r.start_objective, r.best_objective));
  fmt::print(
      "  held-out draws, runs {}-{}:  default {:.6g} -> tuned {:.6g} ({}); diverged {} -> {} of "
      "{}\n",
      flags.train, flags.train + flags.test - 1, h.test_default.aggregate,
      h.test_tuned.aggregate, held_out_change(h),
      h.test_default.diverged_count(), h.test_tuned.diverged_count(), flags.test);
  fmt::print("  -> {}/tuned.yaml, history.csv, held-out.csv, report.md\n", out.string());
  print_bound_hits(r);
  if (r.best_diverged || h.test_default.diverged_count() > 0 ||
      h.test_tuned.diverged_count() > 0) {
    fmt::print(stderr,
               "uuvtrack tune: runs diverged: {} of the best evaluation's {} training draws, {} "
               "(default gains) and {} (tuned) of the {} held-out draws\n",
               [&] {
                 for (const TuneEvaluation& e : r.history)
                   if (e.objective == r.best_objective) return e.diverged_draws;
                 return 0;
               }(),
               flags.train, h.test_default.diverged_count(), h.test_tuned.diverged_count(),
               flags.test);
    return 3;  // as a run that diverges
  }
  return 0;
}

int TuneCommand::run() const {
  flags.check_study_flags();
  if (!flags.study.empty()) return run_study();
  if (scenario.empty())
    throw InputError("tune: expected a scenario file or --study STUDY.yaml");
  const Scenario s = flags.load(scenario);
  TuneOptions options = flags.options(s.dofs());
  if (!s.find_controller(controller)) {
    std::string known;
    for (const ControllerConfig& k : s.controllers)
      known += fmt::format("{}{}", known.empty() ? "" : ", ", k.name);
    throw InputError(fmt::format("--controller '{}': no such controller in {}: expected one of: {}",
                                 controller, s.file, known));
  }
  check_bounds_match(options.bounds, {s.find_controller(controller)->type});
  if (flags.match_paper != 0) {
    const TuneObjective target =
        paper_table_objective(flags.match_paper, s.find_controller(controller)->type);
    options.objective.match_targets = true;
    options.objective.target_IAE = target.target_IAE;
    options.objective.target_ITAE = target.target_ITAE;
  }
  // Written into a staging folder beside --out and swapped in whole at the end: an interrupted
  // or failed tune leaves --out as it was.
  StagedFolder staging(out, "--out");
  set_staging(staging.path());
  const auto begin = std::chrono::steady_clock::now();
  const TuneResult r = tune(s, controller, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const RunResult start_run = simulate(s, r.start);
  write_file_atomic(staging.path() / kOutputMarker,
                    "A uuvtrack tune folder (docs/controllers.md).\n");
  write_tune_outputs(staging.path(), s, r, start_run);
  {
    const CommitLock lock;
    staging.commit();
  }
  const bool start_diverged = r.history.front().diverged;
  fmt::print("{}: tuned '{}' ({}) in {} simulations ({:.1f} s): {} {:.6g} -> {} {:.6g}\n", s.file,
             controller, r.start.type, r.history.size(), seconds,
             objective_label(options.objective, start_diverged), r.start_objective,
             objective_label(options.objective, r.best_diverged), r.best_objective);
  fmt::print("  -> {}/tuned.yaml, history.csv, report.md\n", out.string());
  print_bound_hits(r);
  if (r.best_diverged) {
    fmt::print(stderr,
               "uuvtrack tune: the best evaluation diverged ({} of {} did): no gains were found "
               "that run to the end; tuned.yaml says so and is no result\n",
               diverged_evaluations(r), r.history.size());
    return 3;  // as a run that diverges
  }
  return 0;
}

std::unique_ptr<TuneCommand> add_tune_command(CLI::App& app) {
  auto c = std::make_unique<TuneCommand>();
  c->app = app.add_subcommand(
      "tune",
      "Tune one controller's gains (NLopt: GN_ISRES, then LN_BOBYQA) for a tracking objective; "
      "write tuned.yaml, history.csv, report.md");
  c->app->add_option("scenario", c->scenario, "Scenario YAML file (or --study STUDY.yaml)");
  c->app->add_option("--controller", c->controller, "The controller to tune (its name)")
      ->required();
  c->app->add_option("--out", c->out, "Output folder (created if missing)")->required();
  c->flags.add_to(*c->app);
  c->app
      ->add_option("--match-paper", c->flags.match_paper,
                   "Calibrate instead: minimise the distance to the paper's Table N (1-3) IAE "
                   "and ITAE of the controller's type (fdo-ntsmc, ntsmc, bsmc)")
      ->check(CLI::Range(1, 3));
  return c;
}

}  // namespace uuvtrack::cli
