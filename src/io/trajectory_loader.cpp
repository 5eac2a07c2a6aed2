#include "uuvtrack/io/trajectory_loader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "uuvtrack/reference/helix_trajectory.h"
#include "uuvtrack/reference/lemniscate_trajectory.h"
#include "uuvtrack/io/pose_csv.h"
#include "uuvtrack/reference/waypoint_trajectory.h"
#include "io/yaml_checks.h"
#include "io/yaml_reading.h"

namespace uuvtrack {

namespace {

using namespace yaml_reading;

const char* const kPoseExpected =
    "a list of 6 numbers [x, y, z, phi, theta, psi] (m, rad), or 5 [x, y, z, theta, psi] (the "
    "paper's DOF set, roll 0)";

/// A pose: 6 numbers, or the paper's 5 (phi = 0).
Vec6 pose(const Where& w, const YAML::Node& node) {
  if (!node.IsSequence() || (node.size() != 6 && node.size() != 5)) fail(w, node, kPoseExpected);
  Vec6 eta = Vec6::Zero();
  if (node.size() == 6) {
    for (int i = 0; i < kMaxDofs; ++i)
      eta[i] = number(w.index(static_cast<size_t>(i)), node[static_cast<size_t>(i)]);
  } else {
    const DofSet paper = DofSet::paper();
    for (int k = 0; k < paper.size(); ++k)
      eta[paper[k]] = number(w.index(static_cast<size_t>(k)), node[static_cast<size_t>(k)]);
  }
  return eta;
}

Vec3 position(const Where& w, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 3)
    fail(w, node, "a list of 3 numbers [x, y, z] (m, NED: z down)");
  Vec3 p;
  for (size_t i = 0; i < 3; ++i) p[static_cast<int>(i)] = number(w.index(i), node[i]);
  return p;
}

double required(const Where& w, const YAML::Node& node, const std::string& name, const Check& ok,
                const std::string& expected) {
  if (!node[name]) fail_missing(w, node, name, expected);
  return checked_number(w.child(name), node[name], ok, expected);
}

double optional(const Where& w, const YAML::Node& node, const std::string& name, double fallback,
                const Check& ok, const std::string& expected) {
  return node[name] ? checked_number(w.child(name), node[name], ok, expected) : fallback;
}

Interpolation interpolation(const Where& w, const YAML::Node& node, Interpolation fallback) {
  if (!node["interpolation"]) return fallback;
  const Where wi = w.child("interpolation");
  const std::string name = text_value(wi, node["interpolation"]);
  for (Interpolation k :
       {Interpolation::kQuintic, Interpolation::kClampedCubic, Interpolation::kNaturalCubic})
    if (name == interpolation_name(k)) return k;
  fail(wi, node["interpolation"], "quintic, clamped-cubic or natural-cubic");
}

Turn turn(const Where& w, const YAML::Node& node) {
  if (!node["direction"]) return Turn::kClockwise;
  const Where wd = w.child("direction");
  const std::string name = text_value(wd, node["direction"]);
  if (name == "clockwise") return Turn::kClockwise;
  if (name == "counterclockwise") return Turn::kCounterclockwise;
  fail(wd, node["direction"], "clockwise or counterclockwise (seen from above)");
}

const Check kPitch = [](double v) { return std::abs(v) < 0.5 * kPi; };
const char* const kPitchExpected = "a pitch strictly between -pi/2 and pi/2 rad";

PathAttitude attitude(const Where& w, const YAML::Node& node) {
  PathAttitude a;
  if (node["heading"]) {
    const YAML::Node h = node["heading"];
    a.tangent_heading = h.IsScalar() && h.Scalar() == "tangent";
    if (!a.tangent_heading) {
      if (!h.IsScalar()) fail(w.child("heading"), h, "tangent, or a fixed heading (rad)");
      a.psi = number(w.child("heading"), h);
    }
  }
  a.theta = optional(w, node, "pitch", 0.0, kPitch, kPitchExpected);
  a.phi = optional(w, node, "roll", 0.0, kAny, "a roll angle (rad)");
  return a;
}

/// period, or speed converted by `period_of_speed`; exactly one of them.
template <typename PeriodOfSpeed>
double period(const Where& w, const YAML::Node& node, const std::string& speed_expected,
              PeriodOfSpeed period_of_speed) {
  if (node["period"] && node["speed"])
    fail(w.child("speed"), node["speed"], "either period or speed, not both");
  if (node["speed"]) {
    const Where ws = w.child("speed");
    const YAML::Node s = node["speed"];
    const double v = checked_number(ws, s, kPositive, speed_expected);
    const double p = period_of_speed(v);
    if (!std::isfinite(p) || p <= 0) fail(ws, s, speed_expected);
    return p;
  }
  if (!node["period"])
    fail_missing(w, node, "period", "the period (s, > 0), or give the speed (m/s) instead");
  return checked_number(w.child("period"), node["period"], kPositive, "a period > 0 (s)");
}

const std::vector<std::string> kPathKeys{"center", "period",  "speed", "direction", "start_phase",
                                         "ramp",   "heading", "pitch", "roll"};

std::vector<std::string> with(std::vector<std::string> keys, const std::vector<std::string>& more) {
  keys.insert(keys.end(), more.begin(), more.end());
  return keys;
}

std::shared_ptr<const Trajectory> helix(const Where& w, const YAML::Node& node, bool circle) {
  check_keys(w, node,
             with(kPathKeys, circle ? std::vector<std::string>{"radius"}
                                    : std::vector<std::string>{"radius", "vertical_speed"}));
  HelixParameters p;
  if (!node["center"]) fail_missing(w, node, "center", "a list of 3 numbers [x, y, z] (m)");
  p.center = position(w.child("center"), node["center"]);
  p.radius = required(w, node, "radius", kPositive, "a radius > 0 (m)");
  if (!circle) {
    const std::string expected =
        "a non-zero vertical speed (m/s, positive down); a circle has none";
    p.vertical_speed = required(
        w, node, "vertical_speed", [](double v) { return v != 0; }, expected);
  }
  p.period = period(w, node,
                    circle ? "a speed > 0 (m/s)"
                           : fmt::format("a speed along the path above |vertical_speed| = {:g} "
                                         "m/s",
                                         std::abs(p.vertical_speed)),
                    [&](double v) {
                      return v > std::abs(p.vertical_speed)
                                 ? HelixTrajectory::period_for_speed(p.radius, p.vertical_speed, v)
                                 : -1.0;
                    });
  p.turn = turn(w, node);
  p.start_phase = optional(w, node, "start_phase", 0.0, kAny, "an angle (rad)");
  p.ramp = optional(w, node, "ramp", 0.0, kNonNegative, "a ramp-in time >= 0 (s)");
  p.attitude = attitude(w, node);
  return std::make_shared<HelixTrajectory>(p);
}

std::shared_ptr<const Trajectory> lemniscate(const Where& w, const YAML::Node& node) {
  check_keys(w, node, with(kPathKeys, {"size", "orientation"}));
  LemniscateParameters p;
  if (!node["center"]) fail_missing(w, node, "center", "a list of 3 numbers [x, y, z] (m)");
  p.center = position(w.child("center"), node["center"]);
  p.size = required(w, node, "size", kPositive, "a half-length > 0 (m)");
  p.period = period(w, node, "a mean speed > 0 (m/s)",
                    [&](double v) { return LemniscateTrajectory::length(p.size) / v; });
  p.orientation = optional(w, node, "orientation", 0.0, kAny, "a bearing (rad)");
  p.turn = turn(w, node);
  p.start_phase = optional(w, node, "start_phase", 0.0, kAny, "an angle (rad)");
  p.ramp = optional(w, node, "ramp", 0.0, kNonNegative, "a ramp-in time >= 0 (s)");
  p.attitude = attitude(w, node);
  return std::make_shared<LemniscateTrajectory>(p);
}

std::shared_ptr<const Trajectory> waypoints(const Where& w, const YAML::Node& node) {
  check_keys(w, node, {"interpolation", "points"});
  const Interpolation kind = interpolation(w, node, Interpolation::kQuintic);
  const std::string points_expected =
      "a list of at least 2 timed poses, e.g. - {t: 0, pose: [0, 0, 5, 0, 0, 0]}";
  if (!node["points"]) fail_missing(w, node, "points", points_expected);
  const Where wp = w.child("points");
  const YAML::Node points = node["points"];
  if (!points.IsSequence() || points.size() < 2) fail(wp, points, points_expected);
  std::vector<double> times;
  std::vector<Vec6> poses;
  for (size_t i = 0; i < points.size(); ++i) {
    const Where wi = wp.index(i);
    const YAML::Node point = points[i];
    check_keys(wi, point, {"t", "pose"});
    const double t = required(wi, point, "t", kNonNegative, "a time >= 0 (s)");
    if (!times.empty() && !(t > times.back()))
      fail(wi.child("t"), point["t"],
           fmt::format("a time after the previous point's {:g} s (times strictly increasing)",
                       times.back()));
    if (!point["pose"]) fail_missing(wi, point, "pose", kPoseExpected);
    times.push_back(t);
    poses.push_back(pose(wi.child("pose"), point["pose"]));
  }
  return std::make_shared<WaypointTrajectory>(std::move(times), std::move(poses), kind,
                                              "waypoints");
}

std::shared_ptr<const Trajectory> csv(const Where& w, const YAML::Node& node,
                                      const std::filesystem::path& base_dir,
                                      const FileReader& reader) {
  check_keys(w, node, {"file", "interpolation"});
  if (!node["file"])
    fail_missing(w, node, "file", "the CSV file of timed poses, relative to the scenario");
  const Where wf = w.child("file");
  const std::filesystem::path path = (base_dir / text_value(wf, node["file"])).lexically_normal();
  const Interpolation kind = interpolation(w, node, Interpolation::kClampedCubic);
  PoseTable table;
  try {
    table = read_pose_csv(path, reader);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: key '{}': {}", location(wf, node["file"]), wf.key, e.what()));
  }
  return std::make_shared<WaypointTrajectory>(std::move(table.times), std::move(table.poses), kind,
                                              "csv " + path.string());
}

}  // namespace

