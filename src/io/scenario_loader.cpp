#include "uuvtrack/io/scenario_loader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include "io/auv_control_loader.h"
#include "io/auv_reference_loader.h"
#include "io/navigation_yaml.h"
#include "io/plant_yaml.h"
#include "uuvtrack/io/trajectory_loader.h"
#include "io/vehicle_loader.h"
#include "io/simulation_checks.h"
#include "io/thruster_reach.h"
#include "uuvtrack/io/input_file.h"
#include "uuvtrack/control/autopilot_registry.h"
#include "uuvtrack/core/names.h"
#include "uuvtrack/simulation/simulation.h"
#include "io/value_checks.h"
#include "io/yaml_checks.h"
#include "io/yaml_reading.h"
#include "io/read_input.h"

namespace uuvtrack {

namespace {

using namespace yaml_reading;

/// A per-DOF gain: one number for every DOF of the set, or a list of one per DOF.
Vec6 gain(const Where& w, const YAML::Node& node, DofSet dofs, const Check& ok,
          const std::string& expected) {
  if (node.IsSequence()) {
    if (static_cast<int>(node.size()) != dofs.size())
      fail(w, node,
           fmt::format("a list of {} gains ({}), each {}", dofs.size(), dof_list(dofs), expected));
    return dof_vector(w, node, dofs, ok, expected);
  }
  return Vec6::Constant(
      checked_number(w, node, ok, fmt::format("{} (or a list of {})", expected, dofs.size())));
}

/// Reads an optional per-DOF gain into `out`; absent keeps the default.
void optional_gain(const Where& parent, const YAML::Node& node, const std::string& name,
                   DofSet dofs, Vec6& out, const Check& ok, const std::string& expected) {
  if (node[name]) out = gain(parent.child(name), node[name], dofs, ok, expected);
}

std::string scalar_text(const YAML::Node& node) { return node.IsScalar() ? node.Scalar() : ""; }

// ---- signals ---------------------------------------------------------------------------

SignalTerm periodic_term(const Where& w, const YAML::Node& node, bool squared) {
  check_keys(w, node, {"a", "w", "phi"});
  if (!node["a"]) fail_missing(w, node, "a", "the amplitude");
  if (!node["w"]) fail_missing(w, node, "w", "the angular frequency in rad/s, e.g. 0.2*pi");
  const double a = number(w.child("a"), node["a"]);
  const double omega = number(w.child("w"), node["w"]);
  const double phi = node["phi"] ? number(w.child("phi"), node["phi"]) : 0.0;
  const std::string phi_text = node["phi"] ? scalar_text(node["phi"]) : "0";
  return squared
             ? cos2_term(a, omega, phi, scalar_text(node["a"]), scalar_text(node["w"]), phi_text)
             : cos_term(a, omega, phi, scalar_text(node["a"]), scalar_text(node["w"]), phi_text);
}

SignalTerm expression(const Where& w, const YAML::Node& node) {
  if (!node.IsScalar()) fail(w, node, "an expression in t, e.g. \"0.3*cos(0.2*pi*t - pi/3)\"");
  try {
    return expression_term(node.Scalar());
  } catch (const std::invalid_argument& e) {
    fail(w, node, fmt::format("an expression in t (muParser says: {})", e.what()));
  }
}

SignalTerm term(const Where& w, const YAML::Node& node) {
  if (node.IsScalar()) {
    // A plain or constant-expression number is a constant; anything else an expression in t.
    try {
      return constant_term(node.as<double>(), node.Scalar());
    } catch (const YAML::Exception&) {
    }
    try {
      return constant_term(evaluate_constant(node.Scalar()), node.Scalar());
    } catch (const std::invalid_argument&) {
    }
    return expression(w, node);
  }
  const std::string expected =
      "a number, an expression in t, or one of {constant: a}, {cos: {a, w, phi}}, "
      "{cos2: {a, w, phi}}, {expr: \"...\"}";
  if (!node.IsMap() || node.size() != 1) fail(w, node, expected);
  const std::string kind = key_name(w, node.begin()->first);
  const YAML::Node body = node.begin()->second;
  const Where wk = w.child(kind);
  if (kind == "constant") return constant_term(number(wk, body), scalar_text(body));
  if (kind == "cos") return periodic_term(wk, body, false);
  if (kind == "cos2") return periodic_term(wk, body, true);
  if (kind == "expr") return expression(wk, body);
  fail(w, node, expected);
}

Signal signal(const Where& w, const YAML::Node& node) {
  std::vector<SignalTerm> terms;
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) terms.push_back(term(w.index(i), node[i]));
  } else {
    terms.push_back(term(w, node));
  }
  for (const SignalTerm& t : terms)
    if (!std::isfinite(t(0.0))) fail(w, node, "a signal that is finite at t = 0");
  return Signal(std::move(terms));
}

