// Benchmarks of the hot paths: the plant right-hand side, one control step of each
// controller, and one whole 60 s condition-1 run of each controller (RK4, logging included).
// Run: build/bench/uuvtrack_bench

#include <benchmark/benchmark.h>

#include "uuvtrack/builtin.h"
#include "uuvtrack/scenario_loader.h"
#include "uuvtrack/simulation.h"

namespace {

using namespace uuvtrack;

const Scenario& condition1() {
  static const Scenario s = builtin_paper_scenario(1);
  return s;
}

Vec5 sample_eta() { return (Vec5() << 15.3, 7.4, 2.9, -0.1, 0.4).finished(); }
Vec5 sample_nu() { return (Vec5() << 0.45, 0.02, -0.03, -0.01, 0.13).finished(); }

void BM_PlantRightHandSide(benchmark::State& state) {
  const VehicleModel model(condition1().vehicle);
  const Vec5 eta = sample_eta(), tau = Vec5::Constant(20.0), delta = Vec5::Constant(0.1);
  Vec5 nu = sample_nu();
  for (auto _ : state) {
    benchmark::DoNotOptimize(nu);
    const Vec5 eta_dot = J_times(eta, nu);
    const Vec5 nu_dot = model.nu_dot(eta, nu, tau, delta);
    benchmark::DoNotOptimize(eta_dot);
    benchmark::DoNotOptimize(nu_dot);
  }
}
BENCHMARK(BM_PlantRightHandSide);

/// delta(t) and tau_d(t) of a scenario at successive times 1 ms apart.
void time_signals(benchmark::State& state, const Scenario& s) {
  double t = 0;
  for (auto _ : state) {
    t += 1e-3;
    benchmark::DoNotOptimize(s.disturbance(t));
    benchmark::DoNotOptimize(s.tau_d(t));
  }
}

void BM_DisturbanceAndReferenceInput(benchmark::State& state) { time_signals(state, condition1()); }
BENCHMARK(BM_DisturbanceAndReferenceInput);

/// The same condition-1 signals written as muParser expressions, for the cost of expressions.
void BM_DisturbanceAndReferenceInputAsExpressions(benchmark::State& state) {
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
  const Scenario s =
      load_scenario_text(text, "expressions", "scenarios/paper", builtin_file_reader());
  if (!s.tau_d[1].uses_expressions()) state.SkipWithError("expressions not used");
  time_signals(state, s);
}
BENCHMARK(BM_DisturbanceAndReferenceInputAsExpressions);

void BM_ControlStep(benchmark::State& state, const char* type) {
  const VehicleModel model(condition1().vehicle);
  const ControllerConfig* config = condition1().find_controller(type);
  auto controller = make_controller(*config);
  const Vec5 eta = sample_eta(), nu = sample_nu();
  const Vec5 eta_d = eta + Vec5::Constant(0.01), nu_d = nu + Vec5::Constant(0.002);
  const Vec5 tau_d = Vec5::Constant(10.0);
  for (auto _ : state) {
    const TrackingError e = tracking_error(model, eta, nu, eta_d, nu_d, tau_d);
    const Vec5 tau = controller->compute(e);
    controller->applied(e, tau, 1e-3);
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK_CAPTURE(BM_ControlStep, fdo_ntsmc, "fdo-ntsmc");
BENCHMARK_CAPTURE(BM_ControlStep, ntsmc, "ntsmc");
BENCHMARK_CAPTURE(BM_ControlStep, bsmc, "bsmc");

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

}  // namespace

BENCHMARK_MAIN();
