#include "io/navigation_yaml.h"

#include <fmt/format.h>

#include <string>

namespace uuvtrack::navigation_yaml {

using namespace yaml_reading;

namespace {

const char* const kNavigationKeys[] = {"imu", "dvl", "depth", "compass", "usbl"};

Vec3 vec3(const Where& w, const YAML::Node& node, const Check& ok, const std::string& what) {
  if (!node.IsSequence() || node.size() != 3) fail(w, node, "a list of 3 numbers (" + what + ")");
  Vec3 v;
  for (size_t i = 0; i < 3; ++i)
    v[static_cast<int>(i)] = checked_number(w.index(i), node[i], ok, what);
  return v;
}

double non_negative(const Where& w, const YAML::Node& node, const std::string& unit) {
  return checked_number(w, node, kNonNegative, "a number >= 0 in " + unit);
}

bool flag(const Where& w, const YAML::Node& node) {
  if (node.IsScalar() && (node.Scalar() == "true" || node.Scalar() == "false"))
    return node.Scalar() == "true";
  fail(w, node, "true or false");
}

/// `bias: {constant, random_walk}`; a scalar sensor's constant is one number.
BiasParams bias(const Where& w, const YAML::Node& node, const std::string& unit, bool vector) {
  BiasParams b;
  if (!node || node.IsNull()) return b;
  check_keys(w, node, {"constant", "random_walk"});
  if (const YAML::Node c = node["constant"]) {
    if (vector)
      b.constant = vec3(w.child("constant"), c, kAny, "the constant bias, " + unit);
    else
      b.constant.x() = checked_number(w.child("constant"), c, kAny, "a number in " + unit);
  }
  if (const YAML::Node r = node["random_walk"])
    b.random_walk = non_negative(w.child("random_walk"), r, unit + "/sqrt(s)");
  return b;
}

struct Timing {
  double control_period_s, horizon_s;
  double rate(const Where& w, const YAML::Node& node) const {
    const double max_rate = 1.0 / control_period_s;
    return checked_number(
        w, node, [&](double v) { return v > 0 && v <= max_rate * (1 + 1e-9); },
        fmt::format("a rate in Hz > 0 and at most the control rate {:.6g} Hz (a sensor is "
                    "sampled at control instants)",
                    max_rate));
  }
  double delay(const Where& w, const YAML::Node& node) const {
    return checked_number(
        w, node, [&](double v) { return v >= 0 && v <= horizon_s; },
        fmt::format("a delay in s >= 0 and at most the horizon {} s", horizon_s));
  }
};

/// `aiding_biases: [dvl, depth, compass]` (any of them, each once, of a sensor present): the
/// biases the filter estimates as states.
AidingBiasChoice aiding_biases(const Where& w, const YAML::Node& node,
                               const NavigationSensorParams& sensors) {
  AidingBiasChoice choice;
  if (!node || node.IsNull()) return choice;
  if (!node.IsSequence())
    fail(w, node, "a list of the aiding sensors whose bias the filter estimates: dvl, depth, "
                  "compass");
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string name = item.IsScalar() ? item.Scalar() : std::string();
    bool* chosen = nullptr;
    bool present = false;
    if (name == "dvl") {
      chosen = &choice.dvl;
      present = sensors.dvl.enabled;
    } else if (name == "depth") {
      chosen = &choice.depth;
      present = sensors.depth.enabled;
    } else if (name == "compass") {
      chosen = &choice.compass;
      present = sensors.compass.enabled;
    }
    if (!chosen) fail(w.index(i), item, "dvl, depth or compass");
    if (*chosen) fail(w.index(i), item, "each sensor once (" + name + " is listed twice)");
    if (!present)
      fail(w.index(i), item,
           "a sensor of the scenario (sensors." + name + " is absent: its bias cannot be "
           "estimated)");
    *chosen = true;
  }
  return choice;
}

}  // namespace