VectorSignal vector_signal(const Where& w, const YAML::Node& node, DofSet dofs) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != dofs.size())
    fail(w, node, fmt::format("a list of {} signals ({})", dofs.size(), dof_list(dofs)));
  std::array<Signal, kMaxDofs> c;
  for (int k = 0; k < dofs.size(); ++k)
    c[static_cast<size_t>(dofs[k])] =
        signal(w.index(static_cast<size_t>(k)), node[static_cast<size_t>(k)]);
  return VectorSignal(std::move(c));
}

// ---- sections --------------------------------------------------------------------------

SimulationOptions simulation_options(const Where& w, const YAML::Node& node) {
  SimulationOptions o;
  if (!node) return o;  // the spec's defaults, on purpose
  check_keys(w, node,
             {"horizon", "plant_step", "control_period", "log_decimation", "settling_time"});
  if (node["horizon"])
    o.horizon_s =
        checked_number(w.child("horizon"), node["horizon"], kPositive, "a positive time in s");
  if (node["plant_step"])
    o.plant_step_s = checked_number(w.child("plant_step"), node["plant_step"], kPositive,
                                    "a positive step in s");
  if (node["control_period"])
    o.control_period_s = checked_number(w.child("control_period"), node["control_period"],
                                        kPositive, "a positive period in s");
  if (node["log_decimation"])
    o.log_decimation = log_decimation(w.child("log_decimation"), node["log_decimation"]);
  if (node["settling_time"])
    o.settling_time_s = checked_number(w.child("settling_time"), node["settling_time"],
                                       kNonNegative, "a time >= 0 in s");
  check_steps(w, node, o);  // simulation_checks.h: exact counts, sane bounds
  return o;
}

InitialState initial_state(const Where& w, const YAML::Node& node, DofSet dofs,
                           bool model_reference) {
  const std::string pose = fmt::format("the initial pose [{}] in m, rad", dof_list(dofs));
  if (!node) fail_missing(w, YAML::Node(), "initial", "a map with eta (and nu, eta_d, nu_d)");
  const Where wi = w.child("initial");
  check_keys(wi, node, {"eta", "nu", "eta_d", "nu_d"});
  InitialState s;
  if (!node["eta"]) fail_missing(wi, node, "eta", pose);
  s.eta = dof_vector(wi.child("eta"), node["eta"], dofs);
  if (node["nu"]) s.nu = dof_vector(wi.child("nu"), node["nu"], dofs, kAny, "numbers", true);
  if (model_reference) {
    if (!node["eta_d"])
      fail_missing(wi, node, "eta_d", "the initial desired pose of the Eq. 11 reference, m, rad");
    s.eta_d = dof_vector(wi.child("eta_d"), node["eta_d"], dofs);
    if (node["nu_d"])
      s.nu_d = dof_vector(wi.child("nu_d"), node["nu_d"], dofs, kAny, "numbers", true);
  } else {
    for (const char* k : {"eta_d", "nu_d"})
      if (node[k])
        fail(wi.child(k), node[k],
             "nothing: a geometric reference gives its own desired pose (eta_d, nu_d are for "
             "the tau_d reference of Eq. 11)");
  }
  for (const auto& [name, eta] : {std::pair{"eta", s.eta}, std::pair{"eta_d", s.eta_d}})
    if (std::abs(eta[kTheta]) >= 89.0 * M_PI / 180.0)
      fail(wi.child(name), node[name], "|theta| below 89 deg (J is singular at 90 deg)");
  return s;
}

