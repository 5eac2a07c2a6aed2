#include "uuvtrack/io/results_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <chrono>
#include <ctime>
#include <nlohmann/json.hpp>
#include <limits>
#include <string_view>
#include <variant>
#include <array>

#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/simulation/scalar_metrics.h"
#include "uuvtrack/model/vehicle_model.h"
#include "uuvtrack/io/atomic_file.h"
#include "uuvtrack/core/input_error.h"
#include "uuvtrack/core/names.h"
#include "uuvtrack/io/output_folder.h"
#include "uuvtrack/core/version.h"
#include "uuvtrack/environment/waves.h"

namespace uuvtrack {

namespace {

using nlohmann::ordered_json;

/// The components of v on the DOF set, in order.
ordered_json to_json(const Vec6& v, DofSet dofs) {
  ordered_json a = ordered_json::array();
  for (int i : dofs) a.push_back(v[i]);
  return a;
}

ordered_json to_json(const Vec3& v) { return ordered_json{v[0], v[1], v[2]}; }

template <int N>
ordered_json to_json(const Eigen::Matrix<double, N, N>& m) {
  ordered_json rows = ordered_json::array();
  for (int r = 0; r < N; ++r) {
    ordered_json row = ordered_json::array();
    for (int c = 0; c < N; ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

ordered_json strings(const std::array<std::string, kMaxDofs>& s, DofSet dofs) {
  ordered_json a = ordered_json::array();
  for (int i : dofs) a.push_back(s[static_cast<size_t>(i)]);
  return a;
}

ordered_json dof_names_json(DofSet dofs) {
  ordered_json a = ordered_json::array();
  for (int i : dofs) a.push_back(std::string(kPoseNames[static_cast<size_t>(i)]));
  return a;
}

/// One vehicle parameter as metrics.json writes it: a number, a list, or a list of rows.
ordered_json field_json(double v) { return v; }
ordered_json field_json(const Vec3& v) { return to_json(v); }
ordered_json field_json(const Vec6& v) { return to_json(v, DofSet::all()); }
ordered_json field_json(const Mat3& m) { return to_json<3>(m); }
ordered_json field_json(const Mat6& m) { return to_json<6>(m); }

ordered_json vehicle_json(const VehicleParameters& p) {
  ordered_json out{{"dofs", dof_names_json(p.dofs)}};
  for (const VehicleField& f : kVehicleFields)
    out[f.name] = std::visit([&p](auto member) { return field_json(p.*member); }, f.member);
  return out;
}

/// The gains by section and key, in the registry's order.
ordered_json gains_json(const ControllerConfig& c, DofSet dofs) {
  ordered_json g;
  const ControllerType* type = find_controller_type(c.type);
  if (!type) return g;
  for (const GainSectionSpec& section : type->sections)
    for (const GainSpec& spec : section.gains)
      g[section.name][spec.key] =
          to_json(c.gains.contains(section.name, spec.key) ? c.gains.at(section.name, spec.key)
                                                           : Vec6::Constant(spec.default_value),
                  dofs);
  return g;
}

/// A torpedo AUV's path (its waypoints, guidance and circle of acceptance, for the path
/// figures) or setpoint.
ordered_json auv_reference_json(const AuvReferenceSpec& r) {
  if (const std::optional<PathReference>& p = r.path) {
    ordered_json waypoints = ordered_json::array();
    for (const Vec3& w : p->waypoints) waypoints.push_back(to_json(w));
    const LosParams& g = p->guidance;
    const char* law = p->vertical              ? "alos3d"
                      : g.law == LosLaw::kLos  ? "los"
                      : g.law == LosLaw::kIlos ? "ilos"
                                               : "alos";
    ordered_json guidance{{"kind", law},
                          {"lookahead_m", g.lookahead},
                          {"gain", g.law == LosLaw::kLos ? ordered_json(nullptr) : ordered_json(g.gain)}};
    if (const std::optional<VerticalAlosParams>& v = p->vertical) {
      guidance["vertical_lookahead_m"] = v->lookahead;
      guidance["vertical_gain"] = v->gain;
      guidance["max_estimate_rad"] = v->max_estimate;
    }
    return ordered_json{
        {"kind", "path"},
        {"waypoints", waypoints},
        {"speed_m_s", p->speed},
        {"guidance", guidance},
        {"acceptance_radius_m", g.acceptance_radius},
        {"switching", g.switching == WaypointSwitching::kAlongTrack ? "along_track" : "circle"},
        {"settling_distance_m", p->settling_distance},
        {"leg_settling_distance_m", p->leg_settling_distance}};
  }
  if (!r.setpoint) return ordered_json{{"kind", "none"}};
  const DepthHeadingSetpoint& sp = *r.setpoint;
  return ordered_json{{"kind", "setpoint"},
                      {"depth_m", sp.depth},
                      {"heading_rad", sp.heading},
                      {"rpm", sp.speed ? ordered_json(nullptr) : ordered_json(sp.rpm)},
                      {"speed_m_s", sp.speed ? ordered_json(*sp.speed) : ordered_json(nullptr)}};
}

/// A torpedo AUV's actuators in the CSV's order: the column of each state, its limit and unit
/// (for the fins' and rpm figure).
ordered_json auv_actuators_json(const VehicleParameters& v) {
  const std::vector<std::string> columns = auv_actuator_columns(v);
  ordered_json a = ordered_json::array();
  for (size_t i = 0; i < v.fins.size(); ++i)
    a.push_back({{"name", v.fins[i].name}, {"column", columns[i]},
                 {"max", v.fins[i].max_deflection}, {"unit", "rad"}});
  if (v.propeller)
    a.push_back({{"name", "propeller"}, {"column", "n"}, {"max", v.propeller->max_rpm},
                 {"unit", "rpm"}});
  return a;
}

ordered_json reference_json(const Scenario& s) {
  if (s.reference.auv) return auv_reference_json(*s.reference.auv);
  if (s.reference.trajectory)
    return ordered_json{{"kind", "trajectory"},
                        {"description", s.reference.trajectory->describe()}};
  return ordered_json{{"kind", "tau_d (Eq. 11)"},
                      {"model", s.reference.model.name},
                      {"model_file", s.reference.model_file}};
}

ordered_json channel_json(const MeasurementParams& c, double period_s, DofSet dofs) {
  if (c.is_identity()) return nullptr;
  return ordered_json{{"sigma", to_json(c.sigma, dofs)},
                      {"bias", to_json(c.bias, dofs)},
                      {"period_s", c.sample_every * period_s},
                      {"delay_s", c.delay * period_s}};
}

ordered_json process_json(const GaussMarkovParams& p) {
  if (!p.varies()) return p.mean;
  return ordered_json{
      {"mean", p.mean}, {"sigma", p.sigma}, {"mu", p.mu}, {"min", p.min}, {"max", p.max}};
}

/// The real plant's effects present in the run (docs/plant.md), null where absent.
ordered_json plant_json(const Scenario& s) {
  const DofSet dofs = s.dofs();
  const double period = s.simulation.control_period_s;
  ordered_json thrusters = nullptr;
  if (!s.vehicle.thrusters.empty()) {
    thrusters = ordered_json::array();
    for (const Thruster& t : s.vehicle.thrusters)
      thrusters.push_back(
          {{"name", t.name},
           {"r", to_json(t.r)},
           {"direction", to_json(t.direction)},
           {"f_min", t.f_min},
           {"f_max", t.f_max},
           {"time_constant",
            t.time_constant ? ordered_json(*t.time_constant) : ordered_json(nullptr)},
           {"rate_limit", t.rate_limit ? ordered_json(*t.rate_limit) : ordered_json(nullptr)},
           {"weight", t.weight}});
  }
  const OceanCurrentParams& c = s.environment.current;
  ordered_json current = nullptr;
  if (!c.is_zero())
    current = {{"kind", c.is_constant() ? "constant" : "gauss-markov"},
               {"speed", process_json(c.speed)},
               {"direction", process_json(c.beta)},
               {"vertical_angle", process_json(c.alpha)}};
  ordered_json plant = ordered_json{
      {"effects",
       {{"thrusters", !s.vehicle.thrusters.empty()},
        {"tau_max", s.tau_max.has_value()},
        {"actuator_delay", s.actuator_delay > 0},
        {"current", !c.is_zero()},
        {"pose_noise", !s.sensors.pose.sigma.isZero(0.0) || !s.sensors.pose.bias.isZero(0.0)},
        {"velocity_noise",
         !s.sensors.velocity.sigma.isZero(0.0) || !s.sensors.velocity.bias.isZero(0.0)},
        {"sample_and_hold", s.sensors.pose.sample_every > 1 || s.sensors.velocity.sample_every > 1},
        {"measurement_delay", s.sensors.pose.delay > 0 || s.sensors.velocity.delay > 0}}},
      {"seed", s.seed},
      {"thrusters", thrusters},
      {"actuator_delay_s", s.actuator_delay * period},
      {"current", current},
      {"sensors",
       {{"pose", channel_json(s.sensors.pose, period, dofs)},
        {"velocity", channel_json(s.sensors.velocity, period, dofs)}}}};
  if (const std::optional<WavesParams>& w = s.environment.waves) {
    // Only with waves: a calm sea's metrics.json stays as it was.
    const WaveSpectrumParams& sp = w->spectrum;
    const Waves sea(*w, s.seed, 0);
    plant["waves"] = {{"spectrum", wave_spectrum_name(sp.kind)},
                      {"Hs", sp.Hs},
                      {"Tp", sp.kind == WaveSpectrumKind::Ittc ? ordered_json(nullptr) : ordered_json(sp.Tp)},
                      {"T1", sp.kind == WaveSpectrumKind::Ittc ? ordered_json(sp.T1) : ordered_json(nullptr)},
                      {"gamma", sp.kind == WaveSpectrumKind::Jonswap ? ordered_json(sp.gamma) : ordered_json(nullptr)},
                      {"direction", w->direction},
                      {"spreading", w->spreading ? ordered_json(*w->spreading) : ordered_json(nullptr)},
                      {"components", w->components},
                      {"band", {sea.omega_min(), sea.omega_max()}}};
    // The target S(omega) over the band, for the figure of the realised spectrum beside it.
    ordered_json omega = ordered_json::array(), density = ordered_json::array();
    for (int i = 0; i <= 100; ++i) {
      const double at = sea.omega_min() + (sea.omega_max() - sea.omega_min()) * i / 100.0;
      omega.push_back(at);
      density.push_back(sea.spectrum().density(at));
    }
    plant["waves"]["target_spectrum"] = {{"omega", omega}, {"S", density}};
  }
  return plant;
}

/// The desired pose and body velocity at t = 0: the scenario's initial.eta_d and nu_d for the
/// Eq. 11 reference, a geometric reference's own start (its sample at 0, the rate in the body
/// frame of its pose) otherwise.
struct DesiredStart {
  Vec6 eta_d, nu_d;
};
DesiredStart desired_start_of(const Scenario& s) {
  if (!s.reference.trajectory) return {s.initial.eta_d, s.initial.nu_d};
  const ReferenceSample start = s.reference.trajectory->at(0.0);
  return {start.eta_d, VehicleModel(s.vehicle).J_inv(start.eta_d) * start.eta_d_dot};
}

ordered_json scenario_json(const Scenario& s) {
  const DofSet dofs = s.dofs();
  const DesiredStart desired_start = desired_start_of(s);
  ordered_json steps = ordered_json::array();
  for (const StepWindow& w : s.disturbance.steps)
    steps.push_back(
        {{"start_s", w.start_s}, {"end_s", w.end_s}, {"value", to_json(w.value, dofs)}});
  ordered_json controllers;
  for (const ControllerConfig& c : s.controllers) {
    // The type's display name, and whether the gains are its documented defaults (whose:
    // the paper's or ours); a type registered and gone again has neither.
    const ControllerType* type = find_controller_type(c.type);
    const bool at_defaults = type && c.gains == type->defaults();
    controllers[c.name] = {
        {"type", c.type},
        {"display_name", type ? type->shown_name() : c.type},
        {"model", c.model_description},
        {"model_parameters", vehicle_json(c.model)},
        {"gains", gains_json(c, dofs)},
        {"gains_are_defaults", at_defaults},
        {"defaults_by", type ? ordered_json(type->defaults_by) : ordered_json(nullptr)}};
  }
  const SimulationOptions& o = s.simulation;
  ordered_json vehicle{{"name", s.vehicle.name},
                       {"file", s.vehicle_file},
                       {"source", s.vehicle.source},
                       {"parameters", vehicle_json(s.vehicle)}};
  if (s.vehicle.hull) vehicle["actuators"] = auv_actuators_json(s.vehicle);  // only then
  return ordered_json{{"name", s.name},
                      {"description", s.description},
                      {"file", s.file},
                      {"vehicle", vehicle},
                      {"horizon_s", o.horizon_s},
                      {"plant_step_s", o.plant_step_s},
                      {"control_period_s", o.control_period_s},
                      {"log_decimation", o.log_decimation},
                      {"settling_time_s", o.settling_time_s},
                      {"dofs", dof_names_json(dofs)},
                      {"eta0", to_json(s.initial.eta, dofs)},
                      {"nu0", to_json(s.initial.nu, dofs)},
                      {"reference", reference_json(s)},
                      {"eta_d0", to_json(desired_start.eta_d, dofs)},
                      {"nu_d0", to_json(desired_start.nu_d, dofs)},
                      {"tau_d", s.reference.trajectory
                                    ? ordered_json(nullptr)
                                    : strings(s.reference.tau_d.describe(), dofs)},
                      {"delta", strings(s.disturbance.delta.describe(), dofs)},
                      {"step_disturbances", steps},
                      {"tau_limits", s.tau_max ? to_json(*s.tau_max, dofs) : ordered_json(nullptr)},
                      {"plant", plant_json(s)},
                      {"controllers", controllers}};
}

/// `text` for one comment line: control characters (a newline in a file name) become '?'.
std::string one_line(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return text;
}

const char* status_name(RunStatus s) { return s == RunStatus::Ok ? "ok" : "diverged"; }

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

/// Appends x in its shortest round-trip form ("nan" for NaN).
void append_number(std::string& out, double x) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, ec == std::errc() ? end : buf);
}

void append_row(std::string& out, const std::vector<double>& values) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    append_number(out, values[i]);
  }
  out += '\n';
}

}  // namespace

