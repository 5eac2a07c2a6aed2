// The plant sections' YAML: values read right, defaults, and every bad input named.

#include "uuvtrack/io/plant_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "support/plant_test_support.h"
#include "uuvtrack/actuation/thrust_allocation.h"

namespace uuvtrack {
namespace {

using ::testing::HasSubstr;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kThrusterFile =
    std::string(UUVTRACK_SOURCE_DIR) + "/tests/data/bluerov2_heavy_thrusters.yaml";

TEST(PlantLoader, BlueRov2HeavyFileMatchesThePublishedLayout) {
  const std::vector<Thruster> loaded = load_thrusters_text(read(kThrusterFile), kThrusterFile);
  const std::vector<Thruster> written = test::bluerov2_heavy_thrusters();
  ASSERT_EQ(loaded.size(), 8u);
  const ThrustMatrix a = thrust_configuration_matrix(loaded);
  const ThrustMatrix b = thrust_configuration_matrix(written);
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-15);
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(loaded[i].name, written[i].name);
    EXPECT_EQ(loaded[i].f_min, -40.2);
    EXPECT_EQ(loaded[i].f_max, 51.5);
    EXPECT_NEAR(loaded[i].direction.norm(), 1.0, 1e-15);  // [1, -1, 0] normalised
    EXPECT_FALSE(loaded[i].time_constant);
  }
}

TEST(PlantLoader, AThrusterFileIsParsedAsAScenarioFileIs) {
  try {
    load_thrusters_text("m: 1\nm: 2\n", "v.yaml");
    ADD_FAILURE() << "a key given twice was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("v.yaml:2: key 'm' appears twice"));
  }
}

TEST(PlantLoader, ThrusterOptionalKeys) {
  const std::vector<Thruster> t = load_thrusters_text(R"(
thrusters:
  - r: [0, 0.2, 0]
    direction: [0, 0, 2]
    f_min: -30
    f_max: 30
    time_constant: 0.05
    rate_limit: 400
    weight: 2
    curve: {coefficients: [0, 8.9, 0, 176.0, 0, -404.1, 0, 389.9, 0, -140.3], command: [-0.97, 0.97]}
  - {r: [1, 0, 0], direction: [1, 0, 0], f_min: -1, f_max: 1}
)",
                                                      "v.yaml");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].name, "T1");  // default names
  EXPECT_EQ(t[1].name, "T2");
  EXPECT_EQ(t[0].direction, Vec3(0, 0, 1));
  EXPECT_EQ(*t[0].time_constant, 0.05);
  EXPECT_EQ(*t[0].rate_limit, 400);
  EXPECT_EQ(t[0].weight, 2);
  ASSERT_TRUE(t[0].curve);
  EXPECT_EQ(t[0].curve->size(), 10);
  EXPECT_NEAR(t[0].curve->force(0.5),
              8.9 * 0.5 + 176 * 0.125 - 404.1 * std::pow(0.5, 5) + 389.9 * std::pow(0.5, 7) -
                  140.3 * std::pow(0.5, 9),
              1e-12);
  EXPECT_EQ(t[1].weight, 1.0);
  EXPECT_TRUE(load_thrusters_text("m: 1\n", "v.yaml").empty());  // no thrusters: none
}

TEST(PlantLoader, MergeKeysGiveSharedDefaults) {
  // YAML's `<<: *alias`: the anchor's keys are defaults, the thruster's own keys win.
  const std::vector<Thruster> t = load_thrusters_text(R"(
t200: &t200 {f_min: -40.2, f_max: 51.5, time_constant: 0.05}
slow: &slow {time_constant: 0.2, rate_limit: 100}
thrusters:
  - {<<: *t200, r: [0, 0, 0], direction: [1, 0, 0]}
  - {<<: *t200, r: [0, 0, 0], direction: [0, 1, 0], f_max: 30}
  - {<<: [*slow, *t200], r: [0, 0, 0], direction: [0, 0, 1]}
)",
                                                      "v.yaml");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].f_min, -40.2);
  EXPECT_EQ(t[0].f_max, 51.5);
  EXPECT_EQ(*t[0].time_constant, 0.05);
  EXPECT_EQ(t[1].f_max, 30);            // its own key wins
  EXPECT_EQ(*t[2].time_constant, 0.2);  // the earlier merged map wins
  EXPECT_EQ(*t[2].rate_limit, 100);
  EXPECT_EQ(t[2].f_max, 51.5);
}