Disturbance disturbance(const Where& w, const YAML::Node& node, DofSet dofs) {
  Disturbance d;
  if (!node) return d;  // no disturbance
  check_keys(w, node, {"delta", "steps"});
  if (node["delta"]) d.delta = vector_signal(w.child("delta"), node["delta"], dofs);
  if (const YAML::Node steps = node["steps"]) {
    const Where ws = w.child("steps");
    if (!steps.IsSequence()) fail(ws, steps, "a list of {start, end, value} windows");
    for (size_t i = 0; i < steps.size(); ++i) {
      const Where wi = ws.index(i);
      const YAML::Node s = steps[i];
      check_keys(wi, s, {"start", "end", "value"});
      for (const char* k : {"start", "end", "value"})
        if (!s[k])
          fail_missing(wi, s, k,
                       fmt::format("start and end in s, value a list of {}", dofs.size()));
      StepWindow step;
      step.start_s =
          checked_number(wi.child("start"), s["start"], kNonNegative, "a time >= 0 in s");
      step.end_s = number(wi.child("end"), s["end"]);
      if (step.end_s <= step.start_s) fail(wi.child("end"), s["end"], "a time after start");
      step.value = dof_vector(wi.child("value"), s["value"], dofs);
      d.steps.push_back(step);
    }
  }
  return d;
}

/// Reads one gain section of a controller's body (absent or null: the defaults stay) into
/// `values`, each gain checked by its registry rule.
void gain_section(const Where& w, const YAML::Node& node, DofSet dofs,
                  const GainSectionSpec& section, GainValues& values) {
  if (!node || node.IsNull()) return;
  require_map(w, node);  // a scalar or a list has no gains: stop before reading any by name
  std::vector<std::string> keys;
  for (const GainSpec& spec : section.gains) keys.push_back(spec.key);
  ErrorList errors;  // each gain is checked on its own: all their errors at once
  errors.check([&] { check_keys(w, node, keys); });
  for (const GainSpec& spec : section.gains)
    errors.check([&] {
      Vec6 v = values.at(section.name, spec.key);
      optional_gain(
          w, node, spec.key, dofs, v, [&spec](double x) { return spec.allows(x); },
          spec.expected_text());
      values.set(section.name, spec.key, v);
    });
  errors.throw_if_any();
}

std::string known_types() {
  std::string list;
  for (const std::string& t : controller_types()) list += (list.empty() ? "" : ", ") + t;
  return list;
}

/// What a controller's body needs from its scenario: the DOF set, the plant (the default
/// model) and where files are read from.
struct ControllerContext {
  const VehicleParameters* plant = nullptr;
  std::filesystem::path base_dir;
  const FileReader* reader = nullptr;
  /// Whether the scenario has a `control:` key (read or not: its own errors are reported).
  bool auv_control = false;
};

/// A vehicle given as a file path (relative to base_dir) or as a map; `file` says which.
VehicleParameters vehicle_at(const Where& w, const YAML::Node& node,
                             const std::filesystem::path& base_dir, const FileReader& reader,
                             std::string& file, std::vector<std::string>* warnings = nullptr);

/// The controller's own model: `model: {vehicle: FILE or map, scale: {mass: 0.8, ...}}`.
void controller_model(const Where& w, const YAML::Node& node, const ControllerContext& ctx,
                      ControllerConfig& c) {
  check_keys(w, node, {"vehicle", "scale"});
  if (node["vehicle"]) {
    std::string file;
    c.model = vehicle_at(w.child("vehicle"), node["vehicle"], ctx.base_dir, *ctx.reader, file);
    c.model_description = "vehicle " + (node["vehicle"].IsScalar() ? file : c.model.name);
    if (!(c.model.dofs == ctx.plant->dofs))
      fail(w.child("vehicle"), node["vehicle"],
           fmt::format("a vehicle with the plant's DOF set [{}] (it has [{}])",
                       dof_list(ctx.plant->dofs), dof_list(c.model.dofs)));
  }
  if (const YAML::Node scale = node["scale"]) {
    const Where ws = w.child("scale");
    check_keys(ws, scale, {"mass", "inertia", "added_mass", "damping", "restoring"});
    ParameterScale f;
    std::string text;
    for (auto [key, factor] :
         {std::pair{"mass", &f.mass}, std::pair{"inertia", &f.inertia},
          std::pair{"added_mass", &f.added_mass}, std::pair{"damping", &f.damping},
          std::pair{"restoring", &f.restoring}})
      if (scale[key]) {
        *factor = checked_number(ws.child(key), scale[key], kPositive, "a positive factor");
        text += fmt::format("{}{} x{}", text.empty() ? "" : ", ", key, *factor);
      }
    c.model = scale_parameters(c.model, f);
    c.model_description += " scaled (" + (text.empty() ? "no factor" : text) + ")";
    const VehicleModel check(c.model);  // a scaled M must stay positive definite
    (void)check;
  }
}

