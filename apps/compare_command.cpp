#include "compare_command.h"

#include <fmt/format.h>

#include "interrupt.h"
#include "uuvtrack/io/atomic_file.h"
#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/output_folder.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/study/study_tuning.h"

namespace uuvtrack::cli {

namespace {

/// Adds every registered type the scenario does not have yet, at its defaults, named by type.
void add_all_types(Scenario& s) {
  for (const ControllerType& t : controller_registry()) {
    bool present = false;
    for (const ControllerConfig& c : s.controllers) present = present || c.type == t.name;
    if (!present && !s.find_controller(t.name))
      s.controllers.push_back(default_controller_config(t.name, s.vehicle));
  }
}

/// The scenario's text with its controllers replaced by the tuned ones, when `controllers:` is
/// its last top-level key; otherwise the text with a note (the gains are in tuned.yaml).
std::string tuned_source(const std::string& text, const std::string& snippet) {
  const size_t at = text.rfind("\ncontrollers:");
  if (at != std::string::npos) {
    bool last = true;
    for (size_t line = text.find('\n', at + 1); line != std::string::npos && last;
         line = text.find('\n', line + 1))
      if (line + 1 < text.size()) {
        const char c = text[line + 1];
        last = c == ' ' || c == '#' || c == '\n' || c == '\t' || c == '\r';
      }
    if (last)
      return fmt::format("{}# uuvtrack compare: the tuned gains (each search: ../tune/NAME/)\n{}",
                         text.substr(0, at + 1), snippet);
  }
  return fmt::format("{}\n# uuvtrack compare: tuned gains in ../tuned.yaml\n", text);
}

double sum(const Vec6& v, DofSet dofs) {
  double s = 0;
  for (int i : dofs) s += v[i];
  return s;
}

/// Compares one scenario into `dir`; returns its Markdown section.
std::string compare_one(const Scenario& s, const TuneFlags& flags, const std::filesystem::path& dir,
                        bool& any_diverged) {
  const TuneOptions options = flags.options(s.dofs());
  std::vector<RunResult> defaults, tuned;
  std::vector<TuneResult> results;
  std::string snippet = "controllers:\n";
  Scenario tuned_scenario = s;
  tuned_scenario.controllers.clear();
  for (const ControllerConfig& c : s.controllers) {
    fmt::print("[{}] tuning {} ({} simulations)...\n", s.name, c.name, options.budget);
    std::fflush(stdout);
    const TuneResult r = tune(s, c.name, options);
    RunResult start_run = simulate(s, c);
    RunResult best_run = write_tune_outputs(dir / "tune" / c.name, s, r, start_run);
    fmt::print("[{}] {}: {} {:.6g} -> {} {:.6g}\n", s.name, c.name,
               objective_label(options.objective, r.history.front().diverged), r.start_objective,
               objective_label(options.objective, r.best_diverged), r.best_objective);
    any_diverged = any_diverged || start_run.status == RunStatus::Diverged ||
                   best_run.status == RunStatus::Diverged;
    const std::string one = tuned_gains_yaml(r, s.dofs());
    snippet += one.substr(one.find("controllers:\n") + 13);
    tuned_scenario.controllers.push_back(r.best);
    defaults.push_back(std::move(start_run));
    tuned.push_back(std::move(best_run));
    results.push_back(r);
  }
  write_run_folder(dir / "default", s, defaults);
  tuned_scenario.source_text = tuned_source(s.source_text, snippet);
  write_run_folder(dir / "tuned", tuned_scenario, tuned);
  write_file_atomic(dir / "tuned.yaml", snippet);

  const DofSet dofs = s.dofs();
  std::string md = fmt::format(
      "## {}\n\n{} (`{}`), T = {} s. Objective {} (weights and penalties as given), budget {} "
      "simulations per controller, seed {}.\n\n"
      "| controller | objective default | objective tuned | change | sum IAE default | sum IAE "
      "tuned | sum ITAE default | sum ITAE tuned |\n|---|---|---|---|---|---|---|---|\n",
      s.name, s.description, s.file, s.simulation.horizon_s, objective_label(options.objective),
      options.budget, options.seed);
  // A diverged run's objective is a penalty and its metrics cover only the time before it
  // diverged: shown as such (as tables.md does), never as numbers that read as tracking.
  const auto objective = [](double value, bool diverged) {
    return diverged ? fmt::format("diverged (penalty {:.4g})", value) : fmt::format("{:.4g}", value);
  };
  const auto metric_sum = [&](const RunResult& run, const Vec6& metric) {
    return run.status == RunStatus::Diverged
               ? fmt::format("diverged at {:.3f} s", run.diverged_at_s)
               : fmt::format("{:.4f}", sum(metric, dofs));
  };
  for (size_t k = 0; k < results.size(); ++k) {
    const TuneResult& r = results[k];
    const bool start_diverged = r.history.front().diverged;
    const std::string change =
        start_diverged || r.best_diverged || !(r.start_objective > 0)
            ? std::string("-")
            : fmt::format("{:+.1f} %",
                          100 * (r.best_objective - r.start_objective) / r.start_objective);
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.controller,
                      objective(r.start_objective, start_diverged),
                      objective(r.best_objective, r.best_diverged), change,
                      metric_sum(defaults[k], defaults[k].metrics.IAE),
                      metric_sum(tuned[k], tuned[k].metrics.IAE),
                      metric_sum(defaults[k], defaults[k].metrics.ITAE),
                      metric_sum(tuned[k], tuned[k].metrics.ITAE));
  }
  const auto table = [&](const char* title, const std::vector<RunResult>& runs, bool itae) {
    std::string t = fmt::format("\n{} per DOF:\n\n| controller |", title);
    for (int i : dofs) t += fmt::format(" {} |", kPoseNames[static_cast<size_t>(i)]);
    t += "\n|---|";
    for (int k = 0; k < dofs.size(); ++k) t += "---|";
    t += "\n";
    for (const RunResult& r : runs) {
      t += fmt::format("| {} |", r.controller);
      if (r.status == RunStatus::Diverged) {
        for (int k = 0; k < dofs.size(); ++k)
          t += k == 0 ? fmt::format(" diverged at {:.3f} s |", r.diverged_at_s) : " - |";
        t += "\n";
        continue;
      }
      for (int i : dofs) t += fmt::format(" {:.4f} |", itae ? r.metrics.ITAE[i] : r.metrics.IAE[i]);
      t += "\n";
    }
    return t;
  };
  md += table("IAE, default gains,", defaults, false);
  md += table("IAE, tuned gains,", tuned, false);
  md += table("ITAE, default gains,", defaults, true);
  md += table("ITAE, tuned gains,", tuned, true);
  md += "\nRun folders: `default/` and `tuned/`; each controller's search: `tune/NAME/`.\n\n";
  return md;
}

}  // namespace