TEST(PlantLoader, CurrentSectionConstantAndGaussMarkov) {
  EXPECT_TRUE(load_environment_text("name: x\n", "s.yaml").current.is_zero());
  const EnvironmentParams c = load_environment_text(R"(
environment:
  current:
    speed: {mean: 0.3, sigma: 0.01, mu: 0.05, min: 0.1, max: 0.5}
    direction: pi/4
)",
                                                    "s.yaml");
  EXPECT_EQ(c.current.speed.mean, 0.3);
  EXPECT_EQ(c.current.speed.sigma, 0.01);
  EXPECT_EQ(c.current.speed.mu, 0.05);
  EXPECT_EQ(c.current.speed.min, 0.1);
  EXPECT_EQ(c.current.speed.max, 0.5);
  EXPECT_NEAR(c.current.beta.mean, kPi / 4, 1e-15);
  EXPECT_FALSE(c.current.beta.varies());
  EXPECT_EQ(c.current.alpha.mean, 0.0);
}

TEST(PlantLoader, WavesSectionSpectraAndSea) {
  EXPECT_FALSE(load_environment_text("name: x\n", "s.yaml").waves.has_value());
  const EnvironmentParams j = load_environment_text(R"(
environment:
  waves:
    jonswap: {Hs: 0.5, Tp: 6}
    direction: pi/4
    spreading: 2
    components: 50
    band: [0.4, 4]
)",
                                                    "s.yaml");
  ASSERT_TRUE(j.waves.has_value());
  EXPECT_EQ(j.waves->spectrum.kind, WaveSpectrumKind::Jonswap);
  EXPECT_EQ(j.waves->spectrum.Hs, 0.5);
  EXPECT_EQ(j.waves->spectrum.Tp, 6.0);
  EXPECT_EQ(j.waves->spectrum.gamma, 3.3);  // the default
  EXPECT_NEAR(j.waves->direction, kPi / 4, 1e-15);
  EXPECT_EQ(j.waves->spreading, 2.0);
  EXPECT_EQ(j.waves->components, 50);
  EXPECT_EQ(j.waves->omega_min, 0.4);
  EXPECT_EQ(j.waves->omega_max, 4.0);
  const EnvironmentParams w =
      load_environment_text("environment:\n  waves:\n    pierson_moskowitz: {wind_speed: 10}\n",
                            "s.yaml");
  EXPECT_NEAR(w.waves->spectrum.Hs, 0.209 * 100 / 9.81, 0.01);
  EXPECT_FALSE(w.waves->spreading.has_value());  // long-crested
}

TEST(PlantLoader, SensorsInWholeControlPeriods) {
  const SensorParams s = load_sensors_text(R"(
sensors:
  pose:
    sigma: {x: 0.01, y: 0.01, z: 0.01, psi: 0.005}
    bias: [0.1, 0, 0, 0, 0, 0.02]
    period: 0.1
    delay: 0.05
  velocity: {sigma: 0.002}
)",
                                           "s.yaml", 0.01);
  EXPECT_EQ(s.pose.sigma, (Vec6() << 0.01, 0.01, 0.01, 0, 0, 0.005).finished());
  EXPECT_EQ(s.pose.bias, (Vec6() << 0.1, 0, 0, 0, 0, 0.02).finished());
  EXPECT_EQ(s.pose.sample_every, 10);
  EXPECT_EQ(s.pose.delay, 5);
  EXPECT_EQ(s.velocity.sigma, Vec6::Constant(0.002));
  EXPECT_EQ(s.velocity.sample_every, 1);
  EXPECT_EQ(s.velocity.delay, 0);
  EXPECT_TRUE(load_sensors_text("a: 1\n", "s.yaml", 0.01).is_identity());
}