/// One controller: `name` (written at `name_node`, which may be undefined) with the body
/// `body` (a map, or null for the defaults of the type `name`), at `wc`.
ControllerConfig controller_config(const Where& wc, const std::string& name,
                                   const YAML::Node& name_node, const YAML::Node& body,
                                   const ControllerContext& ctx) {
  const DofSet dofs = ctx.plant->dofs;
  ControllerConfig c;
  c.name = name;
  c.type = name;
  c.model = *ctx.plant;
  const bool has_body = body.IsDefined() && !body.IsNull();
  if (has_body) {
    require_map(wc, body);
    if (body["type"]) c.type = text_value(wc.child("type"), body["type"]);
  }
  const YAML::Node type_at = (has_body && body["type"]) ? body["type"] : name_node;
  const AutopilotType* autopilot = find_autopilot_type(c.type);
  const bool auv_force = ctx.plant->hull && !autopilot && is_controller_type(c.type) &&
                         ctx.auv_control;
  if (auv_force && has_body && body["model"])
    fail(wc.child("model"), body["model"],
         "no `model:` for a force controller on a torpedo AUV: its model is the vehicle's hull "
         "reduced to the control DOFs (docs/auv.md)");
  if (ctx.plant->hull && !autopilot && !auv_force) {
    const std::string what =
        is_controller_type(c.type) ? "a full-pose controller" : "an unknown controller";
    throw InputError(fmt::format(
        "{}: key '{}': {} '{}' on the torpedo AUV '{}': its rudder, stern planes and propeller "
        "reach only x (the propeller), theta (the stern planes) and psi (the rudder); y, z and "
        "phi are unreachable by a force (y and z are reached through guidance, phi not at all): "
        "expected an autopilot: {}, or a force controller on the DOFs the actuators reach, "
        "given by the scenario's control: {{dofs: [x, theta, psi]}}",
        location(wc, type_at), wc.key.empty() ? "type" : wc.key, what, c.type,
        ctx.plant->name, autopilot_type_list()));
  }
  if (!ctx.plant->hull && autopilot)
    throw InputError(fmt::format(
        "{}: key '{}': the autopilot '{}' commands a torpedo AUV's fins and propeller, and "
        "vehicle '{}' has none (no hull): expected one of: {}",
        location(wc, type_at), wc.key.empty() ? "type" : wc.key, c.type, ctx.plant->name,
        known_types()));
  if (!autopilot && !is_controller_type(c.type)) {
    const YAML::Node& at = type_at;
    throw InputError(fmt::format("{}: key '{}': unknown controller '{}': expected one of: {}",
                                 location(wc, at), wc.key.empty() ? "type" : wc.key, c.type,
                                 known_types()));
  }
  const ControllerType& type = autopilot ? autopilot->spec : *find_controller_type(c.type);
  c.gains = type.defaults();
  if (has_body) {
    std::vector<std::string> allowed{"type"};
    for (const GainSectionSpec& section : type.sections) allowed.push_back(section.name);
    allowed.push_back("model");
    check_keys(wc, body, allowed);
    for (const GainSectionSpec& section : type.sections) {
      const Where ws = wc.child(section.name);
      const YAML::Node node = body[section.name];
      gain_section(ws, node, dofs, section, c.gains);
      // A rule between gains (NTSMC's q/p), reported at its key once its section is read.
      if (!type.check) continue;
      if (const std::optional<GainIssue> issue = type.check(c.gains, dofs)) {
        const YAML::Node section_node = body[issue->section];
        const YAML::Node at = section_node && section_node.IsMap() && section_node[issue->key]
                                  ? section_node[issue->key]
                                  : (section_node && !section_node.IsNull() ? section_node : body);
        fail(wc.child(issue->section).child(issue->key), at, issue->expected);
      }
    }
    if (body["model"]) controller_model(wc.child("model"), body["model"], ctx, c);
  }
  return c;
}

