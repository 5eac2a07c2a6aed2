// Shared inputs (the precomputed reference and disturbance, or the disturbance's oscillators)
// change nothing: a run that reads them gives the same bits as one that computes them itself,
// for Eq. 11 and geometric references, with one or several plant steps per control period,
// with the real plant's noise and current, and up to the same divergence. The inputs that
// `uuvtrack run`, `paper` and Python give a scenario's controllers (shared_inputs_for_controllers)
// are computed once for all of them, and only when there are several.

#include "simulation/shared_input_tables.h"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/simulation/simulation.h"
#include "support/test_support.h"

namespace uuvtrack {
namespace {

using test::kSource;

/// Bit equality of two vectors (NaN equal to the same NaN).
using test::same_bits;

Signal constant(double a) {
  SignalTerm term;
  term.a = a;
  return Signal({term});
}

void expect_same_run(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.status, b.status);
  EXPECT_EQ(a.diverged_at_s, b.diverged_at_s);
  EXPECT_EQ(a.divergence_cause, b.divergence_cause);
  const Metrics &m = a.metrics, &n = b.metrics;
  EXPECT_TRUE(same_bits(m.IAE, n.IAE));
  EXPECT_TRUE(same_bits(m.ITAE, n.ITAE));
  EXPECT_TRUE(same_bits(m.ISE, n.ISE));
  EXPECT_TRUE(same_bits(m.max_abs_error_after_settling, n.max_abs_error_after_settling));
  EXPECT_TRUE(same_bits(m.control_effort, n.control_effort));
  EXPECT_TRUE(same_bits(m.tau_total_variation, n.tau_total_variation));
  ASSERT_EQ(m.fdo_rms_error.has_value(), n.fdo_rms_error.has_value());
  if (m.fdo_rms_error) {
    EXPECT_TRUE(same_bits(*m.fdo_rms_error, *n.fdo_rms_error));
  }
  EXPECT_EQ(m.duration_s, n.duration_s);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (size_t i = 0; i < a.log.size(); ++i) {
    const LogRow &r = a.log[i], &s = b.log[i];
    ASSERT_EQ(r.t, s.t);
    for (const auto& [x, y] : {std::pair{&r.eta, &s.eta}, {&r.eta_d, &s.eta_d}, {&r.nu, &s.nu},
                               {&r.nu_d, &s.nu_d}, {&r.eta_e, &s.eta_e}, {&r.tau, &s.tau},
                               {&r.delta, &s.delta}, {&r.z1, &s.z1}, {&r.s, &s.s}})
      ASSERT_TRUE(same_bits(*x, *y)) << "row " << i << " at t = " << r.t;
  }
}

/// Every controller of `s`, without and with the inputs shared between them (as `uuvtrack
/// run` shares them): the same bits. Returns the runs.
std::vector<RunResult> expect_sharing_changes_nothing(const Scenario& s) {
  EXPECT_GT(s.controllers.size(), 1u);
  const SharedInputs shared = shared_inputs_for_controllers(s, s.controllers.size());
  EXPECT_TRUE(shared.reference && shared.disturbance);
  // oscillators, where the disturbance has periodic terms and no expression
  const std::shared_ptr<const SharedOscillators> oscillators = make_shared_oscillators(s);
  std::vector<RunResult> runs;
  for (const ControllerConfig& c : s.controllers) {
    SCOPED_TRACE(c.name);
    const RunResult own = simulate(s, c, 3);
    expect_same_run(own, simulate(s, c, 3, shared));
    expect_same_run(own, simulate(s, c, 3, {shared.reference, nullptr, nullptr}));
    expect_same_run(own, simulate(s, c, 3, {nullptr, shared.disturbance, nullptr}));
    if (oscillators) {
      expect_same_run(own, simulate(s, c, 3, {nullptr, nullptr, oscillators}));
      expect_same_run(own, simulate(s, c, 3, {shared.reference, nullptr, oscillators}));
    }
    runs.push_back(own);
  }
  return runs;
}

TEST(SharedInputs, Eq11ReferenceGivesTheSameBitsForEveryController) {
  Scenario s = builtin_paper_scenario(2);  // delta and its step windows
  s.simulation.horizon_s = 8;
  s.simulation.log_decimation = 1;
  expect_sharing_changes_nothing(s);
}

TEST(SharedInputs, SeveralPlantStepsPerControlPeriodGiveTheSameBits) {
  Scenario s = builtin_paper_scenario(3);
  s.simulation.horizon_s = 5;
  s.simulation.plant_step_s = 0.00025;  // four plant steps per control period
  s.simulation.control_period_s = 0.001;
  s.simulation.log_decimation = 1;
  ASSERT_EQ(s.simulation.substeps(), 4);
  expect_sharing_changes_nothing(s);
}

TEST(SharedInputs, GeometricReferenceWithTheRealPlantGivesTheSameBits) {
  Scenario s = load_scenario_file(kSource + "/scenarios/bluerov2/helix-real-plant.yaml");
  s.simulation.horizon_s = 4;
  s.simulation.log_decimation = 1;
  ASSERT_NE(s.reference.trajectory, nullptr);
  ASSERT_FALSE(s.sensors.is_identity());
  expect_sharing_changes_nothing(s);
}

TEST(SharedInputs, AReferenceThatDivergesStopsTheRunAtTheSameInstant) {
  Scenario s = builtin_paper_scenario(1);
  s.simulation.horizon_s = 30;
  // a constant pitch moment on the reference model: theta_d runs past 89 deg
  s.reference.tau_d = VectorSignal(
      {constant(50), constant(0), constant(0), constant(0), constant(5000), constant(0)});
  const std::vector<RunResult> runs = expect_sharing_changes_nothing(s);
  ASSERT_FALSE(runs.empty());
  EXPECT_EQ(runs[0].status, RunStatus::Diverged);
  EXPECT_NE(runs[0].divergence_cause.find("reference"), std::string::npos)
      << runs[0].divergence_cause;
}

TEST(SharedInputs, OneControllerComputesItsOwnAndSeveralShareOneReference) {
  Scenario s = builtin_paper_scenario(1);
  s.simulation.horizon_s = 2;
  // One controller reads each value once: a table would cost more than it saves.
  const SharedInputs alone = shared_inputs_for_controllers(s, 1);
  EXPECT_EQ(alone.reference, nullptr);
  EXPECT_EQ(alone.disturbance, nullptr);
  // Several: one reference and one disturbance for all, which each run only reads (the run
  // holds the tables, it does not copy or recompute them).
  const SharedInputs shared = shared_inputs_for_controllers(s, s.controllers.size());
  ASSERT_NE(shared.reference, nullptr);
  ASSERT_NE(shared.disturbance, nullptr);
  {
    std::vector<Simulation> runs;
    for (const ControllerConfig& c : s.controllers) runs.emplace_back(s, c, 0, shared);
    EXPECT_EQ(shared.reference.use_count(), static_cast<long>(s.controllers.size()) + 1);
    EXPECT_EQ(shared.disturbance.use_count(), static_cast<long>(s.controllers.size()) + 1);
  }
  EXPECT_EQ(shared.reference.use_count(), 1);
  // A torpedo AUV computes its reference online: nothing to share.
  const Scenario auv = load_scenario_file(kSource + "/scenarios/remus100/survey.yaml");
  EXPECT_EQ(shared_inputs_for_controllers(auv, 3).reference, nullptr);
}

TEST(SharedInputs, InputsOfAnotherHorizonAreRefused) {
  Scenario s = builtin_paper_scenario(1);
  s.simulation.horizon_s = 2;
  const SharedInputs shared = make_shared_inputs(s);
  Scenario longer = s;
  longer.simulation.horizon_s = 3;
  EXPECT_THROW(Simulation(longer, longer.controllers[0], 0, shared), std::invalid_argument);
}

TEST(SharedInputs, LongRunsComputeTheirInputsAsTheyGo) {
  SimulationOptions o;
  EXPECT_TRUE(shared_inputs_fit(o, true, true));  // the paper's 60 s at 1 ms: about 12 MB
  EXPECT_LT(shared_inputs_bytes(o, true, true), std::size_t{20} << 20);
  o.horizon_s = 3600 * 24;  // a day at 1 ms
  EXPECT_FALSE(shared_inputs_fit(o, true, true));
  Scenario s = builtin_paper_scenario(1);
  s.simulation = o;
  const SharedInputs none = make_shared_inputs(s);
  EXPECT_EQ(none.reference, nullptr);
  EXPECT_EQ(none.disturbance, nullptr);
}

}  // namespace
}  // namespace uuvtrack