TEST(PlantLoader, ActuatorDelayAndLimits) {
  const ActuatorParams a = load_actuator_text(
      "actuator: {delay: 0.05, tau_max: [80, 80, 80, 10, 10, 10]}\n", "s.yaml", 0.001);
  EXPECT_EQ(a.delay, 50);
  EXPECT_EQ(*a.tau_max, (Vec6() << 80, 80, 80, 10, 10, 10).finished());
  // One per active DOF of the paper's five, in order: no roll limit.
  const ActuatorParams five = load_actuator_text("actuator: {tau_max: [1, 2, 3, 4, 5]}\n", "s.yaml",
                                                 0.001, DofSet::paper());
  EXPECT_EQ(five.tau_max->head<3>(), Vec3(1, 2, 3));
  EXPECT_TRUE(std::isinf((*five.tau_max)[kPhi]));
  EXPECT_EQ((*five.tau_max)[kTheta], 4);
  EXPECT_EQ((*five.tau_max)[kPsi], 5);
  const ActuatorParams named =
      load_actuator_text("actuator: {tau_max: {X: 7, N: 2}}\n", "s.yaml", 0.001);
  EXPECT_EQ((*named.tau_max)[kX], 7);
  EXPECT_EQ((*named.tau_max)[kPsi], 2);
  EXPECT_TRUE(std::isinf((*named.tau_max)[kY]));
  EXPECT_FALSE(load_actuator_text("actuator: {delay: 0}\n", "s.yaml", 0.001).tau_max);
}

std::string thruster_with(const std::string& extra) {
  return "thrusters:\n  - {r: [0, 0, 0], direction: [1, 0, 0], f_min: -1, f_max: 1" + extra + "}\n";
}

struct Bad {
  const char* name;
  std::string text;
  const char* where;     // "file:line" the message must start with
  const char* key;       // the dotted key it must name
  const char* expected;  // part of what it says was expected
};

