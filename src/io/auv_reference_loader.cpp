#include "io/auv_reference_loader.h"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

using namespace yaml_reading;

namespace {

constexpr double kDeg = kPi / 180;

DepthHeadingSetpoint setpoint(const Where& w, const YAML::Node& node) {
  require_map(w, node);
  check_keys(w, node, {"depth", "heading", "heading_deg", "rpm", "speed"});
  DepthHeadingSetpoint s;
  if (!node["depth"]) fail_missing(w, node, "depth", "the depth to hold, m (down)");
  s.depth = number(w.child("depth"), node["depth"]);
  if (node["heading"] && node["heading_deg"])
    fail(w.child("heading_deg"), node["heading_deg"], "heading (rad) or heading_deg, not both");
  if (node["heading"])
    s.heading = number(w.child("heading"), node["heading"]);
  else if (node["heading_deg"])
    s.heading = number(w.child("heading_deg"), node["heading_deg"]) * kDeg;
  else
    fail_missing(w, node, "heading_deg", "the heading to hold, deg (or heading, rad)");
  if (node["rpm"] && node["speed"])
    fail(w.child("speed"), node["speed"], "rpm or speed, not both");
  if (node["speed"])
    s.speed = checked_number(w.child("speed"), node["speed"], kPositive,
                             "a surge speed to hold, m/s (> 0)");
  else if (node["rpm"])
    s.rpm = checked_number(w.child("rpm"), node["rpm"], kNonNegative,
                           "a propeller speed to hold, rpm (>= 0)");
  else
    fail_missing(w, node, "rpm", "the propeller speed to hold, rpm (or speed, m/s)");
  return s;
}

Vec3 waypoint(const Where& w, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 3) fail(w, node, "a waypoint [x, y, z] (NED, m)");
  Vec3 p;
  for (size_t i = 0; i < 3; ++i) p[static_cast<Eigen::Index>(i)] = number(w.index(i), node[i]);
  return p;
}

/// alos3d's vertical half (vertical_alos.h): Delta_v (default: the lookahead), gamma_v, M.
VerticalAlosParams vertical_guidance(const Where& w, const YAML::Node& node, double lookahead) {
  VerticalAlosParams v;
  v.lookahead = lookahead;
  if (node["vertical_lookahead"])
    v.lookahead = checked_number(w.child("vertical_lookahead"), node["vertical_lookahead"],
                                 kPositive, "a vertical lookahead distance Delta_v, m (> 0)");
  if (!node["vertical_gain"])
    fail_missing(w, node, "vertical_gain", "ALOS 3-D gamma_v, rad/(m s) (>= 0)");
  v.gain = checked_number(w.child("vertical_gain"), node["vertical_gain"], kNonNegative,
                          "ALOS 3-D gamma_v, rad/(m s) (>= 0)");
  if (node["max_estimate"])
    v.max_estimate = checked_number(w.child("max_estimate"), node["max_estimate"], kPositive,
                                    "the crab angles' bound M, rad (> 0)");
  return v;
}

LosParams guidance(const Where& w, const YAML::Node& node) {
  require_map(w, node);
  check_keys(w, node, {"kind", "lookahead", "gain", "vertical_lookahead", "vertical_gain",
                       "max_estimate"});
  LosParams p;
  if (!node["kind"]) fail_missing(w, node, "kind", "los, ilos or alos");
  const std::string kind = text_value(w.child("kind"), node["kind"]);
  if (kind == "los")
    p.law = LosLaw::kLos;
  else if (kind == "ilos")
    p.law = LosLaw::kIlos;
  else if (kind == "alos" || kind == "alos3d")
    p.law = LosLaw::kAlos;
  else
    fail(w.child("kind"), node["kind"], "los, ilos, alos or alos3d");
  if (kind != "alos3d")
    for (const char* key : {"vertical_lookahead", "vertical_gain", "max_estimate"})
      if (node[key]) fail(w.child(key), node[key], "only with kind: alos3d (3-D ALOS)");
  if (node["lookahead"])
    p.lookahead = checked_number(w.child("lookahead"), node["lookahead"], kPositive,
                                 "a lookahead distance Delta, m (> 0)");
  if (p.law == LosLaw::kLos) {
    if (node["gain"])
      fail(w.child("gain"), node["gain"], "no gain for plain los (ilos: kappa, alos: gamma)");
  } else {
    if (!node["gain"])
      fail_missing(w, node, "gain",
                   p.law == LosLaw::kIlos ? "ILOS kappa, m/s (>= 0)" : "ALOS gamma, rad/(m s) (>= 0)");
    p.gain = checked_number(w.child("gain"), node["gain"], kNonNegative,
                            p.law == LosLaw::kIlos ? "ILOS kappa, m/s (>= 0)"
                                                   : "ALOS gamma, rad/(m s) (>= 0)");
  }
  return p;
}