/// A name that becomes a file name or a line of a file (names.h): an InputError naming the
/// key otherwise. `what` says what it names, e.g. "controller name".
std::string identifier(const Where& w, const YAML::Node& node, const std::string& name,
                       const std::string& what) {
  if (!is_identifier(name))
    throw InputError(fmt::format("{}: key '{}': {} {}: expected {}", location(w, node), w.key, what,
                                 quoted_for_message(name), kIdentifierRule));
  return name;
}

/// The scenario's name: its `name:`, else the file's stem when that is a valid name, else
/// "scenario" (text and dicts from Python are "<string>", "<dict>").
std::string scenario_name(const Where& w, const YAML::Node& root, const std::string& origin) {
  if (root["name"])
    return identifier(w.child("name"), root["name"], text_value(w.child("name"), root["name"]),
                      "scenario name");
  const std::string stem = std::filesystem::path(origin).stem().string();
  return is_identifier(stem) ? stem : "scenario";
}

std::vector<ControllerConfig> controllers(const Where& w, const YAML::Node& node,
                                          const ControllerContext& ctx) {
  if (!node)
    fail_missing(Where{w.file, ""}, YAML::Node(), "controllers",
                 "a map of controllers to compare, e.g. fdo-ntsmc, ntsmc, bsmc");
  if (!node.IsMap() || node.size() == 0) fail(w, node, "a map of controller names to their gains");
  std::vector<ControllerConfig> out;
  ErrorList errors;  // each controller's errors, then the next one's
  for (const auto& item : node)
    errors.check([&] {
      const std::string name =
          identifier(w, item.first, key_name(w, item.first), "controller name");
      out.push_back(controller_config(w.child(name), name, item.first, item.second, ctx));
    });
  errors.throw_if_any();
  return out;
}


/// The trap of issue 21: controllers asked for DOFs that the vehicle's thrusters cannot reach
/// (one stern thruster under an [x, y, z, psi] controller) would run with the allocation
/// infeasible in every period. An InputError at `controllers` naming those DOFs and what would
/// reach them. The controllers close the vehicle's DOF set (thruster_reach.h: the check).
void check_thrusters_reach(const Where& w, const YAML::Node& root, const Scenario& s) {
  const std::vector<int> unreachable = unreachable_dofs(s.vehicle.thrusters, s.vehicle.dofs);
  if (unreachable.empty()) return;
  const auto names = [](const std::vector<int>& dofs) {
    std::string out;
    for (int i : dofs) out += (out.empty() ? "" : ", ") + std::string(kPoseNames[static_cast<size_t>(i)]);
    return out.empty() ? std::string("none") : out;
  };
  const std::vector<int> pushed = pushed_dofs(s.vehicle.thrusters, s.vehicle.dofs);
  const YAML::Node at = root["controllers"] ? root["controllers"] : root;
  throw InputError(fmt::format(
      "{}: key 'controllers': the controllers close the DOFs [{}] (the vehicle's DOF set), but "
      "the {} thruster(s) of vehicle '{}' ({}) cannot reach {}: their configuration matrix, on "
      "those DOFs, does not produce a generalized force in {} alone (its thrusters act in: {}). "
      "Expected thrusters whose forces or moments reach {} (a thruster with a direction or lever "
      "arm in them), or a vehicle whose `dofs:` list leaves them out",
      location(w.child("controllers"), at), dof_list(s.vehicle.dofs), s.vehicle.thrusters.size(),
      s.vehicle.name, s.vehicle_file, names(unreachable),
      unreachable.size() == 1 ? "that DOF" : "each of them", names(pushed), names(unreachable)));
}

YAML::Node parse_yaml(const std::string& text, const std::string& origin) {
  YAML::Node root = parse_yaml_node(text, origin);
  if (!root.IsMap())
    throw InputError(fmt::format("{}: expected a YAML map of keys at the top level, got {}", origin,
                                 root.IsNull() ? "an empty file" : shown(root)));
  return root;
}