LogColumns log_columns(const Scenario& scenario, const RunResult& result) {
  LogColumns c;
  c.dofs = result.dofs;
  c.thrusters = !scenario.vehicle.thrusters.empty();
  c.current = !scenario.environment.current.is_zero();
  c.pose_measured = !scenario.sensors.pose.is_identity();
  c.velocity_measured = !scenario.sensors.velocity.is_identity();
  c.estimator = scenario.estimator.has_value();
  c.waves = scenario.environment.waves.has_value();
  c.delta_true = result.delta_true_computed;
  c.names.push_back("t");
  const std::array<std::string, 12> groups{"",     "_d",       "",       "_d",          "e_",  "we_",
                                           "tau_", "tau_cmd_", "delta_", "delta_true_", "z1_", "s_"};
  for (size_t g = 0; g < groups.size(); ++g)
    for (int i : result.dofs) {
      if (g == 9 && !c.delta_true) break;
      const std::string pose(kPoseNames[static_cast<size_t>(i)]);
      const std::string vel(kVelocityNames[static_cast<size_t>(i)]);
      if (g == 0 || g == 1)
        c.names.push_back(pose + groups[g]);
      else if (g == 2 || g == 3)
        c.names.push_back(vel + groups[g]);
      else
        c.names.push_back(groups[g] + pose);
    }
  // Built piece by piece: GCC 12 warns falsely (-Wrestrict) on chained string sums here.
  const auto column = [&c](std::string_view prefix, std::string_view name,
                           std::string_view suffix) {
    std::string n(prefix);
    n += name;
    n += suffix;
    c.names.push_back(std::move(n));
  };
  if (c.thrusters) {
    for (size_t i = 0; i < scenario.vehicle.thrusters.size(); ++i) {
      const std::string& name = scenario.vehicle.thrusters[i].name;
      column("f_", name.empty() ? std::to_string(i + 1) : name, "");
    }
    for (int i : result.dofs) column("res_", kPoseNames[static_cast<size_t>(i)], "");
  }
  if (c.current)
    for (const char* name : {"vc_n", "vc_e", "vc_d"}) c.names.emplace_back(name);
  if (c.pose_measured)
    for (int i : result.dofs) column("", kPoseNames[static_cast<size_t>(i)], "_m");
  if (c.velocity_measured)
    for (int i : result.dofs) column("", kVelocityNames[static_cast<size_t>(i)], "_m");
  if (c.waves)
    for (const char* name : {"wave_elevation", "vw_n", "vw_e", "vw_d"}) c.names.emplace_back(name);
  if (c.estimator) {
    for (int i : result.dofs) column("", kPoseNames[static_cast<size_t>(i)], "_hat");
    for (int i : result.dofs) column("", kVelocityNames[static_cast<size_t>(i)], "_hat");
    for (std::string_view name : kVarianceNames) column("", name, "");
    for (std::string_view name : kInnovationNames) column("", name, "");
    c.names.emplace_back("nees");
  }
  if (scenario.vehicle.hull) {
    const std::vector<std::string> actuators = auv_actuator_columns(scenario.vehicle);
    c.auv_actuators = static_cast<int>(actuators.size());
    c.auv_path = scenario.reference.auv && scenario.reference.auv->path;
    for (const std::string& name : actuators) c.names.push_back(name);
    for (const std::string& name : actuators) column(name, "_cmd", "");
    for (const char* name : {"psi_d", "theta_d", "u_d"}) c.names.emplace_back(name);
    if (c.auv_path)
      for (const char* name : {"cross_track", "vertical_track", "along_path", "leg", "crab_angle"})
        c.names.emplace_back(name);
    c.auv_allocation = result.auv && result.auv->allocation;
    if (c.auv_allocation)
      for (const char* name : {"fin_saturated", "fins_effective"}) c.names.emplace_back(name);
  }
  return c;
}