int CompareCommand::run_study() const {
  if (paper || !scenario.empty())
    throw InputError(fmt::format("--study {}: give a scenario file, --paper or --study, one only",
                                 flags.study.string()));
  if (all_types)
    throw InputError("--all-types: adds types to a scenario, not to a study (name them in its "
                     "`controllers:`)");
  const Study study = flags.load_study();
  const TuneOptions options = flags.options(study.dofs);
  {
    const Scenario base = study_run_scenario(study, study_run(study, 0));
    std::vector<std::string> types;
    for (const std::string& name : study.controllers)
      types.push_back(base.find_controller(name)->type);
    check_bounds_match(options.bounds, types);
  }
  check_held_out_split(study, flags.train, flags.test);
  StagedFolder staging(out, "--out");
  set_staging(staging.path());
  const std::filesystem::path& root = staging.path();
  write_file_atomic(root / kOutputMarker, "A uuvtrack comparison folder (docs/controllers.md).\n");
  std::vector<HeldOutTuning> tunings;
  std::string snippet = "controllers:\n";
  bool any_diverged = false;
  for (const std::string& name : study.controllers) {
    fmt::print("[{}] tuning {} on runs 0-{} ({} evaluations of {} simulations), scoring on runs "
               "{}-{}...\n",
               study.file, name, flags.train - 1, options.budget, flags.train, flags.train,
               flags.train + flags.test - 1);
    std::fflush(stdout);
    HeldOutTuning h = tune_held_out(study, name, options, flags.train, flags.test);
    const std::filesystem::path dir = root / "tune" / name;
    std::filesystem::create_directories(dir);
    write_file_atomic(dir / "tuned.yaml", tuned_gains_yaml(h.result, study.dofs));
    write_file_atomic(dir / "history.csv", tune_history_csv(h.result));
    write_file_atomic(dir / "held-out.csv", held_out_csv(h));
    write_file_atomic(dir / "report.md", held_out_report_markdown(study, h));
    const std::string one = tuned_gains_yaml(h.result, study.dofs);
    snippet += one.substr(one.find("controllers:\n") + 13);
    any_diverged = any_diverged || h.result.best_diverged || h.test_default.diverged_count() > 0 ||
                   h.test_tuned.diverged_count() > 0;
    print_bound_hits(h.result);
    tunings.push_back(std::move(h));
  }
  write_file_atomic(root / "tuned.yaml", snippet);
  const auto score = [](double v, int diverged) {
    return diverged ? fmt::format("{:.4g} ({} diverged)", v, diverged) : fmt::format("{:.4g}", v);
  };
  std::string table =
      "| controller | training: default | training: tuned | held out: default | held out: tuned "
      "| held-out change | gains at a bound |\n|---|---:|---:|---:|---:|---:|---|\n";
  for (const HeldOutTuning& h : tunings) {
    const TuneResult& r = h.result;
    int best_diverged = 0;
    for (const TuneEvaluation& e : r.history)
      if (e.objective == r.best_objective) {
        best_diverged = e.diverged_draws;
        break;
      }
    std::string bounds;
    for (const BoundHit& b : bound_hits(r))
      bounds += fmt::format("{}{} ({})", bounds.empty() ? "" : ", ", b.parameter,
                            b.upper ? "upper" : "lower");
    table += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", r.controller,
                         score(r.start_objective, r.history.front().diverged_draws),
                         score(r.best_objective, best_diverged),
                         score(h.test_default.aggregate, h.test_default.diverged_count()),
                         score(h.test_tuned.aggregate, h.test_tuned.diverged_count()),
                         held_out_change(h),
                         bounds.empty() ? "-" : bounds);
  }
  double seconds = 0;
  for (const HeldOutTuning& h : tunings) seconds += h.seconds;
  const std::string md = fmt::format(
      "# Fair comparison out of sample: every controller tuned on the same draws, scored on "
      "others\n\n"
      "Study `{}` (scenario `{}`, seed {}). Each controller was tuned on the study's runs 0-{} "
      "({} training draws) with the same objective, budget ({} evaluations) and seed ({}), "
      "then scored, with the scenario's gains (default) and with the tuned ones, on runs {}-{} "
      "({} held-out draws) that no search saw. Score: the {} (lower is better; a diverged run "
      "scores {} x (2 - t_diverged / T)). {:.1f} s in all.\n\n{}\n"
      "Each controller's search, bounds and per-draw scores: `tune/NAME/report.md`; all tuned "
      "gains: `tuned.yaml`.\n",
      study.file, study.scenario_file.string(), study.seed, flags.train - 1, flags.train,
      options.budget, options.seed, flags.train, flags.train + flags.test - 1, flags.test,
      held_out_objective_label(options), kDivergedPenalty, seconds, table);
  write_file_atomic(root / "comparison.md", md);
  {
    const CommitLock lock;
    staging.commit();
  }
  fmt::print("\n{}\n-> {}\n", table, (out / "comparison.md").string());
  return any_diverged ? 3 : 0;
}