VehicleParameters vehicle_at(const Where& w, const YAML::Node& node,
                             const std::filesystem::path& base_dir, const FileReader& reader,
                             std::string& file, std::vector<std::string>* warnings) {
  if (node.IsScalar()) {
    const std::filesystem::path path = (base_dir / node.Scalar()).lexically_normal();
    file = path.string();
    try {
      return vehicle_from_node(parse_yaml(read_input_or_fail(path, reader, "vehicle file"), file), file,
                               warnings);
    } catch (const InputError& e) {
      throw InputError(each_line_with(e.what(), fmt::format(" (vehicle of {})", location(w, node))));
    }
  }
  if (node.IsMap()) {
    file = w.file;
    return vehicle_from_node(node, w.file, warnings);
  }
  fail(w, node, "a vehicle file path, or a map of its parameters");
}

}  // namespace

std::vector<ControllerGainSection> controller_gain_sections(const std::string& type) {
  std::vector<ControllerGainSection> out;
  const ControllerType* t = find_controller_type(type);
  if (!t) return out;
  for (const GainSectionSpec& section : t->sections) {
    ControllerGainSection s{section.name, {}};
    for (const GainSpec& spec : section.gains) s.keys.push_back(spec.key);
    out.push_back(std::move(s));
  }
  return out;
}

ControllerConfig load_controller_config_text(const std::string& name, const std::string& text,
                                             const std::string& origin,
                                             const VehicleParameters& plant) {
  const YAML::Node body = parse_yaml_node(text, origin);
  if (!body.IsNull() && !body.IsMap())
    throw InputError(fmt::format("{}: expected a map of keys (type, gain sections), got {}", origin,
                                 shown(body)));
  // Line numbers say nothing in a one-line text (a JSON object made by a program).
  const size_t last = text.find_last_not_of(" \t\r\n");
  const bool lines = last != std::string::npos && text.find('\n') < last;
  const FileReader reader = read_text_file;
  const ControllerContext ctx{&plant, std::filesystem::current_path(), &reader};
  return controller_config(Where{origin, "", lines}, name, YAML::Node(), body, ctx);
}

std::optional<std::string> read_text_file(const std::filesystem::path& path) {
  return read_regular_file(path, "file");
}

VehicleParameters load_vehicle_text(const std::string& text, const std::string& origin,
                                    std::vector<std::string>* warnings) {
  return vehicle_from_node(parse_yaml(text, origin), origin, warnings);
}

VehicleParameters load_vehicle_file(const std::filesystem::path& path,
                                    std::vector<std::string>* warnings) {
  return load_vehicle_text(read_input_or_fail(path, read_text_file, "vehicle file"), path.string(),
                           warnings);
}