void log_row_values(const LogRow& r, const LogColumns& columns, std::vector<double>& out,
                    const AuvLogRow* auv) {
  out.clear();
  out.push_back(r.t);
  const auto add = [&](const Vec6& v) {
    for (int i : columns.dofs) out.push_back(v[i]);
  };
  for (const Vec6* v : {&r.eta, &r.eta_d, &r.nu, &r.nu_d, &r.eta_e, &r.omega_e, &r.tau, &r.tau_cmd,
                        &r.delta, &r.delta_true, &r.z1, &r.s})
    if (v != &r.delta_true || columns.delta_true) add(*v);
  if (columns.thrusters) {
    for (Eigen::Index i = 0; i < r.f.size(); ++i) out.push_back(r.f[i]);
    add(r.residual);
  }
  if (columns.current)
    for (int i = 0; i < 3; ++i) out.push_back(r.v_c[i]);
  if (columns.pose_measured) add(r.eta_m);
  if (columns.velocity_measured) add(r.nu_m);
  if (columns.waves) {
    out.push_back(r.wave_elevation);
    for (int i = 0; i < 3; ++i) out.push_back(r.v_w[i]);
  }
  if (columns.estimator) {
    add(r.eta_m);  // the estimate
    add(r.nu_m);
    for (int i = 0; i < kErrorStates; ++i) out.push_back(r.estimation.variance[i]);
    for (int i = 0; i < kLoggedInnovations; ++i) out.push_back(r.estimation.innovation[i]);
    out.push_back(r.estimation.nees);
  }
  if (columns.auv_actuators > 0) {
    if (auv == nullptr || auv->actuators.size() != columns.auv_actuators)
      throw std::logic_error("log_row_values: a torpedo AUV's row without its actuator columns");
    for (int i = 0; i < columns.auv_actuators; ++i) out.push_back(auv->actuators[i]);
    for (int i = 0; i < columns.auv_actuators; ++i) out.push_back(auv->commands[i]);
    for (double v : {auv->psi_d, auv->theta_d, auv->u_d}) out.push_back(v);
    if (columns.auv_path)
      for (double v : {auv->cross_track, auv->vertical_track, auv->along_path,
                       static_cast<double>(auv->leg), auv->crab_angle})
        out.push_back(v);
    if (columns.auv_allocation) {
      out.push_back(auv->fin_saturated ? 1.0 : 0.0);
      out.push_back(auv->fins_effective ? 1.0 : 0.0);
    }
  }
}