std::string message_of(const std::string& text) {
  try {
    load_thrusters_text(text, "f.yaml");
    load_environment_text(text, "f.yaml");
    load_sensors_text(text, "f.yaml", 0.01);
    load_actuator_text(text, "f.yaml", 0.01);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

class PlantLoaderBadInput : public ::testing::TestWithParam<Bad> {};

TEST_P(PlantLoaderBadInput, NamesTheKey) {
  const Bad& b = GetParam();
  const std::string m = message_of(b.text);
  EXPECT_THAT(m, ::testing::StartsWith(b.where)) << m;
  EXPECT_THAT(m, HasSubstr(std::string("'") + b.key + "'")) << m;
  EXPECT_THAT(m, HasSubstr(b.expected)) << m;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PlantLoaderBadInput,
    ::testing::Values(
        Bad{"unknown_thruster_key", "thrusters:\n  - {r: [0, 0, 0], dir: [1, 0, 0]}\n", "f.yaml:2",
            "thrusters[0].dir", "expected one of: name, r, direction"},
        Bad{"zero_direction",
            "thrusters:\n  - {r: [0, 0, 0], direction: [0, 0, 0], f_min: -1, f_max: 1}\n",
            "f.yaml:2", "thrusters[0].direction", "a non-zero direction"},
        Bad{"short_position",
            "thrusters:\n  - {r: [0, 0], direction: [1, 0, 0], f_min: -1, f_max: 1}\n", "f.yaml:2",
            "thrusters[0].r", "a list of 3 numbers"},
        Bad{"limits_reversed",
            "thrusters:\n  - {r: [0, 0, 0], direction: [1, 0, 0], f_min: 5, f_max: 1}\n",
            "f.yaml:2", "thrusters[0].f_max", "above f_min = 5"},
        Bad{"missing_f_max", "thrusters:\n  - {r: [0, 0, 0], direction: [1, 0, 0], f_min: 5}\n",
            "f.yaml:2", "thrusters[0].f_max", "is missing"},
        Bad{"negative_time_constant", thruster_with(", time_constant: -0.1"), "f.yaml:2",
            "thrusters[0].time_constant", "a positive time constant in s"},
        Bad{"duplicate_name",
            "thrusters:\n  - {name: a, r: [0, 0, 0], direction: [1, 0, 0], f_min: -1, f_max: 1}\n"
            "  - {name: a, r: [0, 0, 0], direction: [0, 1, 0], f_min: -1, f_max: 1}\n",
            "f.yaml:3", "thrusters[1].name", "a name no other thruster has"},
        Bad{"empty_list", "thrusters: []\n", "f.yaml:1", "thrusters", "a list of 1 to 16"},
        Bad{"decreasing_curve",
            "thrusters:\n  - {r: [0, 0, 0], direction: [1, 0, 0], f_min: -1, f_max: 1,\n"
            "     curve: {coefficients: [0, -1]}}\n",
            "f.yaml:3", "thrusters[0].curve", "increases strictly"},
        Bad{"merged_unknown_key",
            "t: &t {f_min: -1, f_max: 1, lag: 2}\nthrusters:\n"
            "  - {<<: *t, r: [0, 0, 0], direction: [1, 0, 0]}\n",
            "f.yaml:1", "thrusters[0].<<.lag", "expected one of: name, r"},
        Bad{"merged_bad_value",
            "t: &t {f_min: -1, f_max: 1, rate_limit: -2}\nthrusters:\n"
            "  - {<<: *t, r: [0, 0, 0], direction: [1, 0, 0]}\n",
            "f.yaml:1", "thrusters[0].rate_limit", "a positive rate limit"},
        Bad{"merged_scalar", "thrusters:\n  - {<<: 3, r: [0, 0, 0], direction: [1, 0, 0]}\n",
            "f.yaml:2", "thrusters[0].<<", "a map to merge"},
        Bad{"merged_still_missing",
            "t: &t {f_min: -1}\nthrusters:\n  - {<<: *t, r: [0, 0, 0], direction: [1, 0, 0]}\n",
            "f.yaml:3", "thrusters[0].f_max", "is missing"},
        Bad{"current_unknown_key", "environment:\n  current:\n    speed: 1\n    heading: 0\n",
            "f.yaml:4", "environment.current.heading", "expected one of: speed, direction"},
        Bad{"current_negative_speed", "environment:\n  current:\n    speed: -0.2\n", "f.yaml:3",
            "environment.current.speed", "a value >= 0"},
        Bad{"current_mean_outside_bounds",
            "environment:\n  current:\n    speed: {mean: 0.6, min: 0.1, max: 0.5}\n", "f.yaml:3",
            "environment.current.speed.mean", "a mean <= max = 0.5"},
        Bad{"current_missing_speed", "environment:\n  current:\n    direction: 1\n", "f.yaml:3",
            "environment.current.speed", "is missing"},
        Bad{"waves_no_spectrum", "environment:\n  waves:\n    direction: 1\n", "f.yaml:3",
            "environment.waves", "exactly one spectrum: one of jonswap"},
        Bad{"waves_two_spectra",
            "environment:\n  waves:\n    jonswap: {Hs: 1, Tp: 6}\n    ittc: {Hs: 1, T1: 5}\n",
            "f.yaml:3", "environment.waves", "exactly one spectrum"},
        Bad{"waves_negative_hs", "environment:\n  waves:\n    jonswap: {Hs: -1, Tp: 6}\n",
            "f.yaml:3", "environment.waves.jonswap.Hs", "the significant wave height Hs, m (> 0)"},
        Bad{"waves_missing_tp", "environment:\n  waves:\n    pierson_moskowitz: {Hs: 1}\n",
            "f.yaml:3", "environment.waves.pierson_moskowitz.Tp", "is missing"},
        Bad{"waves_small_gamma",
            "environment:\n  waves:\n    jonswap: {Hs: 1, Tp: 6, gamma: 0.5}\n", "f.yaml:3",
            "environment.waves.jonswap.gamma", "1 to 20"},
        Bad{"waves_wind_and_height",
            "environment:\n  waves:\n    pierson_moskowitz: {Hs: 1, wind_speed: 10}\n",
            "f.yaml:3", "environment.waves.pierson_moskowitz", "either {Hs, Tp} or {wind_speed}"},
        Bad{"waves_fractional_components",
            "environment:\n  waves:\n    ittc: {Hs: 1, T1: 5}\n    components: 2.5\n",
            "f.yaml:4", "environment.waves.components", "a whole number of wave components"},
        Bad{"waves_narrow_spreading",
            "environment:\n  waves:\n    ittc: {Hs: 1, T1: 5}\n    spreading: 0.1\n",
            "f.yaml:4", "environment.waves.spreading", "the exponent s of cos^(2s)"},
        Bad{"waves_reversed_band",
            "environment:\n  waves:\n    ittc: {Hs: 1, T1: 5}\n    band: [2, 1]\n",
            "f.yaml:4", "environment.waves.band[1]", "omega_max > omega_min"},
        Bad{"waves_unknown_key",
            "environment:\n  waves:\n    ittc: {Hs: 1, T1: 5}\n    height: 2\n",
            "f.yaml:4", "environment.waves.height", "expected one of: jonswap"},
        Bad{"current_negative_sigma",
            "environment:\n  current:\n    speed: {mean: 0.2, sigma: -1}\n", "f.yaml:3",
            "environment.current.speed.sigma", "a noise intensity >= 0"},
        Bad{"sensor_period_not_whole", "sensors:\n  pose: {period: 0.015}\n", "f.yaml:2",
            "sensors.pose.period", "a whole multiple of the control period 0.01 s"},
        Bad{"sensor_period_zero", "sensors:\n  pose: {period: 0}\n", "f.yaml:2",
            "sensors.pose.period", "at least one period"},
        Bad{"sensor_negative_sigma", "sensors:\n  velocity:\n    sigma: [0, 0, -1, 0, 0, 0]\n",
            "f.yaml:3", "sensors.velocity.sigma[2]", "a standard deviation >= 0"},
        Bad{"sensor_pose_name_in_velocity", "sensors:\n  velocity:\n    sigma: {x: 1}\n",
            "f.yaml:3", "sensors.velocity.sigma.x", "expected one of: u, v, w, p, q, r"},
        Bad{"sensor_five_sigmas", "sensors:\n  pose:\n    sigma: [1, 1, 1, 1, 1]\n", "f.yaml:3",
            "sensors.pose.sigma", "a list of 6 (x, y, z, phi, theta, psi)"},
        Bad{"sensor_unknown_channel", "sensors:\n  depth: {sigma: 1}\n", "f.yaml:2",
            "sensors.depth", "expected one of: pose, velocity"},
        Bad{"actuator_delay_not_whole", "actuator: {delay: 0.055}\n", "f.yaml:1", "actuator.delay",
            "a whole multiple (0 or more) of the control period"},
        Bad{"actuator_negative_limit", "actuator: {tau_max: [1, 1, 1, 1, 1, -1]}\n", "f.yaml:1",
            "actuator.tau_max[5]", "expected positive limits (N, N m)"},
        Bad{"actuator_unknown_key", "actuator: {lag: 1}\n", "f.yaml:1", "actuator.lag",
            "expected one of: delay, tau_max"}),
    [](const ::testing::TestParamInfo<Bad>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace uuvtrack