namespace {

/// The sections a torpedo AUV's loop (auv_loop.h) does not have: refused, not ignored.
void refuse_for_torpedo_auv(const Where& w, const YAML::Node& root, const VehicleParameters& v) {
  const auto refuse = [&](const YAML::Node& node, const Where& at, const char* what) {
    if (node && !node.IsNull())
      fail(at, node,
           fmt::format("no {} on the torpedo AUV '{}': its loop (docs/auv.md) has none yet", what,
                       v.name));
  };
  refuse(root["disturbance"], w.child("disturbance"), "disturbance delta(t)");
  refuse(root["actuator"], w.child("actuator"), "actuator section (its fins and propeller have "
         "their own limits and time constants)");
  refuse(root["estimator"], w.child("estimator"), "estimator");
  if (const YAML::Node e = root["environment"]; e && e.IsMap())
    refuse(e["waves"], w.child("environment").child("waves"), "waves");
  if (const YAML::Node e = root["sensors"]; e && e.IsMap())
    for (const char* key : {"imu", "dvl", "depth", "compass", "usbl"})
      refuse(e[key], w.child("sensors").child(key), "navigation sensor");
}

/// A scenario from its checked top-level map; `text` is its YAML (the source_text).
Scenario scenario_from_root(const YAML::Node& root, const std::string& text,
                            const std::string& origin, const std::filesystem::path& base_dir,
                            const FileReader& reader, bool lines) {
  const Where w{origin, "", lines};
  // The sections are read one by one, each one's errors kept (ErrorList) and reported
  // together; a section that needs another (the vehicle's DOF set, the control period) is read
  // only when that one was, and the checks across sections only when all were.
  ErrorList errors;
  errors.check([&] {
    check_keys(w, root,
               {"name", "description", "vehicle", "simulation", "initial", "reference",
                "disturbance", "actuator", "environment", "sensors", "estimator", "seed",
                "controllers", "control"});
  });
  Scenario s;
  s.file = origin;
  s.source_text = text;
  errors.check([&] { s.name = scenario_name(w, root, origin); });
  errors.check([&] {
    s.description =
        root["description"] ? text_value(w.child("description"), root["description"]) : "";
  });

  const YAML::Node vehicle = root["vehicle"];
  const bool vehicle_read = errors.check([&] {
    if (!vehicle)
      fail_missing(w, root, "vehicle", "a vehicle file path, or a map of its parameters");
    s.vehicle =
        vehicle_at(w.child("vehicle"), vehicle, base_dir, reader, s.vehicle_file, &s.warnings);
  });
  if (!vehicle_read) errors.throw_if_any();  // every section below needs its DOF set
  const DofSet dofs = s.vehicle.dofs;

  const bool simulation_read = errors.check(
      [&] { s.simulation = simulation_options(w.child("simulation"), root["simulation"]); });

  const YAML::Node reference = root["reference"];
  const Where wr = w.child("reference");
  const bool reference_read = errors.check([&] {
    if (s.vehicle.hull) {
      // A torpedo AUV follows a setpoint or a path (auv_reference_loader.h); its sections that a
      // force-driven vehicle has and its loop does not are refused (docs/auv.md).
      s.reference.auv = auv_reference(wr, reference);
      refuse_for_torpedo_auv(w, root, s.vehicle);
      return;
    }
    if (!reference)
      fail_missing(w, root, "reference", "a map with tau_d (the input of Eq. 11), or a trajectory");
    s.reference.trajectory = load_trajectory(wr, reference, base_dir, reader);
    if (!s.reference.trajectory) {
      check_keys(wr, reference, {"tau_d", "vehicle"});
      if (!reference["tau_d"])
        fail_missing(wr, reference, "tau_d",
                     fmt::format("a list of {} signals (N, N m): {}, or a trajectory (circle, "
                                 "helix, lemniscate, waypoints, csv)",
                                 dofs.size(), dof_list(dofs)));
      s.reference.tau_d = vector_signal(wr.child("tau_d"), reference["tau_d"], dofs);
    }
  });
  s.reference.model = s.vehicle;
  s.reference.model_file = s.vehicle_file;
  errors.check([&] {
    if (s.vehicle.hull || !reference || !reference.IsMap() || !reference["vehicle"]) return;
    s.reference.model = vehicle_at(wr.child("vehicle"), reference["vehicle"], base_dir, reader,
                                   s.reference.model_file, &s.warnings);
    if (!(s.reference.model.dofs == dofs))
      fail(wr.child("vehicle"), reference["vehicle"],
           fmt::format("a vehicle with the plant's DOF set [{}]", dof_list(dofs)));
  });
  if (reference_read)
    errors.check([&] {
      s.initial = initial_state(w, root["initial"], dofs,
                                s.reference.trajectory == nullptr && !s.reference.auv);
    });

  errors.check(
      [&] { s.disturbance = disturbance(w.child("disturbance"), root["disturbance"], dofs); });
  const double period = s.simulation.control_period_s;
  errors.check([&] {
    s.environment = plant_yaml::environment(w.child("environment"), root["environment"]);
  });
  if (simulation_read) {  // the actuator's and the sensors' timing are counted in periods
    errors.check([&] {
      const ActuatorParams actuator =
          plant_yaml::actuator(w.child("actuator"), root["actuator"], period, dofs);
      s.tau_max = actuator.tau_max ? actuator.tau_max : s.vehicle.tau_max;
      s.actuator_delay = actuator.delay;
    });
    errors.check([&] {
      s.sensors = plant_yaml::sensors(w.child("sensors"), root["sensors"], period, true);
      s.navigation = navigation_yaml::sensors(w.child("sensors"), root["sensors"], period,
                                              s.simulation.horizon_s);
      s.estimator = navigation_yaml::estimator(w, root, s.navigation);
    });
  }
  errors.check([&] {
    if (!root["seed"]) return;
    const double seed = checked_number(
        w.child("seed"), root["seed"],
        [](double v) { return v >= 0 && v == std::floor(v) && v < 9007199254740992.0; },
        "a whole number >= 0 (the seed of every random process of the run)");
    s.seed = static_cast<std::uint64_t>(seed);
  });
  errors.check([&] {
    const YAML::Node control = root["control"];
    if (!control) return;
    if (!s.vehicle.hull)
      fail(w.child("control"), control,
           "no `control:` for a vehicle without a hull: a thruster vehicle's controllers close "
           "its `dofs:` (the vehicle file's); `control: {dofs: [...]}` is a torpedo AUV's");
    s.auv_control = auv_control(w.child("control"), control, s.vehicle,
                                s.reference.auv ? &*s.reference.auv : nullptr);
  });
  const ControllerContext ctx{&s.vehicle, base_dir, &reader, root["control"].IsDefined()};
  errors.check([&] { s.controllers = controllers(w.child("controllers"), root["controllers"], ctx); });
  errors.check([&] { check_thrusters_reach(w, root, s); });
  errors.throw_if_any();  // the checks below look across the sections

  // A delay longer than the run delivers nothing in it, and would hold its samples for nothing.
  const double run_periods = std::ceil(s.simulation.horizon_s / period - 1e-9);
  const auto delay_within_horizon = [&](const Where& wd, const YAML::Node& node, int periods) {
    if (node && periods > run_periods)
      fail(wd, node,
           fmt::format("a delay of at most the horizon ({} s): a longer one delivers nothing "
                       "during the run and holds {} samples ({:.3g} MB)",
                       s.simulation.horizon_s, periods, periods * 48.0 / 1e6));
  };
  if (const YAML::Node a = root["actuator"]; a && a.IsMap())
    delay_within_horizon(w.child("actuator").child("delay"), a["delay"], s.actuator_delay);
  if (const YAML::Node sensors = root["sensors"]; sensors && sensors.IsMap())
    for (const auto& [name, m] : {std::pair{"pose", &s.sensors.pose},
                                  std::pair{"velocity", &s.sensors.velocity}})
      if (const YAML::Node channel = sensors[name]; channel && channel.IsMap())
        delay_within_horizon(w.child("sensors").child(name).child("delay"), channel["delay"],
                             m->delay);
  check_log_memory(w.child("simulation"), root["simulation"], s.simulation, s.controllers.size(),
                   sizeof(LogRow));
  check_magnitudes(w, root, s);  // value_checks.h: nothing that overflows the model
  return s;
}

}  // namespace

