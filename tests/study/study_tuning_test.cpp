// Tuning out of sample: the split of a study's draws is disjoint and reproducible, the
// held-out scores are those of the study's own runs with those indices, the split's bad values
// are refused by name, and a gain that ends on its bound is flagged (and one inside is not).

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "support/baseline_support.h"
#include "uuvtrack/control/controller_factory.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/study/study_runner.h"
#include "uuvtrack/study/study_tuning.h"

namespace uuvtrack {
namespace {

namespace fs = std::filesystem;
const fs::path kStudyFolder = fs::path(UUVTRACK_SOURCE_DIR) / "studies";

/// Condition 1 for 1 s over plant and disturbance draws: 8 runs, BSMC and NTSMC.
Study tuning_study(const std::string& extra_vary = "") {
  StudyOverrides o;
  o.assignments = {"simulation.horizon=1"};
  return load_study_text(
      "scenario: ../scenarios/paper/condition1.yaml\n"
      "controllers: [bsmc, ntsmc]\n"
      "runs: 8\n"
      "seed: 5\n"
      "vary:\n"
      "  - {key: \"disturbance.delta[0].cos.phi\", uniform: [-pi, pi]}\n"
      "  - {key: vehicle.m, uniform: [0.7, 1.3], relative: true}\n" +
          extra_vary,
      "small.yaml", kStudyFolder, o);
}

TuneOptions tuning_budget() {
  TuneOptions o;
  o.budget = 6;
  return o;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StudyTuning, TheSplitIsDisjointAndReproducible) {
  const Study s = tuning_study();
  const std::vector<TuneDraw> train = study_draws(s, 0, 3), test = study_draws(s, 3, 4);
  std::set<std::uint64_t> indices;
  for (const TuneDraw& d : train) indices.insert(d.run_index);
  for (const TuneDraw& d : test) EXPECT_FALSE(indices.count(d.run_index)) << d.run_index;
  for (const TuneDraw& d : test) indices.insert(d.run_index);
  EXPECT_EQ(indices, (std::set<std::uint64_t>{0, 1, 2, 3, 4, 5, 6}));
  // Each draw is its run's plant: the mass the study draws for that index, different per run.
  std::set<double> masses;
  for (const std::vector<TuneDraw>* part : {&train, &test})
    for (const TuneDraw& d : *part) {
      const StudyRun run = study_run(s, static_cast<long>(d.run_index));
      EXPECT_EQ(d.scenario.vehicle.m, run.values[1]) << d.run_index;
      masses.insert(d.scenario.vehicle.m);
    }
  EXPECT_EQ(masses.size(), 7u);

  const HeldOutTuning a = tune_held_out(s, "bsmc", tuning_budget(), 3, 4);
  const HeldOutTuning b = tune_held_out(s, "bsmc", tuning_budget(), 3, 4);
  EXPECT_EQ(a.result.draws, 3u);
  ASSERT_EQ(a.test_tuned.objectives.size(), 4u);
  EXPECT_EQ(a.test_default.objectives, b.test_default.objectives);
  EXPECT_EQ(a.test_tuned.objectives, b.test_tuned.objectives);
  EXPECT_EQ(tune_history_csv(a.result), tune_history_csv(b.result));
  EXPECT_EQ(held_out_csv(a), held_out_csv(b));
  // Another training set gives another search.
  const HeldOutTuning c = tune_held_out(s, "bsmc", tuning_budget(), 2, 4);
  EXPECT_NE(tune_history_csv(a.result), tune_history_csv(c.result));
}

TEST(StudyTuning, TheHeldOutDefaultScoresAreTheStudysOwnRuns) {
  const Study s = tuning_study();
  const HeldOutTuning h = tune_held_out(s, "ntsmc", tuning_budget(), 3, 5);
  // `uuvtrack study` of the same study: the rows of runs 3-7 give the same ITAE sums.
  const fs::path dir = fs::temp_directory_path() / ("uuvtrack-study-tuning-" +
                                                    std::to_string(::getpid()));
  fs::remove_all(dir);
  StudyOptions options;
  options.resamples = 200;
  run_study(s, dir, options);
  std::ifstream in(dir / "runs.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) header.push_back(cell);
  }
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  int checked = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells[column("controller")] != "ntsmc") continue;
    const long index = std::stol(cells[column("index")]);
    if (index < 3) continue;
    double itae = 0;
    for (const char* dof : {"x", "y", "z", "theta", "psi"})
      itae += std::stod(cells[column(std::string("ITAE_") + dof)]);
    EXPECT_NEAR(h.test_default.objectives[static_cast<size_t>(index - 3)], itae, 1e-8 * itae)
        << "run " << index;
    ++checked;
  }
  EXPECT_EQ(checked, 5);
  fs::remove_all(dir);
}

