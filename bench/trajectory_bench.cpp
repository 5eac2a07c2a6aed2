// Cost of one Trajectory::at(t) for each kind of geometric reference, at successive times
// 1 ms apart (what a simulation at a 1 kHz plant step asks for). The CSV case is a
// 100 000-row table (about 6 MB of CSV), so its binary search has 17 levels.
// Run: build/bench/trajectory_bench

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "uuvtrack/reference/helix_trajectory.h"
#include "uuvtrack/reference/lemniscate_trajectory.h"
#include "uuvtrack/io/pose_csv.h"
#include "uuvtrack/reference/waypoint_trajectory.h"

namespace {

using namespace uuvtrack;

void sample(benchmark::State& state, const Trajectory& r, double horizon) {
  double t = 0;
  for (auto _ : state) {
    t += 1e-3;
    if (t > horizon) t = 0;
    benchmark::DoNotOptimize(r.at(t));
  }
}

HelixParameters helix_parameters(bool tangent) {
  HelixParameters p;
  p.center = Vec3(0, 0, 5);
  p.radius = 2;
  p.period = 40;
  p.vertical_speed = 0.02;
  p.ramp = 10;
  p.attitude.tangent_heading = tangent;
  return p;
}

void BM_Helix(benchmark::State& state) {
  sample(state, HelixTrajectory(helix_parameters(true)), 100);
}
BENCHMARK(BM_Helix);

void BM_HelixFixedHeading(benchmark::State& state) {
  sample(state, HelixTrajectory(helix_parameters(false)), 100);
}
BENCHMARK(BM_HelixFixedHeading);

void BM_Lemniscate(benchmark::State& state) {
  LemniscateParameters p;
  p.center = Vec3(0, 0, 5);
  p.size = 10;
  p.period = 120;
  p.ramp = 10;
  sample(state, LemniscateTrajectory(p), 100);
}
BENCHMARK(BM_Lemniscate);

/// A lawnmower of `legs` legs, 20 s per leg and 5 s per turn.
std::unique_ptr<WaypointTrajectory> lawnmower(Interpolation kind, int legs) {
  std::vector<double> times;
  std::vector<Vec6> poses;
  double t = 0;
  for (int k = 0; k < legs; ++k) {
    const double y = 5.0 * k, x0 = (k % 2) ? 20.0 : 0.0, x1 = 20.0 - x0;
    const double psi = (k % 2) ? kPi : 0.0;
    times.push_back(t);
    poses.push_back((Vec6() << x0, y, 5, 0, 0, psi).finished());
    t += 20;
    times.push_back(t);
    poses.push_back((Vec6() << x1, y, 5, 0, 0, psi).finished());
    t += 5;
  }
  return std::make_unique<WaypointTrajectory>(times, poses, kind);
}

void BM_Waypoints(benchmark::State& state, Interpolation kind) {
  const auto r = lawnmower(kind, 10);
  sample(state, *r, r->times().back());
}
BENCHMARK_CAPTURE(BM_Waypoints, quintic, Interpolation::kQuintic);
BENCHMARK_CAPTURE(BM_Waypoints, clamped_cubic, Interpolation::kClampedCubic);
BENCHMARK_CAPTURE(BM_Waypoints, natural_cubic, Interpolation::kNaturalCubic);

/// The CSV text of a 100 000-row planner output (a slow helix sampled at 10 Hz).
const std::string& big_csv() {
  static const std::string text = [] {
    std::string s = "t,x,y,z,phi,theta,psi\n";
    char line[160];
    for (int i = 0; i < 100000; ++i) {
      const double t = 0.1 * i, a = 0.01 * t;
      const int n = std::snprintf(line, sizeof line, "%.3f,%.9g,%.9g,%.9g,0,0,%.9g\n", t,
                                  50 * std::cos(a), 50 * std::sin(a), 5 + 0.001 * t, a + kPi / 2);
      s.append(line, static_cast<size_t>(n));
    }
    return s;
  }();
  return text;
}

void BM_CsvAt(benchmark::State& state) {
  PoseTable table = parse_pose_csv(big_csv(), "bench.csv");
  const WaypointTrajectory r(std::move(table.times), std::move(table.poses),
                             Interpolation::kClampedCubic, "bench.csv");
  sample(state, r, r.times().back());
}
BENCHMARK(BM_CsvAt);

/// Parsing that CSV and solving its spline, once (the set-up cost of a run).
void BM_CsvLoad(benchmark::State& state) {
  const std::string& text = big_csv();
  for (auto _ : state) {
    PoseTable table = parse_pose_csv(text, "bench.csv");
    const WaypointTrajectory r(std::move(table.times), std::move(table.poses),
                               Interpolation::kClampedCubic, "bench.csv");
    benchmark::DoNotOptimize(r.at(1.0));
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_CsvLoad)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