Scenario load_scenario_text(const std::string& text, const std::string& origin,
                            const std::filesystem::path& base_dir, const FileReader& reader) {
  return scenario_from_root(parse_yaml(text, origin), text, origin, base_dir, reader, true);
}

Scenario load_scenario_node(const YAML::Node& root, const std::string& text,
                            const std::string& origin, const std::filesystem::path& base_dir,
                            const FileReader& reader) {
  check_document(root, origin, false);
  if (!root.IsMap())
    throw InputError(fmt::format("{}: expected a YAML map of keys at the top level, got {}", origin,
                                 root.IsNull() ? "nothing" : shown(root)));
  return scenario_from_root(root, text, origin, base_dir, reader, false);
}

Scenario load_scenario_file(const std::filesystem::path& path) {
  return load_scenario_text(read_input_or_fail(path, read_text_file, "scenario file"), path.string(),
                            path.parent_path());
}

std::string detect_file_kind(const std::filesystem::path& path) {
  const YAML::Node root = parse_yaml(read_input_or_fail(path, read_text_file, "file"), path.string());
  if (root["scenario"]) return "study";  // a scenario has no such key; a study names one
  if (root["controllers"] || root["reference"] || root["initial"]) return "scenario";
  if (root["m"] || root["X_udot"] || root["W"] || root["hull"]) return "vehicle";
  throw InputError(fmt::format(
      "{}: neither a scenario (keys controllers, reference, initial), a study (key scenario) "
      "nor a vehicle file (keys m, I_y, X_udot, ..., or hull)",
      path.string()));
}

}  // namespace uuvtrack
