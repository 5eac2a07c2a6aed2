// The scenario's navigation sensors and estimator: what loads, and the clear error for each
// mistake (the file, the key, the value and what was expected).

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "uuvtrack/core/input_error.h"
#include "uuvtrack/io/scenario_loader.h"

namespace uuvtrack {
namespace {

const std::string kSource = UUVTRACK_SOURCE_DIR;

std::string shipped() {
  std::ifstream in(kSource + "/scenarios/bluerov2/helix-nav.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The shipped text with `from` replaced by `to` (which must occur).
std::string shipped_edited(const std::string& from, const std::string& to) {
  std::string text = shipped();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

Scenario load(const std::string& text) {
  return load_scenario_text(text, "nav.yaml", kSource + "/scenarios/bluerov2");
}

std::string navigation_error_of(const std::string& text) {
  try {
    load(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(NavigationLoader, TheShippedScenarioLoadsItsSensorsAndFilter) {
  const Scenario s = load(shipped());
  ASSERT_TRUE(s.estimator);
  EXPECT_EQ(s.navigation.imu.rate_hz, 100);
  EXPECT_EQ(s.navigation.imu.accel_bias.constant, Vec3(0.05, -0.04, 0.03));
  EXPECT_TRUE(s.navigation.dvl.enabled);
  EXPECT_EQ(s.navigation.usbl.delay_s, 0.5);
  EXPECT_EQ(s.navigation.usbl.outlier_probability, 0.03);
  EXPECT_EQ(s.estimator->eskf.gate_probability, 0.999);
  EXPECT_EQ(s.estimator->eskf.accel_noise, 0.02);  // matching the IMU
  EXPECT_EQ(s.estimator->initial_error[0], 0.5);
}

TEST(NavigationLoader, EstimatorNoneIsTheDefault) {
  std::string text = shipped();
  text = text.substr(0, text.find("\nsensors:")) + "\n" + text.substr(text.find("\nseed:"));
  EXPECT_FALSE(load(text).estimator);
  EXPECT_FALSE(load(text + "estimator: none\n").estimator);
}

TEST(NavigationLoader, AidingBiasesAreStatesOnlyWhenChosen) {
  // Not chosen (the shipped file): no aiding bias is a state. Chosen: those listed, with the
  // sensor's walk and bare noise, and their initial sigma from initial_sigma.
  const EskfParams shipped_params = load(shipped()).estimator->eskf;
  EXPECT_FALSE(shipped_params.estimates_aiding_biases());
  const Scenario s = load(shipped_edited(
      "    gate_probability: 0.999",
      "    gate_probability: 0.999\n    aiding_biases: [dvl, compass]"));
  const EskfParams& p = s.estimator->eskf;
  EXPECT_TRUE(p.estimate_dvl_bias);
  EXPECT_FALSE(p.estimate_depth_bias);
  EXPECT_TRUE(p.estimate_compass_bias);
  const Scenario sigma = load(shipped_edited(
      "gyro_bias: 0.005}", "gyro_bias: 0.005, depth_bias: 0.2}\n    aiding_biases: [depth]"));
  EXPECT_EQ(sigma.estimator->eskf.initial_depth_bias_sigma, 0.2);
  EXPECT_TRUE(sigma.estimator->eskf.estimate_depth_bias);
}

TEST(NavigationLoader, MistakesGetClearErrors) {
  const auto expect_error = [](const std::string& text, const std::string& key,
                               const std::string& expected) {
    const std::string e = navigation_error_of(text);
    EXPECT_NE(e.find("nav.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find(key), std::string::npos) << e;
    EXPECT_NE(e.find(expected), std::string::npos) << e;
  };
  expect_error(shipped_edited("rate: 1                    # Hz", "rate: 200"), "sensors.usbl.rate",
               "at most the control rate 100 Hz");
  expect_error(shipped_edited("outlier_probability: 0.03", "outlier_probability: 3"),
               "sensors.usbl.outlier_probability", "within 0..1");
  expect_error(shipped_edited("  eskf:\n", "  kalman:\n"), "estimator", "none, or a map {eskf");
  expect_error(shipped_edited("gyro_noise: 0.002", "gyro_nosie: 0.002"), "gyro_nosie", "");
  expect_error(shipped_edited("estimator:\n", "estimator_off:\n"), "estimator_off", "");
  expect_error(shipped_edited("delay: 0.5 ", "delay: 500 "), "sensors.usbl.delay", "at most the horizon");
  expect_error(shipped_edited("  depth: {rate: 10, noise: 0.02}", "  depth: {rate: 10, noise: -1}"),
               "sensors.depth.noise", ">= 0");
  expect_error(shipped_edited("gate_probability: 0.999", "gate_probability: 0"),
               "estimator.eskf.gate_probability", "(0, 1]");
  expect_error(shipped_edited("transceiver: [0, 0, 0]", "transceiver: [0, 0]"), "sensors.usbl.transceiver",
               "a list of 3 numbers");
  const std::string gate = "    gate_probability: 0.999";
  expect_error(shipped_edited(gate, gate + "\n    aiding_biases: [dvl, usbl]"),
               "estimator.eskf.aiding_biases[1]", "dvl, depth or compass");
  expect_error(shipped_edited(gate, gate + "\n    aiding_biases: [depth, depth]"),
               "estimator.eskf.aiding_biases[1]", "depth is listed twice");
  expect_error(shipped_edited(gate, gate + "\n    aiding_biases: dvl"), "estimator.eskf.aiding_biases",
               "a list of the aiding sensors");
  std::string no_compass = shipped_edited("  compass: {rate: 10, noise: 0.01}", "");
  no_compass.replace(no_compass.find(gate), gate.size(), gate + "\n    aiding_biases: [compass]");
  expect_error(no_compass, "estimator.eskf.aiding_biases[0]", "sensors.compass is absent");
  expect_error(shipped_edited(gate, gate + "\n    aiding_biases: [{dvl: 1}]"),
               "estimator.eskf.aiding_biases[0]", "dvl, depth or compass");
  // An ESKF without an IMU; the pose channel beside the estimate; sensors without a filter.
  std::string no_imu = shipped();
  const size_t imu = no_imu.find("  imu:"), dvl = no_imu.find("  dvl:");
  no_imu.erase(imu, dvl - imu);
  expect_error(no_imu, "sensors.imu", "the ESKF propagates with it");
  expect_error(shipped_edited("  dvl:", "  pose: {sigma: 0.01}\n  dvl:"), "sensors.pose",
               "the controller sees the estimate");
  expect_error(shipped_edited("estimator:\n  eskf:", "estimator: none\nx_eskf:"), "x_eskf", "");
  std::string no_filter = shipped();
  no_filter = no_filter.substr(0, no_filter.find("estimator:")) +
              no_filter.substr(no_filter.find("\nseed:") + 1);
  expect_error(no_filter, "sensors", "add estimator: {eskf: {}}");
}

}  // namespace
}  // namespace uuvtrack
