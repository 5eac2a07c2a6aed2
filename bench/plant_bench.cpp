// Benchmarks of the real-plant blocks, one step each: thrust allocation for the BlueROV2
// Heavy's eight thrusters without and with saturation (and the plain clamp), the thrusters'
// dynamics, the sensors (both channels, noisy and delayed), and a Gauss-Markov current.
// Run: build/bench/plant_bench

#include <benchmark/benchmark.h>

#include "uuvtrack/environment/ocean_current.h"
#include "uuvtrack/io/plant_loader.h"
#include "uuvtrack/sensing/sensors.h"
#include "uuvtrack/actuation/thrust_allocation.h"
#include "uuvtrack/actuation/thruster_dynamics.h"

namespace {

using namespace uuvtrack;

// The layout of tests/data/bluerov2_heavy_thrusters.yaml (von Benzon et al. 2022, Table A1),
// with a lag and a rate limit for the dynamics benchmark.
const std::vector<Thruster>& bluerov2_heavy() {
  static const std::vector<Thruster> t = load_thrusters_text(R"(
thrusters:
  - {r: [ 0.156,  0.111, 0.085], direction: [ 1, -1, 0], f_min: -40.2, f_max: 51.5, time_constant: 0.05, rate_limit: 500}
  - {r: [ 0.156, -0.111, 0.085], direction: [ 1,  1, 0], f_min: -40.2, f_max: 51.5, time_constant: 0.05, rate_limit: 500}
  - {r: [-0.156,  0.111, 0.085], direction: [-1, -1, 0], f_min: -40.2, f_max: 51.5, time_constant: 0.05, rate_limit: 500}
  - {r: [-0.156, -0.111, 0.085], direction: [-1,  1, 0], f_min: -40.2, f_max: 51.5, time_constant: 0.05, rate_limit: 500}
  - {r: [ 0.120,  0.218, 0.0], direction: [0, 0, -1], f_min: -40.2, f_max: 51.5, time_constant: 0.05, rate_limit: 500}
  - {r: [ 0.120, -0.218, 0.0], direction: [0, 0, -1], f_min: -40.2, f_max: 51.5, time_constant: 0.05, rate_limit: 500}
  - {r: [-0.120,  0.218, 0.0], direction: [0, 0, -1], f_min: -40.2, f_max: 51.5, time_constant: 0.05, rate_limit: 500}
  - {r: [-0.120, -0.218, 0.0], direction: [0, 0, -1], f_min: -40.2, f_max: 51.5, time_constant: 0.05, rate_limit: 500}
)",
                                                             "bench");
  return t;
}

/// tau cycles through 16 commands of the given size around a base wrench.
void allocate(benchmark::State& state, double scale, bool clamp) {
  const ThrustAllocator a(bluerov2_heavy());
  std::array<Vec6, 16> taus;
  for (size_t k = 0; k < taus.size(); ++k) {
    const double s = scale * (1.0 + 0.05 * static_cast<double>(k));
    taus[k] = (Vec6() << s, -0.3 * s, 0.5 * s, 0.01 * s, 0.02 * s, 0.05 * s).finished();
  }
  size_t k = 0;
  long passes = 0, saturated = 0, calls = 0;
  for (auto _ : state) {
    const AllocationResult r = clamp ? a.allocate_clamped(taus[k]) : a.allocate(taus[k]);
    k = (k + 1) % taus.size();
    passes += r.passes;
    saturated += r.saturated > 0;
    ++calls;
    benchmark::DoNotOptimize(r.f.data());
  }
  state.counters["passes"] = static_cast<double>(passes) / static_cast<double>(calls);
  state.counters["saturated"] = static_cast<double>(saturated) / static_cast<double>(calls);
}

void BM_AllocateUnsaturated(benchmark::State& state) { allocate(state, 20.0, false); }
BENCHMARK(BM_AllocateUnsaturated);
void BM_AllocateSaturated(benchmark::State& state) { allocate(state, 150.0, false); }
BENCHMARK(BM_AllocateSaturated);
void BM_AllocateSaturatedPlainClamp(benchmark::State& state) { allocate(state, 150.0, true); }
BENCHMARK(BM_AllocateSaturatedPlainClamp);

void BM_AllocatorConstruction(benchmark::State& state) {
  for (auto _ : state) {
    const ThrustAllocator a(bluerov2_heavy());
    benchmark::DoNotOptimize(a.pseudo_inverse().data());
  }
}
BENCHMARK(BM_AllocatorConstruction);

void BM_ThrusterDynamicsStep(benchmark::State& state) {
  ThrusterDynamics d(bluerov2_heavy());
  ThrustVector cmd(8);
  cmd << 30, -20, 10, 45, -35, 5, 25, -15;
  for (auto _ : state) {
    cmd = -cmd;  // keep the lag and the rate limit busy
    benchmark::DoNotOptimize(d.step(cmd, 1e-3).data());
  }
}
BENCHMARK(BM_ThrusterDynamicsStep);

void BM_SensorsStep(benchmark::State& state) {
  SensorParams p;
  p.pose.sigma << 0.01, 0.01, 0.01, 0.005, 0.005, 0.005;
  p.pose.sample_every = 10;
  p.pose.delay = 50;
  p.velocity.sigma = Vec6::Constant(0.01);
  p.velocity.delay = 50;
  Sensors s(p, 1, 0);
  Vec6 eta = (Vec6() << 1, 2, 3, 0.1, 0.2, 0.3).finished();
  const Vec6 nu = (Vec6() << 0.5, 0.1, 0.0, 0.01, 0.02, 0.03).finished();
  for (auto _ : state) {
    eta[kX] += 1e-3;
    const Vec6 y = s.measure_pose(eta), v = s.measure_velocity(nu);
    benchmark::DoNotOptimize(y.data());
    benchmark::DoNotOptimize(v.data());
  }
}
BENCHMARK(BM_SensorsStep);

void BM_CurrentStep(benchmark::State& state) {
  OceanCurrentParams p;
  p.speed = {0.3, 0.02, 0.1, 0.0, 1.0};
  p.beta = {0.5, 0.05, 0.1, -10, 10};
  p.alpha = {0.0, 0.01, 0.1, -0.2, 0.2};
  OceanCurrent c(p, 1, 0);
  const Vec6 eta = (Vec6() << 1, 2, 3, 0.1, 0.2, 0.3).finished();
  const Vec6 nu = (Vec6() << 0.5, 0.1, 0.0, 0.01, 0.02, 0.03).finished();
  for (auto _ : state) {
    c.step(1e-3);
    benchmark::DoNotOptimize(c.relative_velocity(nu, eta).data());
  }
}
BENCHMARK(BM_CurrentStep);

}  // namespace

BENCHMARK_MAIN();