TEST(StudyTuning, BadSplitsAreRefusedByName) {
  const Study s = tuning_study();
  EXPECT_EQ(error_of([&] { check_held_out_split(s, 0, 3); }),
            "--train 0: expected at least 1 draw");
  EXPECT_EQ(error_of([&] { check_held_out_split(s, 3, 0); }), "--test 0: expected at least 1 draw");
  EXPECT_EQ(error_of([&] { check_held_out_split(s, 5, 4); }),
            "--train 5 --test 4: 9 draws, but small.yaml has runs: 8: expected train + test <= 8 "
            "(or raise the study's `runs:`)");
  const Study grid = tuning_study("  - {key: controllers.bsmc.bsmc.c1, values: [1, 2]}\n");
  EXPECT_EQ(error_of([&] { check_held_out_split(grid, 2, 2); }),
            "small.yaml:8: `controllers.bsmc.bsmc.c1` is a grid axis: tuning out of sample needs "
            "draws of one distribution; expected `vary:` entries with uniform, normal, "
            "truncated_normal or log_uniform only");
}

TEST(StudyTuning, TheAggregatesAreTheMeanTheNinetiethPercentileAndTheMax) {
  const std::vector<double> v{4, 1, 3, 10, 2};  // sorted 1 2 3 4 10
  EXPECT_DOUBLE_EQ(aggregate_of(v, TuneAggregate::kMean), 4.0);
  EXPECT_DOUBLE_EQ(aggregate_of(v, TuneAggregate::kP90), 4 + 0.6 * 6);  // rank 3.6
  EXPECT_DOUBLE_EQ(aggregate_of(v, TuneAggregate::kMax), 10.0);
  for (TuneAggregate a : {TuneAggregate::kMean, TuneAggregate::kP90, TuneAggregate::kMax})
    EXPECT_EQ(aggregate_of({2.5}, a), 2.5);
  EXPECT_EQ(error_of([] { parse_aggregate("median"); }),
            "--aggregate 'median': expected one of: mean, p90, max");
}

