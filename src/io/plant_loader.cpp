#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "io/plant_yaml.h"
#include "io/yaml_checks.h"
#include "io/vehicle_loader.h"
#include "uuvtrack/io/plant_loader.h"

namespace uuvtrack {

namespace plant_yaml {

using namespace yaml_reading;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 vec3(const Where& w, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 3) fail(w, node, "a list of 3 numbers (" + what + ")");
  Vec3 v;
  for (size_t i = 0; i < 3; ++i) v[static_cast<int>(i)] = number(w.index(i), node[i]);
  return v;
}

template <class Names>
std::string joined(const Names& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

/// A per-DOF value: one number for all six, a list of six, or a map of DOF names (missing
/// names take `absent`).
Vec6 per_dof(const Where& w, const YAML::Node& node,
             const std::array<std::string_view, kMaxDofs>& names, const Check& ok,
             const std::string& expected, double absent = 0.0) {
  const std::string shape = fmt::format(
      "one number, a list of 6 ({}), or a map of some of them, each {}", joined(names), expected);
  if (node.IsScalar()) return Vec6::Constant(checked_number(w, node, ok, expected));
  Vec6 v = Vec6::Constant(absent);
  if (node.IsSequence()) {
    if (node.size() != kMaxDofs) fail(w, node, shape);
    for (size_t i = 0; i < kMaxDofs; ++i)
      v[static_cast<int>(i)] = checked_number(w.index(i), node[i], ok, expected);
    return v;
  }
  if (!node.IsMap()) fail(w, node, shape);
  std::vector<std::string> allowed(names.begin(), names.end());
  check_keys(w, node, allowed);
  for (int i = 0; i < kMaxDofs; ++i) {
    const std::string name(names[static_cast<size_t>(i)]);
    if (node[name]) v[i] = checked_number(w.child(name), node[name], ok, expected);
  }
  return v;
}

double required(const Where& w, const YAML::Node& node, const std::string& key, const Check& ok,
                const std::string& expected) {
  if (!node[key]) fail_missing(w, node, key, expected);
  return checked_number(w.child(key), node[key], ok, expected);
}

ThrustCurve curve(const Where& w, const YAML::Node& node) {
  check_keys(w, node, {"coefficients", "command"});
  if (!node["coefficients"])
    fail_missing(w, node, "coefficients",
                 "the polynomial's coefficients c0, c1, ... (force in N = sum c_k u^k)");
  const YAML::Node c = node["coefficients"];
  const Where wc = w.child("coefficients");
  if (!c.IsSequence() || c.size() < 1 || c.size() > static_cast<size_t>(kMaxCurveCoefficients))
    fail(wc, c, fmt::format("a list of 1 to {} numbers c0, c1, ... (N)", kMaxCurveCoefficients));
  std::vector<double> coefficients;
  for (size_t i = 0; i < c.size(); ++i) coefficients.push_back(number(wc.index(i), c[i]));
  double lo = -1.0, hi = 1.0;
  if (const YAML::Node range = node["command"]) {
    const Where wr = w.child("command");
    if (!range.IsSequence() || range.size() != 2)
      fail(wr, range, "a list [min, max] of the command's range");
    lo = number(wr.index(0), range[0]);
    hi = number(wr.index(1), range[1]);
    if (!(lo < hi)) fail(wr, range, "a range [min, max] with min < max");
  }
  try {
    return ThrustCurve(coefficients, lo, hi);
  } catch (const std::invalid_argument& e) {
    fail(w, node,
         fmt::format("a curve that increases strictly over its command range ({})", e.what()));
  }
}

const std::vector<std::string> kThrusterKeys{
    "name", "r", "direction", "f_min", "f_max", "time_constant", "rate_limit", "weight", "curve"};

// YAML's merge key, `<<: *t200` (or a list of aliases), which yaml-cpp 0.7 does not apply: the
// merged maps' keys are defaults that the thruster's own keys override (in a list, the earlier
// maps win, as YAML 1.1 says). Values keep their marks, so messages still give their lines.
YAML::Node with_merged_keys(const Where& w, const YAML::Node& node) {
  std::vector<std::string> allowed = kThrusterKeys;
  allowed.push_back("<<");
  check_keys(w, node, allowed);
  const YAML::Node merge = node["<<"];
  if (!merge) return node;
  const Where wm = w.child("<<");
  const std::string expected = "a map to merge (an alias such as *t200), or a list of them";
  std::vector<YAML::Node> sources;
  if (merge.IsMap()) {
    sources.push_back(merge);
  } else if (merge.IsSequence()) {
    for (const YAML::Node& m : merge) {
      if (!m.IsMap()) fail(wm, m, expected);
      sources.push_back(m);
    }
  } else {
    fail(wm, merge, expected);
  }
  YAML::Node out(YAML::NodeType::Map);
  for (auto it = sources.rbegin(); it != sources.rend(); ++it) {
    check_keys(wm, *it, kThrusterKeys);
    for (const auto& item : *it) out[item.first.Scalar()] = item.second;
  }
  for (const auto& item : node)
    if (item.first.Scalar() != "<<") out[item.first.Scalar()] = item.second;
  return out;
}

/// One thruster at `w`, written at `written` (a map, perhaps with a merge key).
Thruster thruster(const Where& w, const YAML::Node& written, size_t index) {
  const YAML::Node node = with_merged_keys(w, written);
  Thruster t;
  t.name = node["name"] ? text_value(w.child("name"), node["name"]) : fmt::format("T{}", index + 1);
  if (!node["r"]) fail_missing(w, written, "r", "the position [x, y, z] in m, body frame");
  t.r = vec3(w.child("r"), node["r"], "the position x, y, z in m, body frame");
  if (!node["direction"])
    fail_missing(w, written, "direction", "the direction of positive thrust [x, y, z], body frame");
  const Vec3 d = vec3(w.child("direction"), node["direction"], "a direction in the body frame");
  if (!(d.norm() > 1e-12)) fail(w.child("direction"), node["direction"], "a non-zero direction");
  t.direction = d / d.norm();
  for (const char* key : {"f_min", "f_max"})
    if (!node[key]) fail_missing(w, written, key, "the thrust limits f_min < f_max in N");
  t.f_min = required(w, node, "f_min", kAny, "the most negative force in N");
  t.f_max = required(w, node, "f_max", kAny, "the most positive force in N");
  if (!(t.f_min < t.f_max))
    fail(w.child("f_max"), node["f_max"],
         fmt::format("a force in N above f_min = {}", node["f_min"].Scalar()));
  if (node["time_constant"])
    t.time_constant = checked_number(w.child("time_constant"), node["time_constant"], kPositive,
                                     "a positive time constant in s");
  if (node["rate_limit"])
    t.rate_limit = checked_number(w.child("rate_limit"), node["rate_limit"], kPositive,
                                  "a positive rate limit in N/s");
  if (node["weight"])
    t.weight = checked_number(w.child("weight"), node["weight"], kPositive, "a positive weight");
  if (node["curve"]) t.curve = curve(w.child("curve"), node["curve"]);
  return t;
}

GaussMarkovParams process(const Where& w, const YAML::Node& node, const std::string& unit,
                          double default_min) {
  GaussMarkovParams p;
  p.min = default_min;
  p.max = kInf;
  if (node.IsScalar()) {
    p.mean = number(w, node);
    if (p.mean < p.min) fail(w, node, fmt::format("a value >= {} {}", p.min, unit));
    return p;
  }
  if (!node.IsMap())
    fail(w, node,
         fmt::format("a number in {} (constant) or a Gauss-Markov process {{mean, sigma, mu, "
                     "min, max}}",
                     unit));
  check_keys(w, node, {"mean", "sigma", "mu", "min", "max"});
  p.mean = required(w, node, "mean", kAny, "the mean (and start) in " + unit);
  if (node["sigma"])
    p.sigma = checked_number(w.child("sigma"), node["sigma"], kNonNegative,
                             "a noise intensity >= 0 in " + unit + "/sqrt(s)");
  if (node["mu"])
    p.mu = checked_number(w.child("mu"), node["mu"], kNonNegative, "a rate >= 0 in 1/s");
  if (node["min"]) p.min = number(w.child("min"), node["min"]);
  if (node["max"]) p.max = number(w.child("max"), node["max"]);
  if (p.min < default_min)
    fail(w.child("min"), node["min"], fmt::format("a bound >= {} {}", default_min, unit));
  if (!(p.min <= p.mean))
    fail(w.child("mean"), node["mean"], fmt::format("a mean >= min = {} {}", p.min, unit));
  if (!(p.mean <= p.max))
    fail(w.child("mean"), node["mean"], fmt::format("a mean <= max = {} {}", p.max, unit));
  return p;
}

MeasurementParams measurement(const Where& w, const YAML::Node& node,
                              const std::array<std::string_view, kMaxDofs>& names,
                              const std::string& units, double control_period_s) {
  MeasurementParams p;
  if (!node || node.IsNull()) return p;
  check_keys(w, node, {"sigma", "bias", "period", "delay"});
  if (node["sigma"])
    p.sigma = per_dof(w.child("sigma"), node["sigma"], names, kNonNegative,
                      "a standard deviation >= 0 in " + units);
  if (node["bias"])
    p.bias = per_dof(w.child("bias"), node["bias"], names, kAny, "a number in " + units);
  if (node["period"])
    p.sample_every = whole_periods(w.child("period"), node["period"], control_period_s, 1);
  if (node["delay"]) p.delay = whole_periods(w.child("delay"), node["delay"], control_period_s, 0);
  return p;
}

}  // namespace

int whole_periods(const Where& w, const YAML::Node& node, double control_period_s,
                  int min_periods) {
  const double t = number(w, node);
  const double n = t / control_period_s;
  const double rounded = std::round(n);
  const std::string expected =
      fmt::format("a time in s that is a whole multiple{} of the control period {} s",
                  min_periods > 0 ? "" : " (0 or more)", control_period_s);
  if (rounded > kMaxDelayPeriods && std::isfinite(t))
    fail(w, node,
         fmt::format("at most {:.0f} control periods ({:.6g} s at {} s): each period of a delay "
                     "or sample time is one sample held in memory ({:.3g} GB here)",
                     kMaxDelayPeriods, kMaxDelayPeriods * control_period_s, control_period_s,
                     rounded * 48.0 / 1e9));
  if (!(t >= 0) || std::abs(n - rounded) > 1e-9 * std::max(1.0, n) || rounded < min_periods ||
      rounded > kMaxDelayPeriods)
    fail(w, node, min_periods > 0 ? expected + ", at least one period" : expected);
  return static_cast<int>(rounded);
}

std::vector<Thruster> thrusters(const Where& w, const YAML::Node& node) {
  std::vector<Thruster> out;
  if (!node || node.IsNull()) return out;
  if (!node.IsSequence() || node.size() == 0 || node.size() > static_cast<size_t>(kMaxThrusters))
    fail(w, node,
         fmt::format("a list of 1 to {} thrusters, each {{r, direction, f_min, f_max, ...}}",
                     kMaxThrusters));
  std::set<std::string> names;
  for (size_t i = 0; i < node.size(); ++i) {
    const Where wi = w.index(i);
    out.push_back(thruster(wi, node[i], i));
    if (!names.insert(out.back().name).second)
      fail(wi.child("name"), node[i]["name"] ? node[i]["name"] : node[i],
           "a name no other thruster has");
  }
  check_thrusters(out);  // what the checks above missed would be a bug: it throws
  return out;
}

/// One required positive number `name` of the map `node` (unit in the message).
double required_positive(const Where& w, const YAML::Node& node, const std::string& name,
                         const std::string& what) {
  if (!node[name]) fail_missing(w, node, name, what);
  return checked_number(w.child(name), node[name], kPositive, what);
}

/// environment.waves: one spectrum key, the main direction, the spreading, the components.
WavesParams waves(const Where& w, const YAML::Node& node) {
  const std::string spectra = "one of jonswap: {Hs, Tp, gamma}, pierson_moskowitz: {Hs, Tp} "
                              "or {wind_speed}, ittc: {Hs, T1}, torsethaugen: {Hs, Tp}";
  if (!node.IsMap()) fail(w, node, "a map: " + spectra + ", direction, spreading, components, band");
  check_keys(w, node, {"jonswap", "pierson_moskowitz", "ittc", "torsethaugen", "direction",
                       "spreading", "components", "band"});
  WavesParams p;
  int found = 0;
  for (const char* name : {"jonswap", "pierson_moskowitz", "ittc", "torsethaugen"}) {
    const YAML::Node s = node[name];
    if (!s) continue;
    ++found;
    const Where ws = w.child(name);
    if (!s.IsMap()) fail(ws, s, "a map of the spectrum's parameters (" + spectra + ")");
    const std::string height = "the significant wave height Hs, m (> 0)";
    const std::string peak = "the peak period Tp, s (> 0)";
    if (std::string(name) == "jonswap") {
      check_keys(ws, s, {"Hs", "Tp", "gamma"});
      p.spectrum.kind = WaveSpectrumKind::Jonswap;
      p.spectrum.Hs = required_positive(ws, s, "Hs", height);
      p.spectrum.Tp = required_positive(ws, s, "Tp", peak);
      if (s["gamma"])
        p.spectrum.gamma = checked_number(ws.child("gamma"), s["gamma"],
                                          [](double g) { return g >= 1 && g <= 20; },
                                          "the peak enhancement gamma, 1 to 20 (3.3: the mean)");
    } else if (std::string(name) == "pierson_moskowitz") {
      check_keys(ws, s, {"Hs", "Tp", "wind_speed"});
      if (s["wind_speed"]) {
        if (s["Hs"] || s["Tp"])
          fail(ws, s, "either {Hs, Tp} or {wind_speed}, not both (the wind sets Hs and Tp)");
        p.spectrum = pierson_moskowitz_from_wind(required_positive(
            ws, s, "wind_speed", "the wind speed 19.5 m above the sea, m/s (> 0)"));
      } else {
        p.spectrum.kind = WaveSpectrumKind::PiersonMoskowitz;
        p.spectrum.Hs = required_positive(ws, s, "Hs", height);
        p.spectrum.Tp = required_positive(ws, s, "Tp", peak);
      }
    } else if (std::string(name) == "torsethaugen") {
      check_keys(ws, s, {"Hs", "Tp"});
      p.spectrum.kind = WaveSpectrumKind::Torsethaugen;
      p.spectrum.Hs = required_positive(ws, s, "Hs", height);
      p.spectrum.Tp = required_positive(ws, s, "Tp", peak);
    } else {
      check_keys(ws, s, {"Hs", "T1"});
      p.spectrum.kind = WaveSpectrumKind::Ittc;
      p.spectrum.Hs = required_positive(ws, s, "Hs", height);
      p.spectrum.T1 = required_positive(ws, s, "T1", "the mean period T1 = 2 pi m0 / m1, s (> 0)");
    }
  }
  if (found != 1) fail(w, node, "exactly one spectrum: " + spectra);
  if (node["direction"])
    p.direction = checked_number(w.child("direction"), node["direction"], kAny,
                                 "the direction the waves travel towards, rad (from north to east)");
  if (node["spreading"] && !node["spreading"].IsNull())
    p.spreading = checked_number(w.child("spreading"), node["spreading"],
                                 [](double s) { return s >= 0.5 && s <= 100; },
                                 "the exponent s of cos^(2s), 0.5 to 100 (1: cos^2), or absent "
                                 "for a long-crested sea");
  if (node["components"]) {
    const double n = checked_number(
        w.child("components"), node["components"],
        [](double v) { return v >= 1 && v <= 5000 && v == std::floor(v); },
        "a whole number of wave components, 1 to 5000");
    p.components = static_cast<int>(n);
  }
  if (const YAML::Node b = node["band"]) {
    const Where wb = w.child("band");
    if (!b.IsSequence() || b.size() != 2)
      fail(wb, b, "[omega_min, omega_max], rad/s, 0 < omega_min < omega_max");
    p.omega_min = checked_number(wb.index(0), b[0], kPositive, "omega_min > 0, rad/s");
    p.omega_max = checked_number(wb.index(1), b[1], [&](double v) { return v > p.omega_min; },
                                 "omega_max > omega_min, rad/s");
  }
  return p;
}

EnvironmentParams environment(const Where& w, const YAML::Node& node) {
  EnvironmentParams e;
  if (!node || node.IsNull()) return e;
  check_keys(w, node, {"current", "waves"});
  if (node["waves"] && !node["waves"].IsNull()) e.waves = waves(w.child("waves"), node["waves"]);
  const YAML::Node c = node["current"];
  if (!c || c.IsNull()) return e;
  const Where wc = w.child("current");
  check_keys(wc, c, {"speed", "direction", "vertical_angle"});
  if (!c["speed"])
    fail_missing(wc, c, "speed", "the current's speed in m/s, or a Gauss-Markov process");
  e.current.speed = process(wc.child("speed"), c["speed"], "m/s", 0.0);
  if (c["direction"]) e.current.beta = process(wc.child("direction"), c["direction"], "rad", -kInf);
  if (c["vertical_angle"])
    e.current.alpha = process(wc.child("vertical_angle"), c["vertical_angle"], "rad", -kInf);
  return e;
}

SensorParams sensors(const Where& w, const YAML::Node& node, double control_period_s,
                     bool navigation_keys) {
  SensorParams s;
  if (!node || node.IsNull()) return s;
  // A scenario's navigation sensors are read with its estimator (navigation_yaml.h).
  if (navigation_keys)
    check_keys(w, node, {"pose", "velocity", "imu", "dvl", "depth", "compass", "usbl"});
  else
    check_keys(w, node, {"pose", "velocity"});
  s.pose = measurement(w.child("pose"), node["pose"], kPoseNames, "m or rad", control_period_s);
  s.velocity = measurement(w.child("velocity"), node["velocity"], kVelocityNames, "m/s or rad/s",
                           control_period_s);
  return s;
}

ActuatorParams actuator(const Where& w, const YAML::Node& node, double control_period_s,
                        DofSet dofs) {
  ActuatorParams a;
  if (!node || node.IsNull()) return a;
  check_keys(w, node, {"delay", "tau_max"});
  if (node["delay"]) a.delay = whole_periods(w.child("delay"), node["delay"], control_period_s, 0);
  const YAML::Node t = node["tau_max"];
  if (!t || t.IsNull()) return a;
  const Where wt = w.child("tau_max");
  const std::string limit = "a positive limit in N or N m";
  if (t.IsSequence()) {
    // One limit per DOF of the vehicle, in order (a sixth entry for a 5-DOF vehicle would be
    // ambiguous: refused).
    Vec6 v = dof_vector(wt, t, dofs, kPositive, "positive limits (N, N m)");
    for (int i = 0; i < kMaxDofs; ++i)
      if (!dofs.contains(i)) v[i] = kInf;
    a.tau_max = v;
    return a;
  }
  if (t.IsScalar())
    fail(wt, t,
         fmt::format("a list of {} positive limits (N, N m) ({}), one per DOF, or a map of some "
                     "of them by force name (X, Y, Z, K, M, N)",
                     dofs.size(), dof_list(dofs)));
  a.tau_max = per_dof(wt, t, kForceNames, kPositive, limit, kInf);
  return a;
}

}  // namespace plant_yaml

