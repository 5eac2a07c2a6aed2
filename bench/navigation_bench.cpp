// The estimator's speed cost per control period: the navigation sensors of
// scenarios/bluerov2/helix-nav.yaml (tests/support/navigation_sensor_set.h: IMU at the 100 Hz
// control rate, DVL 5 Hz, depth and compass 10 Hz, USBL 1 Hz 0.5 s late, so one replay of 50
// IMU steps a second) and the ESKF, on a vehicle turning at constant rates. One iteration is one control period; the average includes the
// replays. BM_EstimatorControlPeriod<AidingBiasEskf> is the same with the DVL, depth and compass
// biases as states (20 error states).

#include <benchmark/benchmark.h>

#include <type_traits>
#include <vector>

#include "uuvtrack/sensing/eskf.h"
#include "uuvtrack/sensing/navigation_sensors.h"
#include "support/navigation_sensor_set.h"

namespace {

using namespace uuvtrack;

template <class Filter>
void BM_EstimatorControlPeriod(benchmark::State& state) {
  const NavigationSensorParams sp = helix_nav_sensor_set();
  NavigationSensors sensors(sp, 1, 0);
  const AidingBiasChoice aiding{std::is_same_v<Filter, AidingBiasEskf>,
                                std::is_same_v<Filter, AidingBiasEskf>,
                                std::is_same_v<Filter, AidingBiasEskf>};
  Filter filter(eskf_params_matching(sp, aiding), NominalState{});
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
BENCHMARK_TEMPLATE(BM_EstimatorControlPeriod, Eskf)->Iterations(200000);
BENCHMARK_TEMPLATE(BM_EstimatorControlPeriod, AidingBiasEskf)->Iterations(200000);

}  // namespace

BENCHMARK_MAIN();
