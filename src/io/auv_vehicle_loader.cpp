#include "io/auv_vehicle_loader.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "io/vehicle_loader.h"
#include "io/yaml_reading.h"
#include "uuvtrack/actuation/fin_fields.h"
#include "uuvtrack/actuation/propeller_fields.h"
#include "uuvtrack/model/auv_plant.h"
#include "uuvtrack/model/torpedo_hull.h"
#include "uuvtrack/model/torpedo_hull_fields.h"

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

const Check& check_of(FieldRule rule) {
  switch (rule) {
    case FieldRule::kPositive: return kPositive;
    case FieldRule::kNonNegative: return kNonNegative;
    case FieldRule::kFraction: return kFraction;
    case FieldRule::kWhole: return kWhole;
    default: return kAny;
  }
}

/// Every text field is read its own way (so read_fields' throw cannot happen).
template <class Params, size_t N>
constexpr bool texts_are_own(const std::array<ParamField<Params>, N>& fields) {
  for (const ParamField<Params>& f : fields)
    if (std::holds_alternative<std::string Params::*>(f.member) && f.rule != FieldRule::kOwn)
      return false;
  return true;
}
static_assert(texts_are_own(kTorpedoHullFields) && texts_are_own(kFinFields) &&
              texts_are_own(kPropellerFields));

/// The loader's "expected ..." of the row with key `key`.
template <class Params, size_t N>
constexpr const char* expected_of(const std::array<ParamField<Params>, N>& fields,
                                  std::string_view key) {
  for (const ParamField<Params>& f : fields)
    if (key == f.key) return f.expected;
  return "";
}

/// What the loader does beside a table's plain rows: the keys a row read its own way takes
/// (by default its own key), and what runs after a row: the reading of a row read its own way,
/// or a check against the rows before it. Both by the row's key.
struct OwnReading {
  std::map<std::string, std::vector<std::string>, std::less<>> keys;
  std::map<std::string, std::function<void()>, std::less<>> after;
};

/// Reads the map r.node into `out` as `fields` say, row by row in the table's order (the order
/// of the messages): first the keys it may have (an unknown one is named with the list), then
/// each plain row by its rule, then the row's `after`.
template <class Params, size_t N>
void read_fields(const MapReader& r, Params& out, const std::array<ParamField<Params>, N>& fields,
                 const OwnReading& own) {
  require_map(r.w, r.node);
  std::vector<std::string> keys;
  for (const ParamField<Params>& f : fields) {
    const auto given = own.keys.find(f.key);
    if (given == own.keys.end())
      keys.emplace_back(f.key);
    else
      keys.insert(keys.end(), given->second.begin(), given->second.end());
  }
  check_keys(r.w, r.node, keys);
  for (const ParamField<Params>& f : fields) {
    if (f.rule != FieldRule::kOwn)
      std::visit(
          [&](auto member) {
            using T = std::remove_reference_t<decltype(out.*member)>;
            if constexpr (std::is_same_v<T, Vec3>) {
              out.*member = r.vec3(f.key, f.expected);
            } else if constexpr (std::is_same_v<T, bool>) {
              out.*member = r.flag(f.key, f.fallback != 0);
            } else if constexpr (std::is_arithmetic_v<T>) {
              const Check& ok = check_of(f.rule);
              out.*member = static_cast<T>(f.optional ? r.get(f.key, ok, f.expected, f.fallback)
                                                      : r.get(f.key, ok, f.expected));
            } else {
              throw std::logic_error(std::string("a text field read by rule: ") + f.key);
            }
          },
          f.member);
    const auto then = own.after.find(f.key);
    if (then != own.after.end()) then->second();
  }
}

TorpedoHullParams hull(const Where& w, const YAML::Node& node, double rho, double g) {
  const MapReader r{w, node};
  TorpedoHullParams h;
  h.rho = rho;
  h.g = g;
  OwnReading own;
  own.after["diameter"] = [&] {
    if (!(h.diameter < h.length))
      fail(w.child("diameter"), node["diameter"],
           fmt::format("a diameter below the length ({} m): the hull is a prolate spheroid",
                       h.length));
  };
  own.after["r_B"] = [&] {
    if (!(h.r_G[2] > h.r_B[2]))
      fail(w.child("r_G"), node["r_G"],
           fmt::format("a CG below the CB (z_G > z_B = {} m): the roll and pitch frequencies "
                       "sqrt(W (z_G - z_B) / M) need it",
                       h.r_B[2]));
  };
  read_fields(r, h, kTorpedoHullFields, own);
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
    const MapReader r{wf, f};
    FinParams p;
    OwnReading own;
    own.after["name"] = [&] {
      if (!f["name"])
        fail_missing(wf, f, "name", std::string(expected_of(kFinFields, "name")) + " " + kSee);
      p.name = text_value(wf.child("name"), f["name"]);
      for (const FinParams& other : out)
        if (other.name == p.name)
          fail(wf.child("name"), f["name"], "a name no other fin has (it names the log columns)");
    };
    own.keys["max_deflection"] = {"max_deflection", "max_deflection_deg"};
    own.after["max_deflection"] = [&] { p.max_deflection = max_deflection(r); };
    read_fields(r, p, kFinFields, own);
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
  const MapReader r{w, node};
  PropellerParams p;
  OwnReading own;
  own.keys["kt_slope"] = {"kt_max", "kt_slope"};
  own.keys["kq_slope"] = {"kq_max", "kq_slope", "j_max"};
  // The slopes, after kq0: given, or from the coefficients at J = j_max (PVS's form).
  own.after["kq_slope"] = [&] {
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
      p.kt_slope = r.get("kt_slope", kAny, expected_of(kPropellerFields, "kt_slope"));
      p.kq_slope = r.get("kq_slope", kAny, expected_of(kPropellerFields, "kq_slope"));
    }
  };
  read_fields(r, p, kPropellerFields, own);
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