namespace {

using yaml_reading::Where;

YAML::Node root_of(const std::string& text, const std::string& origin) {
  const YAML::Node root = yaml_reading::parse_yaml_node(text, origin);
  if (!root.IsMap())
    throw InputError(fmt::format("{}: expected a YAML map of keys at the top level, got {}", origin,
                                 yaml_reading::shown(root)));
  return root;
}

}  // namespace

std::vector<Thruster> load_thrusters_text(const std::string& text, const std::string& origin) {
  const YAML::Node root = root_of(text, origin);
  return plant_yaml::thrusters(Where{origin, "thrusters"}, root["thrusters"]);
}

EnvironmentParams load_environment_text(const std::string& text, const std::string& origin) {
  const YAML::Node root = root_of(text, origin);
  return plant_yaml::environment(Where{origin, "environment"}, root["environment"]);
}

SensorParams load_sensors_text(const std::string& text, const std::string& origin,
                               double control_period_s) {
  const YAML::Node root = root_of(text, origin);
  return plant_yaml::sensors(Where{origin, "sensors"}, root["sensors"], control_period_s);
}

ActuatorParams load_actuator_text(const std::string& text, const std::string& origin,
                                  double control_period_s, DofSet dofs) {
  const YAML::Node root = root_of(text, origin);
  return plant_yaml::actuator(Where{origin, "actuator"}, root["actuator"], control_period_s, dofs);
}

}  // namespace uuvtrack
