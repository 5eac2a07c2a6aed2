// Runs stepped together with their plants in vector lanes (simulation_lanes.h) must give, run
// by run, exactly what each gives alone: every metric, the status, the divergence and every
// logged row, bit for bit.

#include "simulation/simulation_lanes.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/test_support.h"
#include "uuvtrack/paper/builtin.h"
#include "control/laws/ntsmc_batch.h"
#include "simulation/shared_input_tables.h"

namespace uuvtrack {
namespace {

template <typename T>
bool same_object_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

using test::same_bits;

/// What differs between two results of one run, or "".
std::string difference(const RunResult& a, const RunResult& b) {
  if (a.status != b.status) return "status";
  if (!same_object_bits(a.diverged_at_s, b.diverged_at_s)) return "diverged_at_s";
  if (a.divergence_cause != b.divergence_cause) return "divergence_cause";
  const Metrics &m = a.metrics, &n = b.metrics;
  const std::pair<const char*, std::pair<const Vec6*, const Vec6*>> vectors[] = {
      {"IAE", {&m.IAE, &n.IAE}},
      {"ITAE", {&m.ITAE, &n.ITAE}},
      {"ISE", {&m.ISE, &n.ISE}},
      {"RMS_error", {&m.RMS_error, &n.RMS_error}},
      {"max_abs_error_after_settling",
       {&m.max_abs_error_after_settling, &n.max_abs_error_after_settling}},
      {"control_effort", {&m.control_effort, &n.control_effort}},
      {"tau_total_variation", {&m.tau_total_variation, &n.tau_total_variation}},
      {"max_abs_tau", {&m.max_abs_tau, &n.max_abs_tau}},
      {"fraction_at_limit", {&m.fraction_at_limit, &n.fraction_at_limit}}};
  for (const auto& [name, v] : vectors)
    if (!same_bits(*v.first, *v.second)) return name;
  if (m.fdo_rms_error.has_value() != n.fdo_rms_error.has_value() ||
      (m.fdo_rms_error && !same_bits(*m.fdo_rms_error, *n.fdo_rms_error)))
    return "fdo_rms_error";
  if (!same_object_bits(m.duration_s, n.duration_s)) return "duration_s";
  const ThrusterMetrics &f = a.thruster_metrics, &g = b.thruster_metrics;
  if (!same_object_bits(f.thrust_effort, g.thrust_effort) ||
      !same_object_bits(f.max_residual_norm, g.max_residual_norm) ||
      !same_object_bits(f.fraction_infeasible, g.fraction_infeasible) ||
      !same_object_bits(f.fraction_saturated, g.fraction_saturated) ||
      f.max_abs_force.size() != g.max_abs_force.size() ||
      std::memcmp(f.max_abs_force.data(), g.max_abs_force.data(),
                  sizeof(double) * static_cast<size_t>(f.max_abs_force.size())) != 0)
    return "thruster_metrics";
  if (a.log.size() != b.log.size()) return "log size";
  for (size_t i = 0; i < a.log.size(); ++i) {
    const LogRow &r = a.log[i], &s = b.log[i];
    if (!same_object_bits(r.t, s.t) || !same_bits(r.eta, s.eta) || !same_bits(r.nu, s.nu) ||
        !same_bits(r.eta_d, s.eta_d) || !same_bits(r.tau, s.tau) ||
        !same_bits(r.delta, s.delta) || !same_bits(r.delta_true, s.delta_true) ||
        !same_bits(r.s, s.s) ||
        (!std::isnan(r.z1[0]) && !same_bits(r.z1, s.z1)))
      return "log row " + std::to_string(i);
  }
  return "";
}

/// Condition `c`'s scenario over `horizon` seconds, its plant's constants scaled by factors
/// in [0.8, 1.2] (the controllers keep the paper's model: mismatch).
Scenario varied_scenario(int c, double horizon, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> f(0.8, 1.2);
  Scenario s = builtin_paper_scenario(c);
  s.simulation.horizon_s = horizon;
  s.vehicle.m *= f(rng);
  s.vehicle.I_o *= f(rng);
  for (int i = 0; i < 6; ++i) {
    s.vehicle.M_A(i, i) *= f(rng);
    s.vehicle.D_L(i, i) *= f(rng);
  }
  return s;
}

struct Case {
  Scenario scenario;
  std::string controller;
  SharedInputs shared;
};

RunResult alone(const Case& c) {
  SimulationLoop sim(c.scenario, *c.scenario.find_controller(c.controller), 3, c.shared);
  while (sim.step()) {
  }
  return sim.take_result();
}

void expect_lanes_give_alone_bits(const std::vector<Case>& cases, int expected_in_lanes) {
  std::vector<std::unique_ptr<SimulationLoop>> sims;
  std::vector<SimulationLoop*> runs;
  int in_lanes = 0;
  for (const Case& c : cases) {
    sims.push_back(std::make_unique<SimulationLoop>(
        c.scenario, *c.scenario.find_controller(c.controller), 3, c.shared));
    runs.push_back(sims.back().get());
    in_lanes += sims.back()->plant_steps_in_lanes();
  }
  EXPECT_EQ(in_lanes, expected_in_lanes);
  run_in_lanes(runs);
  for (size_t i = 0; i < cases.size(); ++i) {
    ASSERT_TRUE(sims[i]->finished()) << "run " << i;
    const RunResult together = sims[i]->take_result();
    const RunResult own = alone(cases[i]);
    // A varied plant's observer's truth is computed (in lanes, observer_truth_lanes.h), not
    // taken from delta: the comparison below covers both ways.
    EXPECT_EQ(together.delta_true_computed, own.delta_true_computed) << "run " << i;
    EXPECT_EQ(difference(together, own), "") << "run " << i << " (" << cases[i].controller << ")";
    EXPECT_GT(own.metrics.IAE[0], 0.0);
  }
}

TEST(SimulationLanes, RunsInLanesGiveTheBitsTheyGiveAlone) {
  // Six runs of varied plants and the three controllers: a group of four and one of two, the
  // reference integrated by each run or shared, the disturbance computed or from oscillators.
  std::mt19937_64 rng(7);
  std::vector<Case> cases;
  const char* controllers[] = {"fdo-ntsmc", "ntsmc", "bsmc"};
  for (int i = 0; i < 6; ++i) {
    Scenario s = varied_scenario(1, 4.0, rng);
    SharedInputs shared;
    if (i % 2 == 1) {
      shared = make_shared_inputs(s);
      shared.disturbance = nullptr;
      shared.oscillators = make_shared_oscillators(s);
    }
    cases.push_back({s, controllers[i % 3], shared});
  }
  expect_lanes_give_alone_bits(cases, 6);
  EXPECT_TRUE(alone(cases[0]).delta_true_computed);  // the case tests what it says
}

/// The scenario with `controller`'s NTSMC (and FDO) gains scaled by factors in [0.8, 1.2].
Scenario with_varied_gains(Scenario s, const std::string& controller, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> f(0.8, 1.2);
  for (ControllerConfig& c : s.controllers) {
    if (c.name != controller) continue;
    for (const char* key : {"k", "alpha", "kappa"})
      c.gains.set("ntsmc", key, c.gains.at("ntsmc", key) * f(rng));
    if (c.type == "fdo-ntsmc")
      for (const char* key : {"beta1", "L"}) c.gains.set("fdo", key, c.gains.at("fdo", key) * f(rng));
  }
  return s;
}

TEST(SimulationLanes, NtsmcLawsInLanesGiveTheBitsTheyGiveAlone) {
  // Four FDO-NTSMC runs of varied plants and gains share the law's lanes (and the observer's),
  // two of them ending early; then four NTSMC runs of condition 2, one of which diverges.
  std::mt19937_64 rng(11);
  std::vector<Case> with_fdo;
  for (int i = 0; i < 4; ++i) {
    Scenario s = with_varied_gains(varied_scenario(1 + i % 2, i < 2 ? 1.5 : 3.0, rng),
                                   "fdo-ntsmc", rng);
    with_fdo.push_back({s, "fdo-ntsmc", i == 3 ? make_shared_inputs(s) : SharedInputs{}});
  }
  expect_lanes_give_alone_bits(with_fdo, 4);
  std::vector<Case> without;
  for (int i = 0; i < 4; ++i) {
    Scenario s = i == 0 ? builtin_paper_scenario(2) : varied_scenario(2, 36.0, rng);
    s.simulation.horizon_s = 36.0;
    without.push_back({with_varied_gains(s, "ntsmc", rng), "ntsmc", {}});
  }
  expect_lanes_give_alone_bits(without, 4);
  EXPECT_EQ(alone(without[0]).status, RunStatus::Diverged);  // the case tests what it says
}

/// The disturbance with each periodic term's amplitude scaled by a factor in [0.8, 1.2] and
/// its phase drawn in [-pi, pi] rad (the frequencies kept, as a study varies them).
void vary_disturbance(Scenario& s, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> f(0.8, 1.2), phase(-M_PI, M_PI);
  std::array<Signal, kMaxDofs> components;
  for (int i = 0; i < kMaxDofs; ++i) {
    std::vector<SignalTerm> terms = s.disturbance.delta[i].terms();
    for (SignalTerm& t : terms) {
      if (t.kind == SignalTerm::Kind::Cos) t = cos_term(t.a * f(rng), t.w, phase(rng), "", "", "");
      if (t.kind == SignalTerm::Kind::Cos2) t = cos2_term(t.a * f(rng), t.w, phase(rng), "", "", "");
    }
    components[static_cast<size_t>(i)] = Signal(terms);
  }
  s.disturbance.delta = VectorSignal(components);
}

TEST(SimulationLanes, OscillatorDisturbancesInLanesGiveTheBitsTheyGiveAlone) {
  // Four FDO-NTSMC runs of condition 1 whose disturbances differ in amplitudes and phases and
  // share the oscillators (so one horizon), one of them with a step window added.
  std::mt19937_64 rng(13);
  Scenario base = builtin_paper_scenario(1);
  base.simulation.horizon_s = 2.5;
  const auto oscillators = make_shared_oscillators(base);
  ASSERT_NE(oscillators, nullptr);
  std::vector<Case> cases;
  for (int i = 0; i < 4; ++i) {
    Scenario s = base;
    vary_disturbance(s, rng);
    if (i == 2) s.disturbance.steps.push_back({0.5, 1.5, Vec6(0.3, -0.2, 0.1, 0, 0.05, -0.04)});
    SharedInputs shared;
    shared.oscillators = oscillators;
    cases.push_back({s, "fdo-ntsmc", shared});
  }
  expect_lanes_give_alone_bits(cases, 4);
}

TEST(SimulationLanes, OnlyNtsmcLawsOfOneKindShareLanes) {
  const Scenario s = builtin_paper_scenario(1);
  const auto make = [&](const char* name) { return make_controller(*s.find_controller(name)); };
  const std::unique_ptr<Controller> a = make("fdo-ntsmc"), b = make("fdo-ntsmc"), c = make("ntsmc"),
                                    d = make("ntsmc"), e = make("bsmc");
  const VehicleModel paper(s.vehicle);
  VehicleParameters off_centre_parameters = s.vehicle;
  off_centre_parameters.r_G = Vec3(0.0, 0.0, 0.02);  // M_RB not diagonal: another shape
  const VehicleModel off_centre(off_centre_parameters);
  const auto can_take = [&](std::vector<Controller*> group,
                            std::vector<const VehicleModel*> models = {}) {
    if (models.empty()) models.assign(group.size(), &paper);
    return NtsmcController::Batch::can_take(group, models);
  };
  EXPECT_TRUE(can_take({a.get(), b.get()}));
  EXPECT_TRUE(can_take({c.get(), d.get()}));
  EXPECT_FALSE(can_take({a.get(), c.get()}));  // with and without an observer
  EXPECT_FALSE(can_take({c.get(), e.get()}));
  EXPECT_FALSE(can_take({}));
  EXPECT_FALSE(can_take({a.get(), b.get(), a.get(), b.get(), a.get()}));  // > 4
  EXPECT_FALSE(can_take({a.get(), b.get()}, {&paper, &off_centre}));      // two shapes
  // The registry's controllers give their batches: NTSMC's own for the groups it takes, the
  // one-by-one loop for the others (BSMC has no batched form).
  std::vector<Controller*> pair = {a.get(), b.get()}, mixed = {a.get(), c.get()},
                           bsmc = {e.get()};
  std::vector<const VehicleModel*> two(2, &paper), one(1, &paper);
  EXPECT_NE(dynamic_cast<NtsmcController::Batch*>(a->batch(pair, two).get()), nullptr);
  EXPECT_EQ(dynamic_cast<NtsmcController::Batch*>(a->batch(mixed, two).get()), nullptr);
  EXPECT_EQ(dynamic_cast<NtsmcController::Batch*>(e->batch(bsmc, one).get()), nullptr);
  EXPECT_THROW(NtsmcController::Batch(mixed, two), std::invalid_argument);
}

TEST(SimulationLanes, ARunThatDivergesOrEndsEarlyLeavesTheOthersUntouched) {
  // Condition 2's NTSMC diverges at about 34 s; beside it, runs of 2 s and of 36 s.
  std::mt19937_64 rng(8);
  Scenario diverging = builtin_paper_scenario(2);
  diverging.simulation.horizon_s = 36.0;
  std::vector<Case> cases = {{varied_scenario(1, 2.0, rng), "fdo-ntsmc", {}},
                             {diverging, "ntsmc", {}},
                             {varied_scenario(2, 36.0, rng), "fdo-ntsmc", {}},
                             {varied_scenario(1, 2.0, rng), "bsmc", {}}};
  expect_lanes_give_alone_bits(cases, 4);
  SimulationLoop check(diverging, *diverging.find_controller("ntsmc"));
  while (check.step()) {
  }
  EXPECT_EQ(check.result().status, RunStatus::Diverged);  // the case tests what it says
}

/// BlueROV2 Heavy's helix (6 DOF, full M, its eight thrusters) over `horizon` s, the plant's
/// constants scaled by factors in [0.8, 1.2] (the controllers keep the vehicle file's model).
Scenario varied_bluerov2_helix(double horizon, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> f(0.8, 1.2);
  Scenario s = load_scenario_file(std::filesystem::path(UUVTRACK_SOURCE_DIR) / "scenarios/bluerov2/helix.yaml");
  s.simulation.horizon_s = horizon;
  s.vehicle.m *= f(rng);
  s.vehicle.I_o *= f(rng);
  s.vehicle.M_A *= f(rng);
  s.vehicle.D_L *= f(rng);
  s.vehicle.r_G = Vec3(0.0, 0.0, 0.01 * f(rng));
  return s;
}

TEST(SimulationLanes, BlueRov2HelixRunsInLanesGiveTheBitsTheyGiveAlone) {
  // Six runs of varied BlueROV2 plants on the helix, its thrusters allocated by each run: the
  // three controllers, FDO-NTSMC's four of them sharing the law's and the errors' lanes.
  std::mt19937_64 rng(17);
  std::vector<Case> cases;
  for (int i = 0; i < 4; ++i) cases.push_back({varied_bluerov2_helix(3.0, rng), "fdo-ntsmc", {}});
  expect_lanes_give_alone_bits(cases, 4);
  std::vector<Case> mixed = {{varied_bluerov2_helix(3.0, rng), "ntsmc", {}},
                             {varied_bluerov2_helix(2.0, rng), "bsmc", {}},
                             {varied_bluerov2_helix(3.0, rng), "ntsmc", {}}};
  expect_lanes_give_alone_bits(mixed, 3);
  SimulationLoop with_thrusters(cases[0].scenario, *cases[0].scenario.find_controller("ntsmc"));
  EXPECT_TRUE(with_thrusters.plant_steps_in_lanes());
  while (with_thrusters.step()) {
  }
  EXPECT_GT(with_thrusters.result().thruster_metrics.thrust_effort, 0.0);  // the thrusters are used
}

TEST(SimulationLanes, RunsThatCannotGoInLanesRunAloneAmongThem) {
  std::mt19937_64 rng(9);
  Scenario off_centre = varied_scenario(1, 2.0, rng);
  off_centre.vehicle.r_G = Vec3(0.0, 0.0, 0.02);  // M_RB not diagonal: lanes of its own shape
  Scenario substeps = varied_scenario(1, 2.0, rng);
  substeps.simulation.control_period_s = 0.002;  // two plant steps per control period
  std::vector<Case> cases = {{varied_scenario(1, 2.0, rng), "fdo-ntsmc", {}},
                             {off_centre, "fdo-ntsmc", {}},
                             {substeps, "ntsmc", {}},
                             {varied_scenario(1, 2.0, rng), "bsmc", {}}};
  expect_lanes_give_alone_bits(cases, 3);
  SimulationLoop alone_only(substeps, *substeps.find_controller("ntsmc"));
  ControlPeriod p;
  EXPECT_THROW(alone_only.begin_control(p), std::logic_error);
  SimulationLoop lanes_run(cases[0].scenario, *cases[0].scenario.find_controller("fdo-ntsmc"));
  PlantStepInputs in;
  EXPECT_THROW(lanes_run.end_period(in.x), std::logic_error);  // no plant step begun
  lanes_run.begin_control(p);
  p.tau_cmd = lanes_run.controller().compute(p.e);
  lanes_run.actuate(p);
  lanes_run.begin_plant_step(p, in);
  EXPECT_TRUE(lanes_run.end_period(in.x));
  EXPECT_THROW(lanes_run.end_period(in.x), std::logic_error);  // that plant step has ended
}

}  // namespace
}  // namespace uuvtrack