std::string log_csv(const Scenario& scenario, const RunResult& result) {
  std::string out;
  out += fmt::format(
      "# uuvtrack {} (git {}) time series; scenario '{}' ({}), controller '{}', status {}\n",
      version(), git_commit().empty() ? "unknown" : git_commit(), one_line(scenario.name),
      one_line(scenario.file), one_line(result.controller), status_name(result.status));
  if (result.status == RunStatus::Diverged)
    out +=
        fmt::format("# diverged at t = {} s: {}\n", result.diverged_at_s, result.divergence_cause);
  out +=
      "# units: t s; x y z m; phi theta psi rad; u v w m/s; p q r rad/s; e_* as the pose; we_* "
      "as the velocity (inertial frame); tau_* and tau_cmd_* N (x y z), N m (phi theta psi); "
      "delta_* and z1_* m/s^2, rad/s^2; s_* m, rad (NTSMC) or m/s, rad/s (BSMC). See "
      "docs/output-format.md\n";
  const LogColumns columns = log_columns(scenario, result);
  if (columns.thrusters || columns.current || columns.pose_measured || columns.velocity_measured)
    out +=
        "# real plant: e_* and we_* are the true state's errors; f_* thruster forces N; res_* "
        "the allocation's residual tau_req - B f_cmd, N (x y z), N m (phi theta psi); vc_n vc_e "
        "vc_d the current's NED velocity m/s; *_m what the controller measured (pose, velocity)\n";
  if (columns.estimator)
    out +=
        "# estimator (ESKF, docs/navigation.md): *_hat the estimate the controller sees; var_* "
        "the error covariance's diagonal (position m^2, velocity (m/s)^2 NED, attitude rad^2, "
        "accelerometer bias (m/s^2)^2, gyro bias (rad/s)^2); inn_* the latest innovation of "
        "each aiding sensor (m/s, m, rad; nan before the first); nees of the 15 error states\n";
  if (columns.waves)
    out +=
        "# waves: wave_elevation the sea surface above the vehicle m (up); vw_n vw_e vw_d the "
        "waves' water velocity at the body, NED m/s (docs/waves.md)\n";
  if (columns.auv_actuators > 0)
    out +=
        "# torpedo AUV (docs/auv.md): delta_* fin deflections rad, n propeller rpm, *_cmd their "
        "commands; psi_d (continuous) theta_d rad, u_d m/s (nan: rpm held); cross_track "
        "vertical_track along_path m, leg the active leg (0-based), crab_angle rad; tau_* the "
        "actuators' force, tau_cmd_* the commands' force at the state; eta_d x y the path's "
        "nearest point\n";
  if (columns.auv_allocation)
    out +=
        "# force controller's allocation: fin_saturated 1 when a fin's command was clamped at its "
        "limit, fins_effective 0 below the fins' minimum speed (fins held at zero)\n";
  if (columns.delta_true)
    out +=
        "# delta_true_* the observer's truth, m/s^2, rad/s^2: the true inertial acceleration less "
        "what the controller's model predicts from the state and the applied force\n";
  for (size_t i = 0; i < columns.names.size(); ++i) {
    if (i > 0) out += ',';
    out += columns.names[i];
  }
  out += '\n';
  out.reserve(out.size() + result.log.size() * 56 * 12);
  std::vector<double> values;
  for (size_t i = 0; i < result.log.size(); ++i) {
    log_row_values(result.log[i], columns, values,
                   i < result.auv_log.size() ? &result.auv_log[i] : nullptr);
    append_row(out, values);
  }
  return out;
}

