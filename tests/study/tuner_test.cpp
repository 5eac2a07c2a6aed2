// The tuner: improves the objective over the scenario's gains on a small budget, is
// deterministic by seed, keeps every evaluation inside the registry's bounds and the integer
// gains fixed, and scores a diverged run with a penalty instead of failing.

#include <gtest/gtest.h>

#include <cmath>

#include "support/baseline_support.h"
#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/study/tuner.h"

namespace uuvtrack {
namespace {

Scenario short_condition1(const std::string& controllers) {
  return test::condition1_with(controllers, 4.0, 100);
}

TuneOptions small_budget(unsigned seed = 1) {
  TuneOptions o;
  o.budget = 16;
  o.seed = seed;
  return o;
}

TEST(Tuner, ACancelledSearchStopsBetweenSimulationsAndSaysSo) {
  const Scenario s = short_condition1("bsmc: {}");
  TuneOptions o = small_budget();
  int polls = 0;
  o.cancelled = [&polls] { return ++polls > 3; };  // three simulations after the start, then stop
  try {
    tune(s, "bsmc", o);
    FAIL() << "a cancelled search returned";
  } catch (const TuneCancelled& e) {
    EXPECT_EQ(std::string(e.what()), "tuning 'bsmc' cancelled after 4 of 16 simulations");
  }
  EXPECT_EQ(polls, 4);
}

TEST(Tuner, ImprovesTheObjectiveOverTheDefaultsOnASmallBudget) {
  for (const char* type : {"bsmc", "pid", "adrc"}) {
    SCOPED_TRACE(type);
    const Scenario s = short_condition1(std::string(type) + ": {}");
    const TuneResult r = tune(s, type, small_budget());
    EXPECT_EQ(static_cast<int>(r.history.size()), 16);
    EXPECT_LT(r.best_objective, 0.9 * r.start_objective);
    // The best config really scores what the tuner says.
    EXPECT_NEAR(objective_of(simulate(s, r.best), r.options.objective, 4.0), r.best_objective,
                1e-12 * r.best_objective);
    EXPECT_NEAR(r.start_objective, objective_of(simulate(s, r.start), r.options.objective, 4.0),
                1e-12 * r.start_objective);
  }
}

TEST(Tuner, IsDeterministicBySeed) {
  const Scenario s = short_condition1("ismc: {}");
  const TuneResult a = tune(s, "ismc", small_budget(7)), b = tune(s, "ismc", small_budget(7));
  const TuneResult c = tune(s, "ismc", small_budget(8));
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t k = 0; k < a.history.size(); ++k) {
    EXPECT_EQ(a.history[k].values, b.history[k].values) << k;
    EXPECT_EQ(a.history[k].objective, b.history[k].objective) << k;
  }
  EXPECT_EQ(tune_history_csv(a), tune_history_csv(b));
  EXPECT_EQ(tuned_gains_yaml(a, s.dofs()), tuned_gains_yaml(b, s.dofs()));
  bool differs = false;
  for (size_t k = 1; k < std::min(a.history.size(), c.history.size()); ++k)
    differs = differs || a.history[k].values != c.history[k].values;
  EXPECT_TRUE(differs) << "another seed gives the same search";
}

TEST(Tuner, EveryEvaluationIsInsideTheBoundsAndIntegerGainsStayFixed) {
  const Scenario s = short_condition1("fdo-ntsmc: {ntsmc: {p: 5, q: 9}}");
  TuneOptions o = small_budget();
  o.per_dof = true;
  const TuneResult r = tune(s, "fdo-ntsmc", o);
  // 3 non-integer NTSMC gains and 4 FDO gains, on 5 DOFs
  EXPECT_EQ(r.parameters.size(), 7u * 5u);
  for (const TuneParameter& p : r.parameters) EXPECT_NE(p.key, "p");
  ASSERT_EQ(r.fixed.size(), 2u);
  const ControllerType* type = find_controller_type("fdo-ntsmc");
  for (const TuneEvaluation& e : r.history)
    for (size_t k = 0; k < r.parameters.size(); ++k) {
      const TuneParameter& p = r.parameters[k];
      const GainSpec* spec = type->find(p.section, p.key);
      ASSERT_NE(spec, nullptr);
      EXPECT_GE(e.values[k], spec->lower) << p.name();
      EXPECT_LE(e.values[k], spec->upper) << p.name();
      EXPECT_TRUE(spec->allows(e.values[k])) << p.name();
    }
  EXPECT_EQ(r.best.gains.at("ntsmc", "p"), r.start.gains.at("ntsmc", "p"));
  EXPECT_EQ(r.best.gains.at("ntsmc", "q"), r.start.gains.at("ntsmc", "q"));
}

TEST(Tuner, ADivergedRunIsAPenalisedEvaluation) {
  RunResult run;
  run.dofs = DofSet::paper();
  run.status = RunStatus::Diverged;
  run.diverged_at_s = 1.0;
  TuneObjective o;
  EXPECT_DOUBLE_EQ(objective_of(run, o, 4.0), kDivergedPenalty * 1.75);
  run.diverged_at_s = 3.0;  // lasting longer scores better
  EXPECT_DOUBLE_EQ(objective_of(run, o, 4.0), kDivergedPenalty * 1.25);
  // A tuning whose search space holds diverging gains finishes and reports them.
  const Scenario s = short_condition1("pid: {pid: {kp: 3, ki: 1, kd: 3}}");
  Scenario limited = s;
  limited.simulation.control_period_s = 0.05;  // a coarse sample time: large gains diverge
  limited.simulation.plant_step_s = 0.005;
  TuneOptions opts = small_budget();
  opts.budget = 24;
  const TuneResult r = tune(limited, "pid", opts);
  int diverged = 0;
  for (const TuneEvaluation& e : r.history) {
    diverged += e.diverged ? 1 : 0;
    if (e.diverged) {
      EXPECT_GE(e.objective, kDivergedPenalty);
    }
  }
  EXPECT_GT(diverged, 0);
  EXPECT_LT(r.best_objective, kDivergedPenalty);
}

TEST(Tuner, TheObjectiveWeighsTheDofsAndPenalisesEffortAndChattering) {
  RunResult run;
  run.dofs = DofSet::paper();
  run.metrics.IAE << 1, 2, 3, 0, 4, 5;
  run.metrics.ITAE << 10, 20, 30, 0, 40, 50;
  run.metrics.control_effort << 100, 100, 100, 0, 100, 100;
  run.metrics.tau_total_variation << 7, 7, 7, 0, 7, 7;
  TuneObjective o;
  o.metric = TuneObjective::Metric::kIAE;
  o.weights << 1, 0, 0, 99, 0, 2;  // phi is outside the set: its weight does not count
  EXPECT_DOUBLE_EQ(objective_of(run, o, 1.0), 1 + 10);
  o.metric = TuneObjective::Metric::kITAE;
  o.effort_weight = 0.01;
  o.chattering_weight = 1;
  EXPECT_DOUBLE_EQ(objective_of(run, o, 1.0), 10 + 100 + 5 * 1 + 5 * 7);
}

TEST(Tuner, TheCalibrationObjectiveIsTheRelativeDistanceToTheTargets) {
  const TuneObjective o = paper_table_objective(1, "bsmc");
  EXPECT_DOUBLE_EQ(o.target_IAE[kX], 1.0610);  // data/paper-tables.csv
  EXPECT_DOUBLE_EQ(o.target_ITAE[kPsi], 17.9366);
  RunResult run;
  run.dofs = DofSet::paper();
  run.metrics.IAE = o.target_IAE;
  run.metrics.ITAE = o.target_ITAE;
  EXPECT_NEAR(objective_of(run, o, 60), 0.0, 1e-24);
  run.metrics.IAE[kY] *= std::exp(1.0);   // ln ratio 1
  run.metrics.ITAE[kZ] /= std::exp(2.0);  // ln ratio -2
  EXPECT_NEAR(objective_of(run, o, 60), 1.0 + 4.0, 1e-12);
  EXPECT_THROW(paper_table_objective(1, "pid"), InputError);
  EXPECT_THROW(paper_table_objective(4, "bsmc"), InputError);
}

TEST(Tuner, TheSnippetLoadsBackAsTheBestGains) {
  const Scenario s = short_condition1("bsmc: {}");
  const TuneResult r = tune(s, "bsmc", small_budget());
  std::string text = s.source_text;
  text = text.substr(0, text.find("controllers:")) +
         tuned_gains_yaml(r, s.dofs()).substr(tuned_gains_yaml(r, s.dofs()).find("controllers:"));
  const Scenario back =
      load_scenario_text(text, "snippet", "scenarios/paper", builtin_file_reader());
  const ControllerConfig* c = back.find_controller("bsmc");
  ASSERT_NE(c, nullptr);
  for (const GainValues::Entry& e : r.best.gains.entries())
    for (int i : s.dofs())
      EXPECT_NEAR(c->gains.at(e.section, e.key)[i], e.value[i], 1e-5 * std::abs(e.value[i]) + 1e-12)
          << e.key;
}

}  // namespace
}  // namespace uuvtrack