namespace uuvtrack {
namespace {

TEST(NtsmcBatch, BothBuildsGiveEachControllerItsOwnBits) {
  // Four runs stepped alone by their own controllers; beside each, a twin controller computed
  // in lanes on the same tracking errors, in the SSE2 build and in the widest: the forces, the
  // surfaces and the observer's estimates must be the same bits at every step.
  for (bool widest : {false, true}) {
    std::mt19937_64 rng(widest ? 21 : 22);
    std::vector<Scenario> scenarios;
    for (int l = 0; l < kRunLanes; ++l)
      scenarios.push_back(
          with_varied_gains(varied_scenario(1 + l % 2, 1.0, rng), "fdo-ntsmc", rng));
    std::vector<std::unique_ptr<SimulationLoop>> sims;
    std::vector<std::unique_ptr<Controller>> twins;
    std::vector<Controller*> group;
    std::vector<const VehicleModel*> models;
    for (int l = 0; l < kRunLanes; ++l) {
      const ControllerConfig& config = *scenarios[l].find_controller("fdo-ntsmc");
      sims.push_back(std::make_unique<SimulationLoop>(scenarios[l], config));
      twins.push_back(make_controller(config));
      group.push_back(twins.back().get());
      models.push_back(&sims.back()->nominal());
    }
    NtsmcController::Batch lanes(group, models);
    lanes.use_widest(widest);
    const bool active[kRunLanes] = {true, true, false, true};  // a lane left out is untouched
    const auto plant_step = [](SimulationLoop& s, const ControlPeriod& p) {
      PlantStepInputs in;
      s.begin_plant_step(p, in);
      s.end_period(s.plant().rk4_step(in.attitude, in.x, in.tau, in.delta_start, in.delta_mid,
                                      in.delta_end, s.plant_step_s()));
    };
    for (int step = 0; step < 300; ++step) {
      ControlPeriod p[kRunLanes], mine[kRunLanes];
      const TrackingError* errors[kRunLanes];
      Vec6* tau_cmd[kRunLanes];
      const Vec6* tau[kRunLanes];
      for (int l = 0; l < kRunLanes; ++l) {
        sims[l]->begin_control(p[l]);
        mine[l] = p[l];
        errors[l] = &mine[l].e;
        tau_cmd[l] = &mine[l].tau_cmd;
        tau[l] = &mine[l].tau;
      }
      lanes.compute(errors, tau_cmd, active);
      for (int l = 0; l < kRunLanes; ++l) {
        SimulationLoop& s = *sims[l];
        p[l].tau_cmd = s.controller().compute(p[l].e);
        if (active[l]) {
          ASSERT_TRUE(same_bits(mine[l].tau_cmd, p[l].tau_cmd))
              << "step " << step << " lane " << l;
          ASSERT_TRUE(same_bits(twins[l]->s(), s.controller().s())) << "step " << step;
        }
        s.actuate(p[l]);
        s.controller().applied(p[l].e, p[l].tau, s.control_period_s());
        mine[l].tau = p[l].tau;
      }
      lanes.applied(errors, tau, active, sims[0]->control_period_s());
      for (int l = 0; l < kRunLanes; ++l) {
        if (active[l]) {
          ASSERT_TRUE(same_bits(*twins[l]->disturbance_estimate(),
                                  *sims[l]->controller().disturbance_estimate()))
              << "step " << step << " lane " << l;
        }
        plant_step(*sims[l], p[l]);
      }
      EXPECT_TRUE(same_bits(twins[2]->s(), Vec6(Vec6::Zero())));  // the lane left out never moved
    }
    EXPECT_GT(sims[0]->controller().disturbance_estimate()->norm(), 0.0);
  }
}

}  // namespace
}  // namespace uuvtrack