std::string measurements_csv(const Scenario& scenario, const RunResult& result) {
  std::string out = fmt::format(
      "# uuvtrack {} (git {}) aiding measurements; scenario '{}' ({}), controller '{}'\n"
      "# units: t_arrival t_valid s; y1 y2 y3 the value: dvl body u v w m/s, depth m, compass "
      "heading rad, usbl n e d m (nan where a sensor has fewer); inn* y - h(x) at t_valid in "
      "the same units, nis its normalised square (nan when too_late); outlier 1 when the "
      "sensor made it one. See docs/output-format.md\n"
      "t_arrival,t_valid,sensor,decision,y1,y2,y3,inn1,inn2,inn3,nis,outlier\n",
      version(), git_commit().empty() ? "unknown" : git_commit(), one_line(scenario.name),
      one_line(scenario.file), one_line(result.controller));
  using Decision = MeasurementOutcome::Decision;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const MeasurementRecord& r : result.measurements) {
    const AidingMeasurement& m = r.measurement;
    const int d = m.kind == AidingMeasurement::Kind::Dvl || m.kind == AidingMeasurement::Kind::Usbl
                      ? 3 : 1;
    append_number(out, m.t_arrival);
    out += ',';
    append_number(out, m.t_valid);
    out += ',';
    out += aiding_sensor_name(m.kind);
    out += r.outcome.decision == Decision::Accepted   ? ",accepted"
           : r.outcome.decision == Decision::Rejected ? ",rejected"
                                                      : ",too_late";
    for (int i = 0; i < 3; ++i) {
      out += ',';
      append_number(out, i < d ? m.value[i] : nan);
    }
    for (int i = 0; i < 3; ++i) {
      out += ',';
      append_number(out, i < r.outcome.innovation.size() ? r.outcome.innovation[i] : nan);
    }
    out += ',';
    append_number(out, r.outcome.nis);
    out += m.outlier ? ",1\n" : ",0\n";
  }
  return out;
}

