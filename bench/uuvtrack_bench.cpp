// Benchmarks of the hot paths: the plant right-hand side and one control step of each
// controller, in the paper's 5 DOF (diagonal M) and in 6 DOF with a full M, and one whole 60 s
// condition-1 run of each controller (RK4, logging included), and a run as a study runs it
// (metrics only, the reference and disturbance precomputed and shared), and the vector math of
// the sliding-mode laws against the scalar library.
// Run: build/bench/uuvtrack_bench

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "uuvtrack/paper/builtin.h"
#include "simulation/disturbance_oscillators.h"
#include "core/fractional_powers.h"
#include "simulation/plant_lanes.h"
#include "uuvtrack/io/scenario_loader.h"
#include "simulation/shared_input_tables.h"
#include "uuvtrack/simulation/simulation.h"
#include "simulation/simulation_lanes.h"

namespace {

using namespace uuvtrack;

const Scenario& condition1() {
  static const Scenario s = builtin_paper_scenario(1);
  return s;
}

/// The paper's vehicle (5 DOF, diagonal M) or a 6-DOF one with a full M: the paper's vehicle
/// given roll, an off-centre r_G and off-diagonal added mass and damping.
VehicleParameters vehicle(bool six_dof) {
  VehicleParameters p = condition1().vehicle;
  if (!six_dof) return p;
  p.dofs = DofSet::all();
  p.I_o(0, 0) = 20;
  p.M_A(3, 3) = 10;
  p.D_L(3, 3) = 30;
  p.D_quadratic[3] = 40;
  p.r_G = Vec3(0.01, 0, 0.02);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (i != j) p.M_A(i, j) = p.D_L(i, j) = 0.5;
  return p;
}

Vec6 sample_eta(bool six_dof) {
  return (Vec6() << 15.3, 7.4, 2.9, six_dof ? 0.05 : 0.0, -0.1, 0.4).finished();
}
Vec6 sample_nu(bool six_dof) {
  return (Vec6() << 0.45, 0.02, -0.03, six_dof ? 0.01 : 0.0, -0.01, 0.13).finished();
}

void BM_PlantRightHandSide(benchmark::State& state, bool six_dof) {
  const VehicleModel model(vehicle(six_dof));
  const Vec6 mask = model.dofs().mask();
  const Vec6 eta = sample_eta(six_dof), tau = 20.0 * mask, delta = 0.1 * mask;
  Vec6 nu = sample_nu(six_dof);
  for (auto _ : state) {
    benchmark::DoNotOptimize(nu);
    const Attitude a(eta);
    const Vec6 eta_dot = model.J_times(a, nu);
    const Vec6 nu_dot = model.nu_dot(a, nu, tau, delta);
    benchmark::DoNotOptimize(eta_dot);
    benchmark::DoNotOptimize(nu_dot);
  }
}
BENCHMARK_CAPTURE(BM_PlantRightHandSide, paper_5dof, false);
BENCHMARK_CAPTURE(BM_PlantRightHandSide, full_6dof, true);

/// One RK4 plant step of the paper's vehicle (condition 1's step, 1 ms), per run: alone
/// (VehicleModel::rk4_step), or four runs at once in vector lanes (plant_lanes.h), SSE2 or the
/// widest build; the lanes' time is divided by four.
PlantStepInputs sample_plant_step() {
  PlantStepInputs s;
  s.x << sample_eta(false), sample_nu(false);
  s.attitude = Attitude(Vec6(s.x.head<6>()));
  const Vec6 mask = DofSet::paper().mask();
  s.tau = 20.0 * mask;
  s.delta_start = 0.1 * mask;
  s.delta_mid = 0.11 * mask;
  s.delta_end = 0.12 * mask;
  return s;
}

void BM_PlantStep(benchmark::State& state) {
  const VehicleModel model(vehicle(false));
  PlantStepInputs s = sample_plant_step();
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.x);
    const Vec12 x = model.rk4_step(s.attitude, s.x, s.tau, s.delta_start, s.delta_mid,
                                   s.delta_end, 1e-3);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_PlantStep);

