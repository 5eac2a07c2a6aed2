// The estimator's speed cost per control period: the navigation sensors and the ESKF of
// scenarios/bluerov2/helix-nav.yaml (IMU at the 100 Hz control rate, DVL 5 Hz, depth and
// compass 10 Hz, USBL 1 Hz 0.5 s late, so one replay of 50 IMU steps a second), on a vehicle
// turning at constant rates. One iteration is one control period; the average includes the
// replays.

#include <benchmark/benchmark.h>

#include <vector>

#include "uuvtrack/sensing/eskf.h"
#include "uuvtrack/sensing/navigation_sensors.h"

namespace {

using namespace uuvtrack;

NavigationSensorParams helix_nav_sensors() {
  NavigationSensorParams s;
  s.imu.rate_hz = 100;
  s.imu.accel_noise = 0.02;
  s.imu.gyro_noise = 0.002;
  s.imu.accel_bias.random_walk = 2e-4;
  s.imu.gyro_bias.random_walk = 2e-5;
  s.dvl.enabled = true;
  s.dvl.rate_hz = 5;
  s.dvl.noise = 0.01;
  s.depth.enabled = true;
  s.depth.rate_hz = 10;
  s.depth.noise = 0.02;
  s.compass.enabled = true;
  s.compass.rate_hz = 10;
  s.compass.noise = 0.01;
  s.usbl.enabled = true;
  s.usbl.rate_hz = 1;
  s.usbl.delay_s = 0.5;
  s.usbl.noise = 0.1;
  s.usbl.noise_per_metre = 0.01;
  return s;
}

void BM_EstimatorControlPeriod(benchmark::State& state) {
  const NavigationSensorParams sp = helix_nav_sensors();
  NavigationSensors sensors(sp, 1, 0);
  Eskf filter(eskf_params_matching(sp), NominalState{});
  std::vector<AidingMeasurement> arrived;
  arrived.reserve(16);
  NavigationTruth truth;
  truth.nu << 0.2, 0, 0.02, 0, 0, 0.1;
  long k = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(k++) * 0.01;
    truth.eta[kPsi] = 0.1 * t;
    if (std::optional<ImuSample> imu = sensors.sample_imu(t, truth)) filter.propagate_to(*imu);
    sensors.sample_aiding(t, truth, arrived);
    for (const AidingMeasurement& m : arrived) filter.correct(m);
    benchmark::DoNotOptimize(filter.eta());
    benchmark::DoNotOptimize(filter.nu());
  }
}
BENCHMARK(BM_EstimatorControlPeriod)->Iterations(200000);

}  // namespace

BENCHMARK_MAIN();