namespace {

ordered_json estimation_json(const EstimationMetrics& m, DofSet dofs) {
  ordered_json e;
  e["rms_eta"] = to_json(m.rms_eta, dofs);
  e["rms_nu"] = to_json(m.rms_nu, dofs);
  e["mean_nees"] = m.mean_nees;
  e["nees_dimension"] = m.nees_dimension;
  ordered_json sensors = ordered_json::object();
  const char* const names[] = {"dvl", "depth", "compass", "usbl"};
  for (size_t i = 0; i < m.sensors.size(); ++i) {
    const AidingStatistics& s = m.sensors[i];
    if (s.received == 0) continue;
    const long accepted = s.received - s.rejected - s.too_late;
    ordered_json j;
    j["received"] = s.received;
    j["rejected"] = s.rejected;
    j["too_late"] = s.too_late;
    j["fraction_rejected"] = static_cast<double>(s.rejected) / static_cast<double>(s.received);
    j["mean_nis"] =
        accepted > 0 ? ordered_json(s.nis_sum / static_cast<double>(accepted)) : ordered_json(nullptr);
    j["nis_dimension"] = s.dimension;
    sensors[names[i]] = j;
  }
  e["sensors"] = sensors;
  // The aiding sensors' biases the filter estimated (absent when it estimated none).
  ordered_json biases = ordered_json::object();
  const char* const bias_names[] = {"dvl", "depth", "compass"};
  for (size_t i = 0; i < m.aiding_biases.size(); ++i) {
    const AidingBiasResult& b = m.aiding_biases[i];
    if (!b.estimated) continue;
    const auto value = [&](const Vec3& v) {
      if (b.axes == 1) return ordered_json(v.x());
      return ordered_json(std::vector<double>{v.x(), v.y(), v.z()});
    };
    biases[bias_names[i]] = {{"estimate", value(b.estimate)}, {"sigma", value(b.sigma)},
                             {"truth", value(b.truth)}};
  }
  if (!biases.empty()) e["aiding_biases"] = biases;
  return e;
}

}  // namespace

namespace {

/// A number, or null for NaN (JSON has no NaN).
ordered_json number_or_null(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr); }

ordered_json auv_json(const AuvMetrics& m) {
  ordered_json a;
  ordered_json saturated = ordered_json::object(), effort = ordered_json::object();
  for (size_t i = 0; i < m.actuators.size(); ++i) {
    saturated[m.actuators[i]] = m.fraction_saturated[i];
    effort[m.actuators[i]] = m.effort[i];
  }
  a["fraction_saturated"] = saturated;
  a["actuator_effort"] = effort;
  if (m.path) {
    const PathMetrics& p = *m.path;
    a["path"] = {{"settling_distance_m", p.settling_distance},
                 {"leg_settling_distance_m", p.leg_settling_distance},
                 {"cross_track_IAE", number_or_null(p.cross_track_IAE)},
                 {"cross_track_RMS", number_or_null(p.cross_track_RMS)},
                 {"max_abs_cross_track", p.max_abs_cross_track},
                 {"vertical_track_RMS", number_or_null(p.vertical_track_RMS)},
                 {"completed", p.completed},
                 {"time_to_complete_s", number_or_null(p.time_to_complete_s)}};
  }
  if (m.allocation) {
    const AuvAllocationMetrics& q = *m.allocation;
    a["allocation"] = {{"min_fin_speed_m_s", q.min_fin_speed},
                       {"fin_saturation_time_s", q.fin_saturation_time_s},
                       {"propeller_saturation_time_s", q.propeller_saturation_time_s},
                       {"fins_ineffective_time_s", q.fins_ineffective_time_s}};
  }
  return a;
}

}  // namespace

