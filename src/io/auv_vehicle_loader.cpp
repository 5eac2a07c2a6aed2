#include "io/auv_vehicle_loader.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "io/vehicle_loader.h"
#include "io/yaml_reading.h"
#include "uuvtrack/model/auv_plant.h"
#include "uuvtrack/model/torpedo_hull.h"

namespace uuvtrack {

using namespace yaml_reading;

namespace {

const std::string kSee = "(see docs/auv.md)";

/// A map's number: required unless `fallback` is given.
struct MapReader {
  Where w;
  YAML::Node node;
  double get(const std::string& key, const Check& ok, const std::string& expected) const {
    if (!node[key]) fail_missing(w, node, key, expected + " " + kSee);
    return checked_number(w.child(key), node[key], ok, expected);
  }
  double get(const std::string& key, const Check& ok, const std::string& expected,
             double fallback) const {
    return node[key] ? checked_number(w.child(key), node[key], ok, expected) : fallback;
  }
  Vec3 vec3(const std::string& key, const std::string& expected) const {
    const YAML::Node v = node[key];
    if (!v) fail_missing(w, node, key, expected + " " + kSee);
    if (!v.IsSequence() || v.size() != 3) fail(w.child(key), v, expected);
    Vec3 out;
    for (size_t i = 0; i < 3; ++i) out[static_cast<int>(i)] = number(w.child(key).index(i), v[i]);
    return out;
  }
  bool flag(const std::string& key, bool fallback) const {
    const YAML::Node v = node[key];
    if (!v) return fallback;
    const std::string s = v.IsScalar() ? v.Scalar() : "";
    if (s == "true") return true;
    if (s == "false") return false;
    fail(w.child(key), v, "true or false");
  }
};

const Check kFraction = [](double v) { return v >= 0 && v < 1; };
const Check kWhole = [](double v) { return v >= 1 && v <= 1000 && v == std::floor(v); };

TorpedoHullParams hull(const Where& w, const YAML::Node& node, double rho, double g) {
  require_map(w, node);
  check_keys(w, node,
             {"length", "diameter", "r_G", "r_B", "added_roll_inertia_ratio", "zero_munk_terms",
              "T_surge", "T_sway", "T_heave", "zeta_roll", "zeta_pitch", "T_yaw",
              "linear_damping_fade", "wetted_area_ratio", "drag_coefficient",
              "cross_flow_strips"});
  const MapReader r{w, node};
  TorpedoHullParams h;
  h.rho = rho;
  h.g = g;
  h.length = r.get("length", kPositive, "the hull's length in m (> 0)");
  h.diameter = r.get("diameter", kPositive, "the hull's diameter in m (> 0)");
  if (!(h.diameter < h.length))
    fail(w.child("diameter"), node["diameter"],
         fmt::format("a diameter below the length ({} m): the hull is a prolate spheroid",
                     h.length));
  h.r_G = r.vec3("r_G", "the CG from the CO, [x, y, z] in m");
  h.r_B = r.vec3("r_B", "the CB from the CO, [x, y, z] in m");
  if (!(h.r_G[2] > h.r_B[2]))
    fail(w.child("r_G"), node["r_G"],
         fmt::format("a CG below the CB (z_G > z_B = {} m): the roll and pitch frequencies "
                     "sqrt(W (z_G - z_B) / M) need it",
                     h.r_B[2]));
  h.added_roll_inertia_ratio =
      r.get("added_roll_inertia_ratio", kNonNegative, "r44 >= 0 (A_44 = r44 I_x)");
  h.zero_munk_terms = r.flag("zero_munk_terms", true);
  h.T_surge = r.get("T_surge", kPositive, "a time constant in s (> 0)");
  h.T_sway = r.get("T_sway", kPositive, "a time constant in s (> 0)");
  h.T_heave = r.get("T_heave", kPositive, "a time constant in s (> 0)");
  h.zeta_roll = r.get("zeta_roll", kNonNegative, "a relative damping ratio >= 0");
  h.zeta_pitch = r.get("zeta_pitch", kNonNegative, "a relative damping ratio >= 0");
  h.T_yaw = r.get("T_yaw", kPositive, "a time constant in s (> 0)");
  h.linear_damping_fade =
      r.get("linear_damping_fade", kNonNegative, "k >= 0 in s/m (D_L times exp(-k U_r))");
  h.wetted_area_ratio =
      r.get("wetted_area_ratio", kPositive, "S / (L d) > 0 (the lift-drag area's share)");
  h.drag_coefficient = r.get("drag_coefficient", kNonNegative, "a drag coefficient C_d >= 0");
  h.cross_flow_strips = static_cast<int>(
      r.get("cross_flow_strips", kWhole, "a whole number of strips from 1 to 1000", 20));
  return h;
}

/// A deflection limit from `max_deflection_deg` or `max_deflection` (rad), one of them.
double max_deflection(const MapReader& r) {
  const std::string expected = "a deflection limit above 0 and below 90 deg";
  const bool deg = static_cast<bool>(r.node["max_deflection_deg"]);
  if (deg && r.node["max_deflection"])
    fail(r.w.child("max_deflection"), r.node["max_deflection"],
         "either max_deflection (rad) or max_deflection_deg, not both");
  if (deg)
    return r.get("max_deflection_deg", [](double v) { return v > 0 && v < 90; },
                 expected + " (deg)") *
           kPi / 180;
  return r.get("max_deflection", [](double v) { return v > 0 && v < kPi / 2; },
               expected + ", in rad (or give max_deflection_deg)");
}

std::vector<FinParams> fins(const Where& w, const YAML::Node& node, double rho) {
  std::vector<FinParams> out;
  if (!node) return out;
  if (!node.IsSequence()) fail(w, node, "a list of fins (maps with name, position, axis, ...)");
  for (size_t i = 0; i < node.size(); ++i) {
    const Where wf = w.index(i);
    const YAML::Node f = node[i];
    require_map(wf, f);
    check_keys(wf, f,
               {"name", "position", "axis", "area", "lift_slope", "max_deflection",
                "max_deflection_deg", "time_constant"});
    const MapReader r{wf, f};
    FinParams p;
    if (!f["name"]) fail_missing(wf, f, "name", "a name for the fin (e.g. rudder) " + kSee);
    p.name = text_value(wf.child("name"), f["name"]);
    for (const FinParams& other : out)
      if (other.name == p.name)
        fail(wf.child("name"), f["name"], "a name no other fin has (it names the log columns)");
    p.position = r.vec3("position", "the fin's position from the CO, [x, y, z] in m");
    p.axis = r.vec3("axis", "the hinge axis, a unit vector [x, y, z] perpendicular to x");
    p.area = r.get("area", kPositive, "the fin's area in m^2 (> 0)");
    p.lift_slope = r.get("lift_slope", kPositive, "C_L,delta in 1/rad (> 0)");
    p.max_deflection = max_deflection(r);
    p.time_constant = r.get("time_constant", kPositive, "a time constant in s (> 0)");
    try {
      (void)Fin(p, rho);
    } catch (const std::invalid_argument& e) {
      // "fin 'name': <field> = <value>: expected ...": blame the field's key when it has one
      const std::string what = e.what();
      const size_t from = what.find("': ") + 3, to = what.find(" = ", from);
      const std::string field = what.substr(from, to == std::string::npos ? 0 : to - from);
      if (!field.empty() && f[field]) fail(wf.child(field), f[field], what);
      fail(wf, f, what);
    }
    out.push_back(p);
  }
  return out;
}

std::optional<PropellerParams> propeller(const Where& w, const YAML::Node& node, double rho) {
  if (!node) return std::nullopt;
  require_map(w, node);
  check_keys(w, node,
             {"diameter", "kt0", "kt_max", "kt_slope", "kq0", "kq_max", "kq_slope", "j_max",
              "wake_fraction", "thrust_deduction", "roll_moment_factor", "max_rpm",
              "time_constant"});
  const MapReader r{w, node};
  PropellerParams p;
  p.diameter = r.get("diameter", kPositive, "the propeller's diameter in m (> 0)");
  p.kt0 = r.get("kt0", kPositive, "K_T at J = 0 (> 0)");
  p.kq0 = r.get("kq0", kNonNegative, "K_Q at J = 0 (>= 0)");
  // The slopes: given, or from the coefficients at J = j_max (PVS's form).
  const bool by_point = node["kt_max"] || node["kq_max"] || node["j_max"];
  if (by_point && (node["kt_slope"] || node["kq_slope"]))
    fail(w.child(node["kt_slope"] ? "kt_slope" : "kq_slope"),
         node[node["kt_slope"] ? "kt_slope" : "kq_slope"],
         "either the slopes kt_slope, kq_slope or the point kt_max, kq_max at j_max, not both");
  if (by_point) {
    const double j_max = r.get("j_max", kPositive, "the advance number of kt_max, kq_max (> 0)");
    p.kt_slope = (r.get("kt_max", kAny, "K_T at j_max") - p.kt0) / j_max;
    p.kq_slope = (r.get("kq_max", kAny, "K_Q at j_max") - p.kq0) / j_max;
  } else {
    p.kt_slope = r.get("kt_slope", kAny, "dK_T/dJ (or give kt_max, kq_max at j_max)");
    p.kq_slope = r.get("kq_slope", kAny, "dK_Q/dJ (or give kt_max, kq_max at j_max)");
  }
  p.wake_fraction = r.get("wake_fraction", kFraction, "w in [0, 1) (V_a = (1 - w) U)", 0);
  p.thrust_deduction = r.get("thrust_deduction", kFraction, "t in [0, 1) (X = (1 - t) T)", 0);
  p.roll_moment_factor =
      r.get("roll_moment_factor", kAny, "k_K, the share of the torque felt in roll (K = k_K Q)", 1);
  p.max_rpm = r.get("max_rpm", kPositive, "the largest shaft speed in rpm (> 0)");
  p.time_constant = r.get("time_constant", kPositive, "a time constant in s (> 0)");
  try {
    (void)Propeller(p, rho);
  } catch (const std::invalid_argument& e) {
    fail(w, node, e.what());
  }
  return p;
}

}  // namespace

bool is_auv_vehicle(const YAML::Node& root) { return root.IsMap() && root["hull"]; }

VehicleParameters auv_vehicle_from_node(const YAML::Node& root, const std::string& origin) {
  const Where w{origin, ""};
  check_keys(w, root, {"name", "source", "dofs", "rho", "g", "hull", "fins", "propeller"});
  if (root["dofs"] && !(vehicle_dof_set(root, origin) == DofSet::all()))
    fail(w.child("dofs"), root["dofs"],
         "[x, y, z, phi, theta, psi]: a vehicle with a hull moves in all six DOFs");
  const MapReader r{w, root};
  const double rho = r.get("rho", kPositive, "the water density in kg/m^3 (> 0)", 1026);
  const double g = r.get("g", kPositive, "the acceleration of gravity in m/s^2 (> 0)", 9.81);
  const TorpedoHullParams h = hull(w.child("hull"), root["hull"], rho, g);
  const std::string name = root["name"] ? text_value(w.child("name"), root["name"])
                                        : std::filesystem::path(origin).stem().string();
  const std::string source = root["source"] ? text_value(w.child("source"), root["source"]) : "";
  VehicleParameters p = TorpedoHull(h).vehicle_parameters(name, source);
  p.hull = h;
  p.fins = fins(w.child("fins"), root["fins"], rho);
  p.propeller = propeller(w.child("propeller"), root["propeller"], rho);
  if (static_cast<int>(p.fins.size()) + (p.propeller ? 1 : 0) > kMaxAuvActuators)
    fail(w.child("fins"), root["fins"],
         fmt::format("at most {} fins and propellers", kMaxAuvActuators));
  return p;
}

}  // namespace uuvtrack