TEST(StudyTuning, AGainThatEndsOnItsBoundIsFlaggedAndOneInsideIsNot) {
  // Condition 1's BSMC over 4 s with eps held in [0.01, 0.02]: the search (seed 1, 30
  // evaluations) ends with c1 on its registry upper bound 20 and c2 at 47.2 of 50 (within 1 %
  // of the log range [0.05, 50]), eps at 0.0107 and phi at 0.097, both inside their bounds.
  const Scenario s = test::condition1_with("bsmc: {bsmc: {c1: 1, c2: 2, eps: 1, phi: 0}}", 4.0, 100);
  TuneOptions o;
  o.budget = 30;
  o.bounds = {{"bsmc", "eps", 0.01, 0.02, "bsmc.eps=0.01:0.02"}};
  const TuneResult r = tune(s, "bsmc", o);
  ASSERT_TRUE(r.improved);
  std::set<std::string> upper, lower;
  for (const BoundHit& h : bound_hits(r)) (h.upper ? upper : lower).insert(h.parameter);
  EXPECT_EQ(upper, (std::set<std::string>{"bsmc.c1", "bsmc.c2"}));
  EXPECT_TRUE(lower.empty());
  // Each flag is true of the value, and no value inside its bounds' 1 % margins is flagged.
  for (size_t k = 0; k < r.parameters.size(); ++k) {
    const TuneParameter& p = r.parameters[k];
    const double u = p.log_scale
                         ? std::log(r.best_values[k] / p.lower) / std::log(p.upper / p.lower)
                         : (r.best_values[k] - p.lower) / (p.upper - p.lower);
    EXPECT_EQ(upper.count(p.name()) > 0, u >= 0.99) << p.name() << " u = " << u;
  }
  const std::string md = gains_table_markdown(r, s.dofs());
  EXPECT_NE(md.find("| bsmc.c1 | 1/s | 0.05 | 20 | 1 | 20 | **upper** |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| bsmc.eps | m/s^2 and rad/s^2 | 0.01 | 0.02 | 0.02 |"), std::string::npos)
      << md;  // the start, 1, clamped into the user's bounds
  EXPECT_NE(tuned_gains_yaml(r, s.dofs())
                .find("# bsmc.c1 = 20 is at its upper bound 20: widen `bounds`? (--bounds "
                      "bsmc.c1=LO:HI)\n"),
            std::string::npos);
  // A gain at 0 is at the limit of its rule: flagged, but not "widen".
  TuneResult at_zero = r;
  at_zero.parameters = {r.parameters[3]};  // phi, [0, 1], linear
  at_zero.best_values = {0.005};
  ASSERT_EQ(bound_hits(at_zero).size(), 1u);
  EXPECT_EQ(bound_hit_text(bound_hits(at_zero)[0]),
            "bsmc.phi = 0.005 is at its lower bound 0, the least its rule allows");
  at_zero.best_values = {0.011};
  EXPECT_TRUE(bound_hits(at_zero).empty());
  at_zero.improved = false;  // the scenario's own gains, not the search's: never flagged
  at_zero.best_values = {0};
  EXPECT_TRUE(bound_hits(at_zero).empty());
}

TEST(StudyTuning, BoundsThatBreakTheRuleOrNameNoGainAreRefused) {
  const ControllerConfig c =
      default_controller_config("bsmc", test::condition1_with("bsmc: {}", 1.0).vehicle);
  EXPECT_EQ(error_of([&] {
              tune_parameters(c, DofSet::paper(), false, {{"bsmc", "c1", -1, 2, "bsmc.c1=-1:2"}});
            }),
            "--bounds 'bsmc.c1=-1:2': expected finite LO < HI, each a positive gain (the rule of bsmc.c1)");
  EXPECT_EQ(error_of([&] { check_bounds_match({{"ntsmc", "kappa", 1, 2, "ntsmc.kappa=1:2"}},
                                              {"bsmc"}); }),
            "--bounds 'ntsmc.kappa=1:2': ntsmc.kappa is no gain to tune here: expected one of: "
            "bsmc.c1, bsmc.c2, bsmc.eps, bsmc.phi");
}

TEST(StudyTuning, TheObjectiveIsNamedAsItIs) {
  TuneObjective o;
  EXPECT_EQ(objective_label(o), "ITAE");
  o.chattering_weight = 1e-4;
  EXPECT_EQ(objective_label(o), "ITAE + 0.0001 x chattering");
  o.effort_weight = 0.5;
  o.weights[3] = 10;
  EXPECT_EQ(objective_label(o), "weighted ITAE + 0.5 x effort + 0.0001 x chattering");
  TuneOptions options;
  options.aggregate = TuneAggregate::kP90;
  EXPECT_EQ(held_out_objective_label(options), "p90 over the draws of ITAE");
}

}  // namespace
}  // namespace uuvtrack