std::string metrics_json(const Scenario& scenario, const std::vector<RunResult>& results) {
  ordered_json root;
  root["uuvtrack_version"] = std::string(version());
  root["git_commit"] =
      git_commit().empty() ? ordered_json(nullptr) : ordered_json(std::string(git_commit()));
  root["created_utc"] = utc_now();
  root["scenario"] = scenario_json(scenario);
  root["dofs"] = dof_names_json(scenario.dofs());
  if (!scenario.warnings.empty()) root["warnings"] = scenario.warnings;  // only when there are
  ordered_json controllers = ordered_json::object();
  for (const RunResult& r : results) {
    ordered_json c;
    c["status"] = status_name(r.status);
    c["diverged_at_s"] =
        r.status == RunStatus::Diverged ? ordered_json(r.diverged_at_s) : ordered_json(nullptr);
    c["divergence_cause"] =
        r.status == RunStatus::Diverged ? ordered_json(r.divergence_cause) : ordered_json(nullptr);
    c["csv"] = r.controller + ".csv";
    if (scenario.estimator) c["measurements_csv"] = r.controller + ".measurements.csv";
    c["metrics_duration_s"] = r.metrics.duration_s;
    for (const PerDofMetric& m : per_dof_metrics(r.metrics))
      c[m.name] = m.values ? to_json(*m.values, r.dofs) : ordered_json(nullptr);
    for (const ScalarMetric& m : kScalarMetrics) c[m.name] = r.metrics.*m.member;
    if (!scenario.vehicle.thrusters.empty()) {
      const ThrusterMetrics& t = r.thruster_metrics;
      ordered_json max_force = ordered_json::array();
      for (Eigen::Index i = 0; i < t.max_abs_force.size(); ++i)
        max_force.push_back(t.max_abs_force[i]);
      c["thrusters"] = {{"thrust_effort", t.thrust_effort},
                        {"max_abs_force", max_force},
                        {"fraction_saturated", t.fraction_saturated},
                        {"fraction_infeasible", t.fraction_infeasible},
                        {"max_residual_norm", t.max_residual_norm}};
    }
    if (r.estimation) c["estimation"] = estimation_json(*r.estimation, r.dofs);
    if (r.auv) c["auv"] = auv_json(*r.auv);
    c["run_index"] = r.run_index;
    c["wall_time_s"] = r.wall_time_s;
    controllers[r.controller] = c;
  }
  root["controllers"] = controllers;
  // Each per-DOF metric's unit on a translational and on a rotational DOF (for the report).
  ordered_json units = ordered_json::object();
  for (const PerDofMetric& m : per_dof_metrics(Metrics{}))
    units[m.name] = {m.translation_unit, m.rotation_unit};
  root["metric_units"] = units;
  // replace: a path given on the command line need not be UTF-8; the JSON must still be written.
  return root.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

std::string significant(double x, int digits) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0) return "0";
  const double magnitude = std::abs(x);
  if (magnitude < 1e-3 || magnitude >= 1e5) return fmt::format("{:.{}e}", x, digits - 1);
  // Decimals after the point for `digits` significant figures, from the rounded value's
  // exponent (9.9996 rounds to 10.00, not 9.9996).
  int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
  const double scale = std::pow(10.0, digits - 1 - exponent);
  if (std::round(magnitude * scale) >= std::pow(10.0, digits)) ++exponent;
  return fmt::format("{:.{}f}", x, std::max(0, digits - 1 - exponent));
}