void BM_PlantStepInLanes(benchmark::State& state, bool widest) {
  const VehicleModel model(vehicle(false));
  PlantLanes lanes;
  lanes.use_widest(widest);
  PlantStepInputs in[kRunLanes];
  for (int l = 0; l < kRunLanes; ++l) {
    lanes.set_vehicle(l, model);
    in[l] = sample_plant_step();
  }
  Vec12 x[kRunLanes];
  for (auto _ : state) {
    benchmark::DoNotOptimize(in[0].x);
    lanes.rk4_step(in, 1e-3, x);
    benchmark::DoNotOptimize(x[0]);
  }
  state.counters["per_run"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kRunLanes,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_PlantStepInLanes, sse2, false);
BENCHMARK_CAPTURE(BM_PlantStepInLanes, widest, true);

/// delta(t) and tau_d(t) of a scenario at successive times 1 ms apart.
void time_signals(benchmark::State& state, const Scenario& s) {
  double t = 0;
  for (auto _ : state) {
    t += 1e-3;
    benchmark::DoNotOptimize(s.disturbance(t));
    benchmark::DoNotOptimize(s.reference.tau_d(t));
  }
}

void BM_DisturbanceAndReferenceInput(benchmark::State& state) { time_signals(state, condition1()); }
BENCHMARK(BM_DisturbanceAndReferenceInput);

/// The condition-1 scenario with its signals written as muParser expressions (nine of them).
Scenario condition1_as_expressions() {
  std::string text = std::string(*builtin_file("scenarios/paper/condition1.yaml"));
  const auto replace = [&](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("- cos: {a: 0.3, w: 0.2*pi, phi: -pi/3}", "- 0.3*cos(0.2*pi*t - pi/3)");
  replace("- cos: {a: 0.4, w: 0.4*pi, phi: -pi/4}", "- 0.4*cos(0.4*pi*t - pi/4)");
  replace("- cos: {a: 0.6, w: 0.6*pi, phi: -pi/6}", "- 0.6*cos(0.6*pi*t - pi/6)");
  replace("- cos: {a: 0.2, w: 0.2*pi, phi: -pi/2}", "- 0.2*cos(0.2*pi*t - pi/2)");
  replace("- cos: {a: 0.3, w: 0.4*pi, phi: -pi/3}", "- 0.3*cos(0.4*pi*t - pi/3)");
  for (const char* a : {"30", "20", "-12", "12"})
    replace(std::string("- cos2: {a: ") + a + ", w: 0.1*pi}",
            std::string("- ") + a + "*cos(0.1*pi*t)^2");
  return load_scenario_text(text, "expressions", "scenarios/paper", builtin_file_reader());
}

/// The same condition-1 signals written as muParser expressions, for the cost of expressions.
void BM_DisturbanceAndReferenceInputAsExpressions(benchmark::State& state) {
  const Scenario s = condition1_as_expressions();
  if (!s.reference.tau_d[1].uses_expressions()) state.SkipWithError("expressions not used");
  time_signals(state, s);
}
BENCHMARK(BM_DisturbanceAndReferenceInputAsExpressions);

/// The same late in a study's thread: the thread has evaluated the expressions of earlier runs
/// (each run's scenario has its own), which its cache of parsers (signal.cpp) still holds.
void BM_DisturbanceAndReferenceInputAsExpressionsAfterEarlierRuns(benchmark::State& state) {
  for (int run = 0; run < 6; ++run) {
    const Scenario earlier = condition1_as_expressions();
    benchmark::DoNotOptimize(earlier.disturbance(0.0));
    benchmark::DoNotOptimize(earlier.reference.tau_d(0.0));
  }
  const Scenario s = condition1_as_expressions();
  time_signals(state, s);
}
BENCHMARK(BM_DisturbanceAndReferenceInputAsExpressionsAfterEarlierRuns);

/// NTSMC's six fractional powers at once (fractional_powers.h), in each way this processor
/// runs, against six calls of std::pow, and the FDO's six cube roots against std::cbrt; one
/// component is 0 (roll, outside the set).
const Vec6 kLawErrors = (Vec6() << 0.31, -2.2e-3, 4.1e-5, 0.0, -0.07, 1.3e-2).finished();
template <typename F>
void time_on_law_errors(benchmark::State& state, const F& f) {
  Vec6 x = kLawErrors;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(f(x));
  }
}
void BM_FractionalPowers(benchmark::State& state, VectorMath m) {
  if (!vector_math_runs(m)) return state.SkipWithError("this processor lacks the instructions");
  const Vec6 y = Vec6::Constant(7.0 / 5.0);
  time_on_law_errors(state, [&](const Vec6& x) { return abs_powers(x, y, m); });
}
BENCHMARK_CAPTURE(BM_FractionalPowers, avx2, VectorMath::kAvx2);
BENCHMARK_CAPTURE(BM_FractionalPowers, sse2, VectorMath::kSse2);
void BM_FractionalPowersWithStdPow(benchmark::State& state) {
  time_on_law_errors(state, [](const Vec6& x) {
    return Vec6(x.unaryExpr([](double v) { return std::pow(std::abs(v), 7.0 / 5.0); }));
  });
}
BENCHMARK(BM_FractionalPowersWithStdPow);
void BM_CubeRoots(benchmark::State& state, VectorMath m) {
  if (!vector_math_runs(m)) return state.SkipWithError("this processor lacks the instructions");
  time_on_law_errors(state, [&](const Vec6& x) { return cube_roots(x, m); });
}
BENCHMARK_CAPTURE(BM_CubeRoots, avx2, VectorMath::kAvx2);
BENCHMARK_CAPTURE(BM_CubeRoots, sse2, VectorMath::kSse2);
BENCHMARK_CAPTURE(BM_CubeRoots, own_scalar, VectorMath::kScalar);
void BM_CubeRootsWithStdCbrt(benchmark::State& state) {
  time_on_law_errors(state, [](const Vec6& x) {
    return Vec6(x.unaryExpr([](double v) { return std::cbrt(v); }));
  });
}
BENCHMARK(BM_CubeRootsWithStdCbrt);

/// One control instant as the simulator does it: the Eq. 11 reference sample, the error
/// system in the controller's model, compute and applied.
void BM_ControlStep(benchmark::State& state, const char* type, bool six_dof) {
  const VehicleModel model(vehicle(six_dof));
  const Vec6 mask = model.dofs().mask();
  const ControllerConfig* in_scenario = condition1().find_controller(type);
  const ControllerConfig config =
      in_scenario ? *in_scenario : default_controller_config(type, vehicle(six_dof));
  auto controller = make_controller(config);
  const Vec6 eta = sample_eta(six_dof), nu = sample_nu(six_dof);
  const Vec6 eta_d = eta + 0.01 * mask, nu_d = nu + 0.002 * mask;
  const Vec6 tau_d = 10.0 * mask;
  for (auto _ : state) {
    const Attitude a(eta), a_d(eta_d);
    const TrackingError e = tracking_error(model, 0.0, eta, a, nu,
                                           model_reference_sample(model, eta_d, a_d, nu_d, tau_d));
    const Vec6 tau = controller->compute(e);
    controller->applied(e, tau, 1e-3);
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK_CAPTURE(BM_ControlStep, fdo_ntsmc, "fdo-ntsmc", false);
BENCHMARK_CAPTURE(BM_ControlStep, ntsmc, "ntsmc", false);
BENCHMARK_CAPTURE(BM_ControlStep, bsmc, "bsmc", false);
BENCHMARK_CAPTURE(BM_ControlStep, fdo_ntsmc_6dof, "fdo-ntsmc", true);
BENCHMARK_CAPTURE(BM_ControlStep, ntsmc_6dof, "ntsmc", true);
BENCHMARK_CAPTURE(BM_ControlStep, bsmc_6dof, "bsmc", true);
BENCHMARK_CAPTURE(BM_ControlStep, pid, "pid", false);
BENCHMARK_CAPTURE(BM_ControlStep, computed_torque, "computed-torque", false);
BENCHMARK_CAPTURE(BM_ControlStep, ismc, "ismc", false);
BENCHMARK_CAPTURE(BM_ControlStep, super_twisting, "super-twisting", false);
BENCHMARK_CAPTURE(BM_ControlStep, adrc, "adrc", false);
BENCHMARK_CAPTURE(BM_ControlStep, pid_6dof, "pid", true);
BENCHMARK_CAPTURE(BM_ControlStep, computed_torque_6dof, "computed-torque", true);
BENCHMARK_CAPTURE(BM_ControlStep, ismc_6dof, "ismc", true);
BENCHMARK_CAPTURE(BM_ControlStep, super_twisting_6dof, "super-twisting", true);
BENCHMARK_CAPTURE(BM_ControlStep, adrc_6dof, "adrc", true);

void BM_WholeCondition1Run(benchmark::State& state, const char* type) {
  const ControllerConfig* config = condition1().find_controller(type);
  for (auto _ : state) {
    RunResult r = simulate(condition1(), *config);
    if (r.status != RunStatus::Ok) state.SkipWithError("run diverged");
    benchmark::DoNotOptimize(r.metrics.IAE);
  }
  state.counters["control_steps"] = static_cast<double>(condition1().simulation.control_steps());
}
BENCHMARK_CAPTURE(BM_WholeCondition1Run, fdo_ntsmc, "fdo-ntsmc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WholeCondition1Run, ntsmc, "ntsmc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WholeCondition1Run, bsmc, "bsmc")->Unit(benchmark::kMillisecond);

/// A condition-1 run as a study runs it: metrics only (the log keeps its first and last rows),
/// the reference precomputed once and shared; the disturbance computed by the run, or from
/// shared oscillators (a study that varies its phases, as the shipped one does), or shared
/// itself (a study that does not vary it).
enum class SharedDelta { kNone, kOscillators, kTable };
void BM_StudyRun(benchmark::State& state, const char* type, SharedDelta delta) {
  static const Scenario metrics_only = [] {
    Scenario s = condition1();
    s.simulation.log_decimation = std::numeric_limits<int>::max();
    return s;
  }();
  const ControllerConfig* config = metrics_only.find_controller(type);
  const SharedInputs all = make_shared_inputs(metrics_only);
  const SharedInputs shared{
      all.reference, delta == SharedDelta::kTable ? all.disturbance : nullptr,
      delta == SharedDelta::kOscillators ? make_shared_oscillators(metrics_only) : nullptr};
  for (auto _ : state) {
    RunResult r = simulate(metrics_only, *config, 0, shared);
    if (r.status != RunStatus::Ok) state.SkipWithError("run diverged");
    benchmark::DoNotOptimize(r.metrics.IAE);
  }
}
BENCHMARK_CAPTURE(BM_StudyRun, fdo_ntsmc_shared_reference, "fdo-ntsmc", SharedDelta::kNone)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StudyRun, fdo_ntsmc_shared_reference_and_oscillators, "fdo-ntsmc",
                  SharedDelta::kOscillators)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StudyRun, fdo_ntsmc_shared_reference_and_disturbance, "fdo-ntsmc",
                  SharedDelta::kTable)
    ->Unit(benchmark::kMillisecond);

/// A scenario as a study runs it: metrics only (the log keeps its first and last rows),
/// `horizon` seconds.
Scenario metrics_only(Scenario s, double horizon) {
  s.simulation.log_decimation = std::numeric_limits<int>::max();
  s.simulation.horizon_s = horizon;
  return s;
}

/// BlueROV2 Heavy on its helix (scenarios/bluerov2/helix.yaml: 6 DOF, full M, eight thrusters,
/// 1 kHz control), 60 s, as a study runs it.
const Scenario& bluerov2_helix() {
  static const Scenario s = metrics_only(
      load_scenario_file(std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/bluerov2/helix.yaml"), 60.0);
  return s;
}

/// Four runs of a scenario (condition 1 with its shared reference and oscillators, or the
/// BlueROV2 helix) stepped together, their plants in vector lanes (simulation_lanes.h), as a
/// study runs them; the time per run is the counter. With `alone`, the four runs step one
/// after another, each alone.
void BM_StudyRunsInLanes(benchmark::State& state, bool bluerov2, bool alone) {
  static const Scenario paper = metrics_only(condition1(), condition1().simulation.horizon_s);
  const Scenario& scenario = bluerov2 ? bluerov2_helix() : paper;
  const ControllerConfig* config = scenario.find_controller("fdo-ntsmc");
  // As a study shares them: the reference precomputed, the disturbance from oscillators.
  const SharedInputs shared{make_shared_inputs(scenario).reference, nullptr,
                            make_shared_oscillators(scenario)};
  for (auto _ : state) {
    std::vector<std::unique_ptr<SimulationLoop>> sims;
    std::vector<SimulationLoop*> runs;
    for (int l = 0; l < kRunLanes; ++l) {
      sims.push_back(std::make_unique<SimulationLoop>(scenario, *config, l, shared));
      runs.push_back(sims.back().get());
    }
    if (alone) {
      for (SimulationLoop* run : runs)
        while (run->step()) {
        }
    } else {
      run_in_lanes(runs);
    }
    for (const auto& sim : sims)
      if (sim->result().status != RunStatus::Ok) state.SkipWithError("run diverged");
  }
  state.counters["per_run"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kRunLanes,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["control_steps_per_run"] =
      static_cast<double>(scenario.simulation.control_steps());
}
BENCHMARK_CAPTURE(BM_StudyRunsInLanes, paper_condition1, false, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StudyRunsInLanes, bluerov2_helix, true, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StudyRunsInLanes, bluerov2_helix_alone, true, true)
    ->Unit(benchmark::kMillisecond);

/// Precomputing condition 1's reference and disturbance (once per scenario or study).
void BM_MakeSharedInputs(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(make_shared_inputs(condition1()));
}
BENCHMARK(BM_MakeSharedInputs)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