NavigationSensorParams sensors(const Where& w, const YAML::Node& node, double control_period_s,
                               double horizon_s) {
  NavigationSensorParams p;
  if (!node || !node.IsMap()) return p;
  const Timing timing{control_period_s, horizon_s};
  if (const YAML::Node n = node["imu"]) {
    const Where wi = w.child("imu");
    check_keys(wi, n, {"rate", "accel_noise", "gyro_noise", "accel_bias", "gyro_bias",
                       "lever_arm", "gravity"});
    if (n["rate"]) p.imu.rate_hz = timing.rate(wi.child("rate"), n["rate"]);
    if (n["accel_noise"])
      p.imu.accel_noise = non_negative(wi.child("accel_noise"), n["accel_noise"], "m/s^2");
    if (n["gyro_noise"])
      p.imu.gyro_noise = non_negative(wi.child("gyro_noise"), n["gyro_noise"], "rad/s");
    p.imu.accel_bias = bias(wi.child("accel_bias"), n["accel_bias"], "m/s^2", true);
    p.imu.gyro_bias = bias(wi.child("gyro_bias"), n["gyro_bias"], "rad/s", true);
    if (n["lever_arm"])
      p.imu.lever_arm = vec3(wi.child("lever_arm"), n["lever_arm"], kAny, "body frame, m");
    if (n["gravity"])
      p.imu.gravity = checked_number(wi.child("gravity"), n["gravity"], kPositive,
                                     "a gravity > 0 in m/s^2");
  }
  if (const YAML::Node n = node["dvl"]) {
    const Where wd = w.child("dvl");
    p.dvl.enabled = true;
    check_keys(wd, n, {"rate", "delay", "noise", "bias", "water_relative", "dropout_rate",
                       "dropout_duration", "max_altitude", "seabed_depth"});
    if (n["rate"]) p.dvl.rate_hz = timing.rate(wd.child("rate"), n["rate"]);
    if (n["delay"]) p.dvl.delay_s = timing.delay(wd.child("delay"), n["delay"]);
    if (n["noise"]) p.dvl.noise = non_negative(wd.child("noise"), n["noise"], "m/s");
    p.dvl.bias = bias(wd.child("bias"), n["bias"], "m/s", true);
    if (n["water_relative"])
      p.dvl.water_relative = flag(wd.child("water_relative"), n["water_relative"]);
    if (n["dropout_rate"])
      p.dvl.dropout_rate = non_negative(wd.child("dropout_rate"), n["dropout_rate"], "1/s");
    if (n["dropout_duration"])
      p.dvl.dropout_duration_s =
          non_negative(wd.child("dropout_duration"), n["dropout_duration"], "s");
    if (n["max_altitude"])
      p.dvl.max_altitude = non_negative(wd.child("max_altitude"), n["max_altitude"], "m");
    if (n["seabed_depth"])
      p.dvl.seabed_depth =
          checked_number(wd.child("seabed_depth"), n["seabed_depth"], kAny, "a depth in m");
    if (n["max_altitude"] && !n["seabed_depth"])
      fail_missing(wd, n, "seabed_depth", "the seabed's depth in m, for max_altitude");
  }
  for (const auto& [name, rate, delay, noise, b, unit] :
       {std::tuple{"depth", &p.depth.rate_hz, &p.depth.delay_s, &p.depth.noise, &p.depth.bias,
                   "m"},
        std::tuple{"compass", &p.compass.rate_hz, &p.compass.delay_s, &p.compass.noise,
                   &p.compass.bias, "rad"}}) {
    const YAML::Node n = node[name];
    if (!n) continue;
    const Where ws = w.child(name);
    check_keys(ws, n, {"rate", "delay", "noise", "bias"});
    if (n["rate"]) *rate = timing.rate(ws.child("rate"), n["rate"]);
    if (n["delay"]) *delay = timing.delay(ws.child("delay"), n["delay"]);
    if (n["noise"]) *noise = non_negative(ws.child("noise"), n["noise"], unit);
    *b = bias(ws.child("bias"), n["bias"], unit, false);
  }
  p.depth.enabled = static_cast<bool>(node["depth"]);
  p.compass.enabled = static_cast<bool>(node["compass"]);
  if (const YAML::Node n = node["usbl"]) {
    const Where wu = w.child("usbl");
    p.usbl.enabled = true;
    check_keys(wu, n, {"rate", "delay", "noise", "noise_per_metre", "transceiver",
                       "outlier_probability", "outlier_size"});
    if (n["rate"]) p.usbl.rate_hz = timing.rate(wu.child("rate"), n["rate"]);
    if (n["delay"]) p.usbl.delay_s = timing.delay(wu.child("delay"), n["delay"]);
    if (n["noise"]) p.usbl.noise = non_negative(wu.child("noise"), n["noise"], "m");
    if (n["noise_per_metre"])
      p.usbl.noise_per_metre =
          non_negative(wu.child("noise_per_metre"), n["noise_per_metre"], "m per m of range");
    if (n["transceiver"])
      p.usbl.transceiver = vec3(wu.child("transceiver"), n["transceiver"], kAny, "NED, m");
    if (n["outlier_probability"])
      p.usbl.outlier_probability = checked_number(
          wu.child("outlier_probability"), n["outlier_probability"],
          [](double v) { return v >= 0 && v <= 1; }, "a probability within 0..1");
    if (n["outlier_size"])
      p.usbl.outlier_size = non_negative(wu.child("outlier_size"), n["outlier_size"], "m");
  }
  return p;
}