std::string metrics_markdown(const Scenario& scenario, const std::vector<RunResult>& results) {
  std::string out = fmt::format(
      "# Metrics: {}\n\n{}\n\nScenario `{}`, vehicle `{}`, T = {} s, "
      "plant step {} s, control period {} s.\n\n",
      scenario.name, scenario.description, scenario.file, scenario.vehicle.name,
      scenario.simulation.horizon_s, scenario.simulation.plant_step_s,
      scenario.simulation.control_period_s);
  for (const RunResult& r : results) {
    out += fmt::format("- `{}`: {}", r.controller, status_name(r.status));
    if (r.status == RunStatus::Diverged)
      out += fmt::format(" at t = {:.3f} s ({}); metrics cover 0-{:.3f} s", r.diverged_at_s,
                         r.divergence_cause, r.metrics.duration_s);
    out += "\n";
  }
  if (results.empty()) return out;
  // per_dof_metrics lists the same metrics in the same order for every result.
  const DofSet dofs = scenario.dofs();
  std::vector<std::vector<PerDofMetric>> fields;
  for (const RunResult& r : results) fields.push_back(per_dof_metrics(r.metrics));
  std::string head = "| controller |", rule = "|---|";
  for (int i : dofs) {
    head += fmt::format(" {} |", kPoseNames[static_cast<size_t>(i)]);
    rule += "---|";
  }
  for (size_t m = 0; m < fields.front().size(); ++m) {
    out += fmt::format("\n## {}\n\n{}\n{}\n", fields.front()[m].name, head, rule);
    for (size_t i = 0; i < results.size(); ++i) {
      const Vec6* v = fields[i][m].values;
      out += "| " + results[i].controller + " |";
      for (int d : dofs) out += v ? fmt::format(" {} |", significant((*v)[d])) : " - |";
      out += "\n";
    }
  }
  // The errors' norms: one number per controller, beside the per-DOF IAE above.
  out += "\n## Error norms\n\n"
         "IAE of the position error's Euclidean norm ‖p - p_d‖ (x, y, z; m s) and of the "
         "attitude error's (rad s): one number each, beside the per-DOF IAE.\n\n"
         "| controller |";
  for (const ScalarMetric& m : kScalarMetrics) out += fmt::format(" {} |", m.column);
  out += "\n|---|";
  for (size_t i = 0; i < kScalarMetrics.size(); ++i) out += "---|";
  out += "\n";
  for (const RunResult& r : results) {
    out += "| " + r.controller + " |";
    for (const ScalarMetric& m : kScalarMetrics)
      out += fmt::format(" {} |", significant(r.metrics.*m.member));
    out += "\n";
  }
  bool path = false;
  for (const RunResult& r : results) path = path || (r.auv && r.auv->path);
  if (path) {
    out += "\n## Path following\n\nCross-track error y_e after the settling distance along the "
           "path and on each leg (m), IAE (m s), RMS and max (m), vertical-track RMS (m), time to "
           "reach the last waypoint (s).\n\n"
           "| controller | settling distance | on each leg | IAE y_e | RMS y_e | max abs y_e | RMS vertical | "
           "time to complete |\n|---|---|---|---|---|---|---|---|\n";
    for (const RunResult& r : results) {
      if (!r.auv || !r.auv->path) continue;
      const PathMetrics& p = *r.auv->path;
      out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.controller,
                         significant(p.settling_distance), significant(p.leg_settling_distance),
                         significant(p.cross_track_IAE),
                         significant(p.cross_track_RMS), significant(p.max_abs_cross_track),
                         significant(p.vertical_track_RMS),
                         p.completed ? significant(p.time_to_complete_s) : "not reached");
    }
  }
  bool auv = false;
  for (const RunResult& r : results) auv = auv || r.auv;
  if (auv) {
    out += "\n## Actuators\n\nShare of control periods with the command beyond its limit.\n\n";
    for (const RunResult& r : results) {
      if (!r.auv) continue;
      out += "- `" + r.controller + "`:";
      for (size_t i = 0; i < r.auv->actuators.size(); ++i)
        out += fmt::format(" {} {}", r.auv->actuators[i], significant(r.auv->fraction_saturated[i]));
      if (const std::optional<AuvAllocationMetrics>& q = r.auv->allocation)
        out += fmt::format("; fins saturated {} s, rpm saturated {} s, below the fins' {} m/s "
                           "{} s",
                           significant(q->fin_saturation_time_s),
                           significant(q->propeller_saturation_time_s),
                           significant(q->min_fin_speed), significant(q->fins_ineffective_time_s));
      out += "\n";
    }
  }
  return out;
}

void prepare_output_dir(const std::filesystem::path& dir, const std::string& label) {
  // Checks the folder may be replaced, creates its parents and a staging folder beside it
  // (proving the place writable), then removes that again.
  const StagedFolder probe(dir, label);
}

void write_run_folder(const std::filesystem::path& dir, const Scenario& scenario,
                      const std::vector<RunResult>& results) {
  // The loader accepts only identifiers; this keeps every file inside `dir` whatever the caller.
  for (const RunResult& r : results) require_identifier(r.controller, "controller name");
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / kOutputMarker, "A uuvtrack run folder (docs/output-format.md).\n");
  for (const RunResult& r : results)
    write_file_atomic(dir / (r.controller + ".csv"), log_csv(scenario, r));
  if (scenario.estimator)
    for (const RunResult& r : results)
      write_file_atomic(dir / (r.controller + ".measurements.csv"), measurements_csv(scenario, r));
  write_file_atomic(dir / "scenario.yaml", scenario.source_text);
  write_file_atomic(dir / "metrics.md", metrics_markdown(scenario, results));
  write_file_atomic(dir / "metrics.json", metrics_json(scenario, results));
}

}  // namespace uuvtrack
