#include "simulation/auv_loop.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "uuvtrack/control/autopilot_registry.h"
#include "uuvtrack/control/tracking_error.h"

namespace uuvtrack {

namespace {

constexpr int kRudder = 0, kSternPlane = 1, kPropeller = 2;

/// The autopilot command a fin takes: a rudder turns about the body z axis (lateral force), a
/// stern plane about y (vertical force).
int fin_role(const FinParams& f) {
  return std::abs(f.axis[2]) >= std::abs(f.axis[1]) ? kRudder : kSternPlane;
}

}  // namespace

std::vector<std::string> auv_actuator_columns(const VehicleParameters& vehicle) {
  std::vector<std::string> names;
  if (!vehicle.hull) return names;
  for (const FinParams& f : vehicle.fins)
    names.push_back(f.name == "rudder"        ? "delta_r"
                    : f.name == "stern_plane" ? "delta_s"
                                              : "delta_" + f.name);
  if (vehicle.propeller) names.emplace_back("n");
  return names;
}

AuvLoop::AuvLoop(const Scenario& scenario, const ControllerConfig& controller,
                 std::uint64_t run_index)
    : scenario_(scenario),
      plant_(scenario.vehicle),
      autopilot_(find_autopilot_type(controller.type)
                     ? make_autopilot(controller.type, controller.gains)
                     : nullptr),
      controller_name_(controller.name),
      run_index_(run_index),
      sensors_(scenario.sensors, scenario.seed, run_index),
      sensors_identity_(scenario.sensors.is_identity()),
      current_(scenario.environment.current, scenario.seed, run_index),
      period_(scenario.simulation.control_period_s),
      h_(scenario.simulation.plant_step_s),
      substeps_(scenario.simulation.substeps()),
      control_steps_(scenario.simulation.control_steps()),
      decimation_(scenario.simulation.log_decimation),
      metrics_(scenario.simulation.settling_time_s, std::nullopt, false) {
  const ReferenceSpec& r = scenario.reference;
  if (!r.auv || (!r.auv->setpoint && !r.auv->path))
    throw std::invalid_argument("AUV loop: the scenario has no setpoint or path reference");
  if (r.auv->path) path_.emplace(*r.auv->path);
  if (!autopilot_) {
    if (!scenario.auv_control)
      throw std::invalid_argument("vehicle '" + scenario.vehicle.name + "': the force controller '" +
                                  controller.type +
                                  "' needs the scenario's control: {dofs: [...]} (x, theta, psi)");
    force_ = std::make_unique<AuvForceControl>(*scenario.auv_control, controller, plant_);
    allocation_metrics_.min_fin_speed = scenario.auv_control->min_fin_speed;
  }
  bool has[3] = {false, false, plant_.has_propeller()};
  for (const Fin& f : plant_.fins()) {
    role_.push_back(fin_role(f.params()));
    has[role_.back()] = true;
  }
  if (plant_.has_propeller()) role_.push_back(kPropeller);
  if (autopilot_ && (!has[kRudder] || !has[kSternPlane] || !has[kPropeller]))
    throw std::invalid_argument(
        "vehicle '" + scenario.vehicle.name + "': the autopilot '" + controller.type +
        "' commands a rudder (a fin hinged about z), a stern plane (hinged about y) and a "
        "propeller; the vehicle lacks " +
        (!has[kRudder] ? "a rudder" : !has[kSternPlane] ? "a stern plane" : "a propeller"));
  x_ = plant_.rest(scenario.initial.eta);
  x_.nu = scenario.initial.nu;
  c_ = AuvActuators::Zero(plant_.actuator_count());
  saturated_.assign(static_cast<size_t>(plant_.actuator_count()), 0);
  effort_.assign(static_cast<size_t>(plant_.actuator_count()), 0.0);
  log_.reserve(static_cast<size_t>(control_steps_ / decimation_ + 2));
  auv_log_.reserve(log_.capacity());
}

AuvActuators AuvLoop::commands_of(const AutopilotCommand& c) const {
  AuvActuators a(plant_.actuator_count());
  for (size_t i = 0; i < role_.size(); ++i)
    a[static_cast<Eigen::Index>(i)] =
        role_[i] == kRudder ? c.rudder : role_[i] == kSternPlane ? c.stern_plane : c.rpm;
  return a;
}

void AuvLoop::control(Period& p) {
  p.eta_m = x_.eta, p.nu_m = x_.nu;
  if (!sensors_identity_) {
    p.eta_m = sensors_.measure_pose(x_.eta);
    p.nu_m = sensors_.measure_velocity(x_.nu);
  }
  p.eta_d = Vec6::Zero();
  p.nu_d = Vec6::Zero();
  if (path_) {
    p.path = path_->update(p.eta_m.head<3>(), p.eta_m[kPsi], period_);
    p.reference.depth = p.path->depth;
    p.reference.pitch = p.path->pitch.theta_ref;  // NaN unless alos3d
    p.reference.heading = p.path->psi_d;
    p.reference.speed = path_->path().speed;
    p.eta_d.head<3>() = p.path->closest;
    if (p.path->los.finished && std::isnan(completed_at_)) completed_at_ = time();
  } else {
    const DepthHeadingSetpoint& s = *scenario_.reference.auv->setpoint;
    p.reference.depth = s.depth;
    p.reference.heading = s.heading;
    p.reference.speed = s.speed ? *s.speed : std::nan("");
    p.reference.rpm = s.rpm;
    p.eta_d[kZ] = s.depth;  // x and y: the vehicle's own (eta_d_now), untracked
  }
  if (autopilot_) {
    p.command = autopilot_->update(p.eta_m, p.nu_m, p.reference, period_);
    c_ = commands_of(p.command);
  } else {
    const AuvForceCommand f = force_->update(time(), p.eta_m, p.nu_m, p.reference, x_.a, period_);
    p.command.theta_d = f.theta_d;
    p.command.psi_d = f.psi_d;
    p.command.r_d = f.r_d;
    c_ = f.allocation.commands;
    fin_saturated_ = f.allocation.fin_saturated;
    fins_effective_ = f.allocation.fins_effective;
    if (fin_saturated_) allocation_metrics_.fin_saturation_time_s += period_;
    if (f.allocation.propeller_saturated) allocation_metrics_.propeller_saturation_time_s += period_;
    if (!fins_effective_) allocation_metrics_.fins_ineffective_time_s += period_;
  }
  p.eta_d[kTheta] = p.command.theta_d;
  p.eta_d[kPsi] = p.reference.heading;
  p.nu_d[0] = std::isnan(p.reference.speed) ? 0.0 : p.reference.speed;
  p.nu_d[5] = p.command.r_d;
  for (Eigen::Index i = 0; i < c_.size(); ++i) {
    const size_t j = static_cast<size_t>(i);
    const double limit = j == plant_.fins().size() ? plant_.propeller().params().max_rpm
                                                   : plant_.fins()[j].params().max_deflection;
    // An autopilot's commands go unclamped (the actuator saturates); the allocation clamps
    // its own, so a command at the limit counts there.
    if (std::abs(c_[i]) > limit || (force_ && std::abs(c_[i]) >= limit)) ++saturated_[j];
    effort_[j] += period_ * std::abs(x_.a[i]);
  }
  const PathReference* spec = path_ ? &path_->path() : nullptr;
  const bool settled = p.path && p.path->along_path >= spec->settling_distance &&
                       (p.path->los.along_track >= spec->leg_settling_distance);
  if (!settled) settle_t_prev_ = -1;  // a new stretch of counted samples starts after a gap
  if (settled) {
    const double t = time(), e = p.path->los.cross_track, v = p.path->vertical_track;
    if (settle_t_prev_ >= 0) {
      const double dt = t - settle_t_prev_;
      cross_iae_ += 0.5 * dt * (std::abs(e) + std::abs(settle_e_prev_));
      cross_ise_ += 0.5 * dt * (e * e + settle_e_prev_ * settle_e_prev_);
      vertical_ise_ += 0.5 * dt * (v * v + settle_v_prev_ * settle_v_prev_);
      settled_time_ += dt;
    }
    cross_max_ = std::max(cross_max_, std::abs(e));
    settle_t_prev_ = t, settle_e_prev_ = e, settle_v_prev_ = v;
  }
}

Vec6 AuvLoop::eta_d_now(const Period& p) const {
  Vec6 eta_d = p.eta_d;
  if (!p.path) eta_d.head<2>() = x_.eta.head<2>();
  return eta_d;
}

void AuvLoop::log(const Period& p, double t) {
  LogRow row;
  row.t = t;
  row.eta = x_.eta;
  row.nu = x_.nu;
  row.eta_d = eta_d_now(p);
  row.nu_d = p.nu_d;
  row.eta_e = pose_error(x_.eta, row.eta_d);
  row.omega_e = x_.nu - p.nu_d;
  const Vec6 nu_r = x_.nu - current_.body_velocity(x_.eta);
  row.tau = plant_.actuator_force(x_.nu, nu_r, x_.a);
  row.tau_cmd = plant_.actuator_force(x_.nu, nu_r, c_);
  row.delta = row.z1 = row.s = Vec6::Zero();
  row.v_c = current_.velocity_ned();
  row.eta_m = p.eta_m;
  row.nu_m = p.nu_m;
  log_.push_back(row);
  AuvLogRow a;
  a.actuators = x_.a;
  a.commands = c_;
  a.psi_d = p.reference.heading;
  a.theta_d = p.command.theta_d;
  a.u_d = p.reference.speed;
  if (p.path) {
    a.cross_track = p.path->los.cross_track;
    a.vertical_track = p.path->vertical_track;
    a.along_path = p.path->along_path;
    a.crab_angle = p.path->los.crab_angle;
    a.leg = p.path->los.leg;
  }
  a.fin_saturated = fin_saturated_;
  a.fins_effective = fins_effective_;
  auv_log_.push_back(a);
}

bool AuvLoop::check_state(double t) {
  const bool finite = x_.eta.allFinite() && x_.nu.allFinite() && x_.a.allFinite();
  if (finite && std::abs(x_.eta[kTheta]) < kPitchLimitRad) return true;
  status_ = RunStatus::Diverged;
  diverged_at_s_ = t;
  divergence_cause_ = finite ? "the pitch reached 89 deg (J(eta) is singular at 90 deg)"
                             : "the state became non-finite";
  return false;
}

bool AuvLoop::step() {
  if (finished_) return false;
  Period p;
  control(p);
  const double t0 = time();
  if (k_ % decimation_ == 0) log(p, t0);
  if (k_ == 0) metrics_.add_error(t0, pose_error(x_.eta, eta_d_now(p)));
  for (int j = 0; j < substeps_; ++j) {
    x_ = plant_.rk4_step(x_, c_, current_.velocity_ned(), h_);
    current_.step(h_);
    const double t = t0 + (j + 1) * h_;
    if (!check_state(t)) {
      finished_ = true;
      last_ = p;
      return false;
    }
    metrics_.add_error(t, pose_error(x_.eta, eta_d_now(p)));
  }
  const Vec6 nu_r = x_.nu - current_.body_velocity(x_.eta);
  const Vec6 tau = plant_.actuator_force(x_.nu, nu_r, x_.a);
  metrics_.add_control(tau, tau, period_);
  last_ = p;
  ++k_;
  if (k_ >= control_steps_) {
    log(last_, time());  // the state reached at the horizon, the last references held
    finished_ = true;
    return false;
  }
  return true;
}

RunResult AuvLoop::result() const {
  RunResult r;
  r.controller = controller_name_;
  r.dofs = scenario_.dofs();
  r.status = status_;
  r.diverged_at_s = diverged_at_s_;
  r.divergence_cause = divergence_cause_;
  r.run_index = run_index_;
  r.metrics = metrics_.finish();
  AuvMetrics m;
  m.actuators = auv_actuator_columns(scenario_.vehicle);
  for (size_t i = 0; i < saturated_.size(); ++i) {
    m.fraction_saturated.push_back(k_ > 0 ? static_cast<double>(saturated_[i]) / k_ : 0.0);
    m.effort.push_back(effort_[i]);
  }
  if (path_) {
    PathMetrics pm;
    pm.settling_distance = path_->path().settling_distance;
    pm.leg_settling_distance = path_->path().leg_settling_distance;
    pm.cross_track_IAE = cross_iae_;
    pm.cross_track_RMS = settled_time_ > 0 ? std::sqrt(cross_ise_ / settled_time_) : std::nan("");
    pm.vertical_track_RMS =
        settled_time_ > 0 ? std::sqrt(vertical_ise_ / settled_time_) : std::nan("");
    pm.max_abs_cross_track = cross_max_;
    pm.completed = !std::isnan(completed_at_);
    pm.time_to_complete_s = completed_at_;
    m.path = pm;
  }
  if (force_) m.allocation = allocation_metrics_;
  r.auv = m;
  r.log = log_;
  r.auv_log = auv_log_;
  return r;
}

RunResult AuvLoop::take_result() {
  std::vector<LogRow> log = std::move(log_);
  std::vector<AuvLogRow> auv_log = std::move(auv_log_);
  log_.clear();
  auv_log_.clear();
  RunResult r = result();
  r.log = std::move(log);
  r.auv_log = std::move(auv_log);
  return r;
}

}  // namespace uuvtrack