std::optional<EstimatorSpec> estimator(const Where& w, const YAML::Node& root,
                                       const NavigationSensorParams& sensors) {
  const YAML::Node node = root["estimator"];
  const YAML::Node sensor_map = root["sensors"];
  const bool navigation_sensors = sensor_map && sensor_map.IsMap() && [&] {
    for (const char* k : kNavigationKeys)
      if (sensor_map[k]) return true;
    return false;
  }();
  const bool none = !node || node.IsNull() || (node.IsScalar() && node.Scalar() == "none");
  if (none) {
    if (navigation_sensors)
      fail(w.child("sensors"), sensor_map,
           "no navigation sensors (imu, dvl, depth, compass, usbl) without an estimator: they "
           "feed one, so add estimator: {eskf: {}}");
    return std::nullopt;
  }
  const Where we = w.child("estimator");
  if (!node.IsMap() || !node["eskf"])
    fail(we, node, "none, or a map {eskf: {...}} (the error-state Kalman filter)");
  check_keys(we, node, {"eskf"});
  if (!sensor_map || !sensor_map.IsMap() || !sensor_map["imu"])
    fail_missing(w.child("sensors"), sensor_map ? sensor_map : root, "imu",
                 "an IMU (sensors.imu: {rate, accel_noise, ...}): the ESKF propagates with it");
  for (const char* k : {"pose", "velocity"})
    if (sensor_map[k])
      fail(w.child("sensors").child(k), sensor_map[k],
           "no pose or velocity channel beside an estimator: the controller sees the "
           "estimate (remove sensors." + std::string(k) + ")");
  EstimatorSpec spec;
  const YAML::Node e = node["eskf"];
  const Where wk = we.child("eskf");
  if (!e || e.IsNull()) {
    spec.eskf = eskf_params_matching(sensors);
    return spec;
  }
  check_keys(wk, e, {"gate_probability", "initial_sigma", "initial_error", "aiding_biases"});
  spec.eskf = eskf_params_matching(sensors, aiding_biases(wk.child("aiding_biases"),
                                                          e["aiding_biases"], sensors));
  if (e["gate_probability"])
    spec.eskf.gate_probability = checked_number(
        wk.child("gate_probability"), e["gate_probability"],
        [](double v) { return v > 0 && v <= 1; },
        "a probability within (0, 1] (1: no gate)");
  if (const YAML::Node s = e["initial_sigma"]) {
    const Where ws = wk.child("initial_sigma");
    check_keys(ws, s, {"position", "velocity", "attitude", "accel_bias", "gyro_bias", "dvl_bias",
                       "depth_bias", "compass_bias"});
    for (const auto& [key, target, unit] :
         {std::tuple{"position", &spec.eskf.initial_position_sigma, "m"},
          std::tuple{"velocity", &spec.eskf.initial_velocity_sigma, "m/s"},
          std::tuple{"attitude", &spec.eskf.initial_attitude_sigma, "rad"},
          std::tuple{"accel_bias", &spec.eskf.initial_accel_bias_sigma, "m/s^2"},
          std::tuple{"gyro_bias", &spec.eskf.initial_gyro_bias_sigma, "rad/s"},
          std::tuple{"dvl_bias", &spec.eskf.initial_dvl_bias_sigma, "m/s"},
          std::tuple{"depth_bias", &spec.eskf.initial_depth_bias_sigma, "m"},
          std::tuple{"compass_bias", &spec.eskf.initial_compass_bias_sigma, "rad"}})
      if (s[key])
        *target = checked_number(ws.child(key), s[key], kPositive,
                                 std::string("a standard deviation > 0 in ") + unit);
  }
  if (const YAML::Node s = e["initial_error"]) {
    const Where ws = wk.child("initial_error");
    check_keys(ws, s, {"position", "velocity", "attitude"});
    if (s["position"])
      spec.initial_error.segment<3>(kDp) = vec3(ws.child("position"), s["position"], kAny, "NED, m");
    if (s["velocity"])
      spec.initial_error.segment<3>(kDv) =
          vec3(ws.child("velocity"), s["velocity"], kAny, "NED, m/s");
    if (s["attitude"])
      spec.initial_error.segment<3>(kDtheta) =
          vec3(ws.child("attitude"), s["attitude"], kAny, "a small rotation in the body, rad");
  }
  return spec;
}

}  // namespace uuvtrack::navigation_yaml
