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
  o.budget = budget;
  o.seed = seed;
  o.per_dof = per_dof;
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

int TuneCommand::run() const {
  const Scenario s = flags.load(scenario);
  TuneOptions options = flags.options(s.dofs());
  if (!s.find_controller(controller)) {
    std::string known;
    for (const ControllerConfig& k : s.controllers)
      known += fmt::format("{}{}", known.empty() ? "" : ", ", k.name);
    throw InputError(fmt::format("--controller '{}': no such controller in {}: expected one of: {}",
                                 controller, s.file, known));
  }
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
  c->app->add_option("scenario", c->scenario, "Scenario YAML file")->required();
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