int CompareCommand::run() const {
  flags.check_study_flags();
  if (!flags.study.empty()) return run_study();
  std::vector<Scenario> scenarios;
  if (paper) {
    if (!scenario.empty())
      throw InputError("--paper: give either a scenario file or --paper, not both");
    for (int n = 1; n <= 3; ++n) scenarios.push_back(flags.load({}, n));
  } else {
    if (scenario.empty())
      throw InputError("compare: expected a scenario file (or --paper, or --study STUDY.yaml)");
    scenarios.push_back(flags.load(scenario));
  }
  for (Scenario& s : scenarios) {
    if (all_types) add_all_types(s);
    const TuneOptions options = flags.options(s.dofs());  // bad flags fail before anything runs
    std::vector<std::string> types;
    for (const ControllerConfig& c : s.controllers) types.push_back(c.type);
    check_bounds_match(options.bounds, types);
  }
  // Everything goes into a staging folder beside --out, swapped in whole at the end.
  StagedFolder staging(out, "--out");
  set_staging(staging.path());
  const std::filesystem::path& root = staging.path();
  write_file_atomic(root / kOutputMarker, "A uuvtrack comparison folder (docs/controllers.md).\n");
  bool any_diverged = false;
  std::string md =
      "# Fair comparison: every controller tuned with the same budget, objective and seed\n\n"
      "`default` is the scenario's gains; `tuned` the best found by `uuvtrack tune` "
      "(NLopt GN_ISRES then LN_BOBYQA within each gain's registry bounds; integer gains "
      "fixed). Tuned on the scenario itself: an in-sample result, not a prediction (`compare "
      "--study` scores out of sample).\n\n";
  for (const Scenario& s : scenarios) {
    const std::filesystem::path dir = paper ? root / s.name : root;
    md += compare_one(s, flags, dir, any_diverged);
  }
  write_file_atomic(root / "comparison.md", md);
  {
    const CommitLock lock;
    staging.commit();
  }
  fmt::print("-> {}\n", (out / "comparison.md").string());
  return any_diverged ? 3 : 0;
}

std::unique_ptr<CompareCommand> add_compare_command(CLI::App& app) {
  auto c = std::make_unique<CompareCommand>();
  c->app = app.add_subcommand(
      "compare",
      "Tune every controller of a scenario with the same budget and objective; write default/ "
      "and tuned/ run folders and comparison.md");
  c->app->add_option("scenario", c->scenario, "Scenario YAML file (or --paper)");
  c->app->add_option("--out", c->out, "Output folder (created if missing)")->required();
  c->app->add_flag("--paper", c->paper,
                   "The paper's three conditions (built in), each in DIR/conditionN/");
  c->app->add_flag("--all-types", c->all_types,
                   "Add every registered controller type missing from the scenario, at its "
                   "defaults");
  c->flags.add_to(*c->app);
  return c;
}

}  // namespace uuvtrack::cli