PathReference path(const Where& w, const YAML::Node& node) {
  require_map(w, node);
  check_keys(w, node, {"waypoints", "speed", "guidance", "acceptance_radius", "switching",
                       "settling_distance", "leg_settling_distance"});
  PathReference p;
  const YAML::Node wps = node["waypoints"];
  if (!wps) fail_missing(w, node, "waypoints", "a list of at least two waypoints [x, y, z] (m)");
  if (!wps.IsSequence() || wps.size() < 2)
    fail(w.child("waypoints"), wps, "a list of at least two waypoints [x, y, z] (NED, m)");
  for (size_t i = 0; i < wps.size(); ++i)
    p.waypoints.push_back(waypoint(w.child("waypoints").index(i), wps[i]));
  if (!node["speed"]) fail_missing(w, node, "speed", "the surge speed to hold, m/s (> 0)");
  p.speed = checked_number(w.child("speed"), node["speed"], kPositive,
                           "the surge speed to hold, m/s (> 0)");
  if (!node["guidance"])
    fail_missing(w, node, "guidance", "a map {kind: los | ilos | alos, lookahead, gain}");
  p.guidance = guidance(w.child("guidance"), node["guidance"]);
  const YAML::Node g = node["guidance"];
  if (text_value(w.child("guidance").child("kind"), g["kind"]) == "alos3d") {
    p.vertical = vertical_guidance(w.child("guidance"), g, p.guidance.lookahead);
    p.guidance.max_estimate = p.vertical->max_estimate;  // MSS bounds both estimates by M
  }
  if (node["acceptance_radius"])
    p.guidance.acceptance_radius =
        checked_number(w.child("acceptance_radius"), node["acceptance_radius"], kPositive,
                       "a circle of acceptance's radius, m (> 0)");
  if (node["switching"]) {
    const std::string s = text_value(w.child("switching"), node["switching"]);
    if (s == "circle")
      p.guidance.switching = WaypointSwitching::kAcceptanceCircle;
    else if (s == "along_track")
      p.guidance.switching = WaypointSwitching::kAlongTrack;
    else
      fail(w.child("switching"), node["switching"], "circle or along_track");
  }
  if (node["settling_distance"])
    p.settling_distance =
        checked_number(w.child("settling_distance"), node["settling_distance"], kNonNegative,
                       "a distance along the path, m (>= 0)");
  if (node["leg_settling_distance"])
    p.leg_settling_distance = checked_number(
        w.child("leg_settling_distance"), node["leg_settling_distance"], kNonNegative,
        "a distance along each leg, m (>= 0)");
  // The legs' checks (their lengths against the acceptance radius): LosGuidance's own.
  try {
    const LosGuidance check(p.waypoints, p.guidance);
    (void)check;
  } catch (const std::invalid_argument& e) {
    fail(w.child("waypoints"), wps, e.what());
  }
  return p;
}

}  // namespace

AuvReferenceSpec auv_reference(const Where& w, const YAML::Node& node) {
  const std::string expected =
      "a map with setpoint: {depth, heading_deg, rpm | speed} or path: {waypoints, speed, "
      "guidance} (a torpedo AUV follows a setpoint or a path, not a trajectory or tau_d)";
  if (!node) fail_missing(Where{w.file, ""}, YAML::Node(), "reference", expected);
  if (!node.IsMap()) fail(w, node, expected);
  check_keys(w, node, {"setpoint", "path"});
  AuvReferenceSpec r;
  if (node["setpoint"] && node["path"]) fail(w.child("path"), node["path"], "setpoint or path, not both");
  if (node["setpoint"])
    r.setpoint = setpoint(w.child("setpoint"), node["setpoint"]);
  else if (node["path"])
    r.path = path(w.child("path"), node["path"]);
  else
    fail(w, node, expected);
  return r;
}

}  // namespace uuvtrack