std::shared_ptr<const Trajectory> load_trajectory(const Where& w, const YAML::Node& reference,
                                                  const std::filesystem::path& base_dir,
                                                  const FileReader& reader) {
  const std::vector<std::string> kinds{"tau_d",      "circle",    "helix",
                                       "lemniscate", "waypoints", "csv"};
  const std::string expected =
      "a map with exactly one of tau_d (the paper's Eq. 11 input), circle, helix, lemniscate, "
      "waypoints, csv";
  // Eq. 11 may name the model tau_d drives: tau_d with vehicle (scenario_loader reads it).
  std::vector<std::string> keys = kinds;
  keys.push_back("vehicle");
  std::vector<std::string> given;  // the kinds present
  if (reference.IsMap())
    for (const auto& item : reference)
      if (std::find(kinds.begin(), kinds.end(), item.first.Scalar()) != kinds.end())
        given.push_back(item.first.Scalar());
  if (!reference.IsMap() || given.size() != 1) {
    if (reference.IsMap()) check_keys(w, reference, keys);  // a typo first
    fail(w, reference, expected);
  }
  check_keys(w, reference, keys);
  const std::string kind = given.front();
  if (reference["vehicle"] && kind != "tau_d")
    fail(w.child("vehicle"), reference["vehicle"],
         "no vehicle with a geometric reference (vehicle names the model tau_d drives, with "
         "tau_d only)");
  const YAML::Node body = reference[kind];
  const Where wk = w.child(kind);
  if (kind == "tau_d") return nullptr;
  if (kind == "circle") return helix(wk, body, true);
  if (kind == "helix") return helix(wk, body, false);
  if (kind == "lemniscate") return lemniscate(wk, body);
  if (kind == "waypoints") return waypoints(wk, body);
  return csv(wk, body, base_dir, reader);
}

std::shared_ptr<const Trajectory> load_trajectory_text(const std::string& text,
                                                       const std::string& origin,
                                                       const std::filesystem::path& base_dir,
                                                       const FileReader& reader) {
  const YAML::Node root = yaml_reading::parse_yaml_node(text, origin);
  return load_trajectory(Where{origin, "reference"}, root, base_dir, reader);
}

}  // namespace uuvtrack
