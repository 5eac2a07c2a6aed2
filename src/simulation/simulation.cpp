#include "simulation/simulation_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <optional>

#include <Eigen/Geometry>

#include "model/vehicle_dynamics.h"
#include "model/vehicle_rhs.h"
#include "simulation/auv_loop.h"
#include "simulation/observer_truth.h"
#include "simulation/loop_times.h"

namespace uuvtrack {

namespace {

using detail::stack;

Vec6 linear(const Vec3& v) {
  Vec6 out = Vec6::Zero();
  out.head<3>() = v;
  return out;
}

const Vec6 kNanVector = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());

}  // namespace

SimulationLoop::SimulationLoop(const Scenario& scenario, const ControllerConfig& controller,
                       std::uint64_t run_index, SharedInputs shared)
    : SimulationLoop(scenario, controller, make_controller(controller), run_index,
                     std::move(shared)) {
}

SimulationLoop::SimulationLoop(const Scenario& scenario, const ControllerConfig& controller,
                       std::unique_ptr<Controller> custom, std::uint64_t run_index,
                       SharedInputs shared)
    : scenario_(scenario),
      shared_reference_(std::move(shared.reference)),
      shared_disturbance_(std::move(shared.disturbance)),
      plant_(scenario.vehicle),
      nominal_(controller.model),
      reference_model_(scenario.reference.model),
      trajectory_(scenario.reference.trajectory.get()),
      mask_(scenario.dofs().mask()),
      controller_name_(controller.name),
      controller_(std::move(custom)),
      run_index_(run_index),
      sensors_(scenario.sensors, scenario.seed, run_index),
      sensors_identity_(scenario.sensors.is_identity()),
      actuation_(scenario.vehicle.thrusters, scenario.tau_max, scenario.actuator_delay,
                 scenario.dofs()),
      current_(scenario.environment.current, scenario.seed, run_index),
      has_current_(!scenario.environment.current.is_zero()),
      observer_truth_is_delta_(!has_current_ && !scenario.environment.waves &&
                               detail::same_dynamics(scenario.vehicle, controller.model)),
      period_(scenario.simulation.control_period_s),
      h_(scenario.simulation.plant_step_s),
      substeps_(scenario.simulation.substeps()),
      control_steps_(scenario.simulation.control_steps()),
      decimation_(scenario.simulation.log_decimation),
      x_(stack(scenario.initial.eta.cwiseProduct(mask_), scenario.initial.nu.cwiseProduct(mask_))),
      x_d_(trajectory_ ? Vec12::Zero()
                       : stack(scenario.initial.eta_d.cwiseProduct(mask_),
                               scenario.initial.nu_d.cwiseProduct(mask_))),
      delta_now_(scenario.disturbance(0.0).cwiseProduct(mask_)),
      tau_d_now_(scenario.reference.tau_d(0.0).cwiseProduct(mask_)),
      metrics_(scenario.simulation.settling_time_s, scenario.tau_max,
               controller_ && controller_->disturbance_estimate() != nullptr) {
  if (!controller_) throw std::invalid_argument("Simulation: no controller");
  if (scenario.vehicle.hull)
    throw std::invalid_argument("vehicle '" + scenario.vehicle.name +
                                "' is a torpedo AUV: it runs in the AUV loop with an autopilot "
                                "(Simulation, simulate), not with a force controller");
  if (scenario.environment.waves) waves_.emplace(*scenario.environment.waves, scenario.seed, run_index);
  controller_->reset();  // a caller's controller may have run before: every run starts afresh
  if (scenario.estimator)
    navigation_ = std::make_unique<NavigationLoop>(
        scenario.navigation, *scenario.estimator, scenario.seed, run_index,
        scenario.initial.eta.cwiseProduct(mask_), scenario.initial.nu.cwiseProduct(mask_),
        scenario.simulation.horizon_s);
  thruster_metrics_.max_abs_force = ThrustVector::Zero(actuation_.thrusters());
  log_.reserve(static_cast<size_t>(control_steps_ / decimation_ + 2));
  if (shared_reference_ &&
      shared_reference_->eta_d.size() != static_cast<size_t>(control_steps_ * substeps_ + 1))
    throw std::invalid_argument("Simulation: shared inputs of another horizon or step");
  if (shared_disturbance_ &&
      shared_disturbance_->delta.size() !=
          static_cast<size_t>(2 * control_steps_ * substeps_ + 1))
    throw std::invalid_argument("Simulation: shared inputs of another horizon or step");
  if (!shared_disturbance_ && shared.oscillators) {
    oscillator_disturbance_.emplace(scenario.disturbance, mask_, std::move(shared.oscillators));
    if (oscillator_disturbance_->times() != static_cast<size_t>(2 * control_steps_ * substeps_ + 1))
      throw std::invalid_argument("Simulation: shared inputs of another horizon or step");
  }
  if (check_divergence(0, 0.0))
    metrics_.add_error(0.0, pose_error(x_.head<6>(), eta_d_at(0, 0.0)));
}

Vec6 SimulationLoop::eta_d_at(long n, double t) const {
  if (shared_reference_) return shared_reference_->eta_d[static_cast<size_t>(n)];
  if (trajectory_) return trajectory_->at(t).eta_d.cwiseProduct(mask_);
  return x_d_.head<6>();
}

ReferenceSample SimulationLoop::reference_now(double t, const Attitude& attitude_d) const {
  if (shared_reference_) return shared_reference_->sample[static_cast<size_t>(k_)];
  if (!trajectory_)
    return model_reference_sample(reference_model_, x_d_.head<6>(), attitude_d, x_d_.tail<6>(),
                                  tau_d_now_);
  return detail::masked_sample(*trajectory_, t, mask_);
}

void SimulationLoop::error_now(TrackingError& e, double t, const Vec6& eta, const Attitude& attitude,
                           const Vec6& nu, const Attitude& attitude_d, bool inputs_only) const {
  if (inputs_only)
    set_tracking_error_inputs(e, nominal_, t, eta, attitude, nu, reference_now(t, attitude_d));
  else
    set_tracking_error(e, nominal_, t, eta, attitude, nu, reference_now(t, attitude_d));
}

bool SimulationLoop::step() {
  if (finished_) return false;
  ControlPeriod p;
  p.attitude = Attitude(Vec6(x_.head<6>()));
  control(p);
  return finish_period(integrate_period(p.tau, p.attitude));
}

// Runs alone: several plant steps per control period, a current or waves (their forces are not
// in lanes), an estimator (its sensors and filter step with its plant).
bool SimulationLoop::plant_steps_in_lanes() const {
  return substeps_ == 1 && !has_current_ && !navigation_ && !waves_;
}

void SimulationLoop::note_thrust() {
  if (!actuation_.has_thrusters()) return;
  const ThrustVector& f = actuation_.force();
  thruster_metrics_.thrust_effort += h_ * f.cwiseAbs().sum();
  thruster_metrics_.max_abs_force = thruster_metrics_.max_abs_force.cwiseMax(f.cwiseAbs());
}

void SimulationLoop::begin_control(ControlPeriod& p, bool errors_given_later) {
  if (finished_ || !plant_steps_in_lanes())
    throw std::logic_error("SimulationLoop::begin_control: a finished run, or one not for lanes");
  p.attitude = Attitude(Vec6(x_.head<6>()));
  control_error(p, errors_given_later);
}

void SimulationLoop::begin_plant_step(const ControlPeriod& p, PlantStepInputs& in,
                                  bool deltas_given) {
  note_thrust();
  in.attitude = p.attitude;
  in.x = x_;
  in.tau = p.tau;
  in.delta_start = delta_now_;
  if (!deltas_given)
    disturbance_over(k_ * substeps_, detail::plant_step_times(k_, 0, substeps_, period_, h_),
                     in.delta_mid, in.delta_end);
  delta_end_of_begun_period_ = in.delta_end;
}

bool SimulationLoop::end_period(const Vec12& x_next) {
  if (!delta_end_of_begun_period_)
    throw std::logic_error("SimulationLoop::end_period: no plant step begun");
  const Vec6 delta_end = *delta_end_of_begun_period_;
  delta_end_of_begun_period_.reset();
  x_ = x_next;
  return finish_period(after_plant_step(k_ * substeps_,
                                        detail::plant_step_times(k_, 0, substeps_, period_, h_),
                                        delta_end));
}

void SimulationLoop::control(ControlPeriod& p) {
  control_error(p);
  p.tau_cmd = controller_->compute(p.e);
  actuate(p);
  controller_->applied(p.e, p.tau, period_);
}

void SimulationLoop::control_error(ControlPeriod& p, bool inputs_only) {
  const double t = time();
  const Vec6 eta = x_.head<6>(), nu = x_.tail<6>();
  p.attitude_d = trajectory_ || shared_reference_ ? Attitude() : Attitude(x_d_.head<6>());

  // What the controller sees: the measurement, or the truth itself (the same bits) when the
  // sensors are clean. Noise on a DOF outside the vehicle's set is dropped.
  p.eta_m = eta, p.nu_m = nu;
  if (navigation_) {
    navigate(t, p.attitude);
    p.eta_m = navigation_->eta_hat().cwiseProduct(mask_);
    p.nu_m = navigation_->nu_hat().cwiseProduct(mask_);
    error_now(p.e, t, p.eta_m, Attitude(p.eta_m), p.nu_m, p.attitude_d, inputs_only);
    return;
  }
  if (!sensors_identity_) {
    p.eta_m = sensors_.measure_pose(eta).cwiseProduct(mask_);
    p.nu_m = sensors_.measure_velocity(nu).cwiseProduct(mask_);
  }
  if (sensors_identity_)
    error_now(p.e, t, eta, p.attitude, nu, p.attitude_d, inputs_only);
  else
    error_now(p.e, t, p.eta_m, Attitude(p.eta_m), p.nu_m, p.attitude_d, inputs_only);
}

void SimulationLoop::navigate(double t, const Attitude& attitude) {
  // The true motion at the control instant: nu_dot from the plant with the force and delta of
  // now (in the current, as the plant integrates it).
  NavigationTruth truth;
  truth.eta = x_.head<6>();
  truth.nu = x_.tail<6>();
  const Vec6 v_c = linear(current_.velocity_ned());
  if (waves_) {
    // In a sea: the plant's acceleration with the waves' force, and the velocity through the
    // water that moves with the waves.
    truth.nu_dot = plant_nu_dot(attitude, last_tau_);
    const Vec6 v_water = v_c + linear(waves_->at(t, truth.eta.head<3>()).velocity);
    truth.water_velocity_body = (truth.nu - plant_.J_inv_times(attitude, v_water)).head<3>();
  } else {
    const Vec12 x_dot =
        detail::vehicle_rhs_in_current(plant_, attitude, x_, x_, last_tau_, delta_now_, v_c);
    truth.nu_dot = x_dot.tail<6>();
    truth.water_velocity_body = (truth.nu - plant_.J_inv_times(attitude, v_c)).head<3>();
  }
  navigation_->step(t, truth);
}

void SimulationLoop::actuate(ControlPeriod& p) {
  apply_force(p);
  record(p, observer_truth(p));
}

Vec6 SimulationLoop::observer_truth(const ControlPeriod& p) const {
  return needs_observer_truth() ? delta_true_now(p.attitude, p.tau) : delta_now_;
}

void SimulationLoop::apply_force(ControlPeriod& p) {
  actuation_.command(p.tau_cmd);
  // The force over the first plant step of the period: without thrusters (or with thrusters
  // that follow at once) the force of the whole period; with thruster dynamics, B f after
  // their first step. The observer is told this force, as it was told the boxed tau.
  p.tau = actuation_.step(h_);
  if (actuation_.has_thrusters()) {
    const AllocationResult& a = actuation_.allocation();
    thruster_metrics_.max_residual_norm =
        std::max(thruster_metrics_.max_residual_norm, a.residual.norm());
    infeasible_count_ += a.feasible ? 0 : 1;
    saturated_count_ += a.saturated > 0 ? 1 : 0;
  }
}

bool SimulationLoop::needs_observer_truth() const {
  return !observer_truth_is_delta_ &&
         (k_ % decimation_ == 0 || controller_->disturbance_estimate() != nullptr);
}

ObserverTruthInputs SimulationLoop::observer_truth_inputs(const ControlPeriod& p) const {
  return {&p.attitude, x_.data() + 6, p.tau.data(), delta_now_.data()};
}

void SimulationLoop::record(const ControlPeriod& p, const Vec6& delta_true) {
  const bool logs = k_ % decimation_ == 0;
  const Vec6* z1 = controller_->disturbance_estimate();
  if (logs) {
    const double t = time();
    if (sensors_identity_ && !navigation_) {
      log_row(t, p.e, p.tau_cmd, p.tau, delta_now_, delta_true, p.eta_m, p.nu_m);
    } else {
      // The logged errors are the true state's (the controller's are from its measurement).
      TrackingError truth;
      error_now(truth, t, x_.head<6>(), p.attitude, x_.tail<6>(), p.attitude_d);
      log_row(t, truth, p.tau_cmd, p.tau, delta_now_, delta_true, p.eta_m, p.nu_m);
    }
  }
  if (z1 != nullptr) metrics_.add_observer_error(*z1 - delta_true);
  metrics_.add_control(p.tau_cmd, p.tau, period_);
  last_tau_cmd_ = p.tau_cmd;
  last_eta_m_ = p.eta_m;
  last_nu_m_ = p.nu_m;
}

bool SimulationLoop::finish_period(bool ok) {
  last_tau_ = actuation_.applied();
  ++k_;
  if (!ok) return false;
  if (k_ >= control_steps_) {
    // Final row at the horizon: the state reached, the last force held, the last measurement.
    const double t_end = time();
    const Vec6 eta_end = x_.head<6>(), nu_end = x_.tail<6>();
    TrackingError e_end;
    error_now(e_end, t_end, eta_end, Attitude(eta_end), nu_end,
              trajectory_ || shared_reference_ ? Attitude() : Attitude(x_d_.head<6>()));
    log_row(t_end, e_end, last_tau_cmd_, last_tau_, delta_now_,
            delta_true_now(Attitude(eta_end), last_tau_),
            sensors_identity_ && !navigation_ ? eta_end : last_eta_m_,
            sensors_identity_ && !navigation_ ? nu_end : last_nu_m_);
    finished_ = true;
    return false;
  }
  return true;
}

bool SimulationLoop::integrate_period(const Vec6& tau0, Attitude attitude) {
  // The plant with RK4, the force held over each plant step; delta at the RK stages (start,
  // middle and end of each step; the end value is the next step's start value). The current is
  // held over the plant step and stepped after it. The Eq. 11 reference is integrated alongside
  // (tau_d at the same stages) unless it is shared. The step times are plant_step_times(k_, j),
  // as for the shared inputs.
  Vec12 x_start = x_;
  Vec6 tau = tau0;
  Vec6 v_c = linear(current_.velocity_ned());
  const auto plant_in_current = [&](const Vec12& x, const Vec6& delta) {
    return detail::vehicle_rhs_in_current(plant_, attitude, x_start, x, tau, delta, v_c);
  };
  for (int j = 0; j < substeps_; ++j) {
    const long n = k_ * substeps_ + j;  // the plant instant at the step's start
    if (j > 0) {
      x_start = x_;
      attitude = Attitude(x_start.head<6>());
      tau = actuation_.step(h_);
    }
    note_thrust();
    const detail::PlantStepTimes times = detail::plant_step_times(k_, j, substeps_, period_, h_);
    Vec6 delta_mid, delta_end;
    disturbance_over(n, times, delta_mid, delta_end);
    if (waves_) {
      // The sea at each RK stage's time and position (the current held over the step).
      struct Stage {
        Vec6 delta;
        double t;
      };
      const auto plant_in_sea = [&](const Vec12& x, const Stage& s) {
        const Attitude a(attitude, x_start.head<6>(), x.head<6>());
        return detail::stack(plant_.J_times(a, x.tail<6>()),
                             nu_dot_in_sea(a, x, tau, s.delta, s.t, v_c));
      };
      x_ = rk4_step_with_input(plant_in_sea, x_, h_, Stage{delta_now_, times.start},
                               Stage{delta_mid, times.mid}, Stage{delta_end, times.end});
      if (has_current_) {
        current_.step(h_);
        v_c = linear(current_.velocity_ned());
      }
    } else if (has_current_) {
      x_ = rk4_step_with_input(plant_in_current, x_, h_, delta_now_, delta_mid, delta_end);
      current_.step(h_);
      v_c = linear(current_.velocity_ned());
    } else {
      x_ = plant_.rk4_step(attitude, x_, tau, delta_now_, delta_mid, delta_end, h_);
    }
    if (!after_plant_step(n, times, delta_end)) return false;
  }
  return true;
}

Vec6 SimulationLoop::nu_dot_in_sea(const Attitude& attitude, const Vec12& x, const Vec6& tau,
                                   const Vec6& delta, double t, const Vec6& v_c) const {
  const WaveKinematics w = waves_->at(t, x.head<3>());
  const Vec6 nu = x.tail<6>();
  const Vec6 nu_r = nu - plant_.J_inv_times(attitude, v_c + linear(w.velocity));
  // The water's acceleration in the body frame; the force that accelerates the displaced water
  // (Froude-Krylov: rho V a = (B / g) a, acting at the centre of buoyancy) and the added mass.
  const Vec6 a_body = plant_.J_inv_times(attitude, linear(w.acceleration));
  const VehicleParameters& p = plant_.parameters();
  const Vec3 froude_krylov = (p.B / kGravity) * a_body.head<3>();
  Vec6 tau_waves = p.M_A * a_body;
  tau_waves.head<3>() += froude_krylov;
  tau_waves.tail<3>() += p.r_B.cross(froude_krylov);
  return plant_.nu_dot(attitude, nu, nu_r, tau + tau_waves.cwiseProduct(mask_), delta);
}

Vec6 SimulationLoop::plant_nu_dot(const Attitude& attitude, const Vec6& tau) const {
  const Vec6 nu = x_.tail<6>();
  if (waves_)
    return nu_dot_in_sea(attitude, x_, tau, delta_now_, time(),
                         has_current_ ? linear(current_.velocity_ned()) : Vec6::Zero());
  if (!has_current_) return plant_.nu_dot(attitude, nu, tau, delta_now_);
  const Vec6 nu_r = nu - plant_.J_inv_times(attitude, linear(current_.velocity_ned()));
  return plant_.nu_dot(attitude, nu, nu_r, tau, delta_now_);
}

Vec6 SimulationLoop::delta_true_now(const Attitude& attitude, const Vec6& tau) const {
  if (observer_truth_is_delta_) return delta_now_;  // the same, to rounding: the same bits
  return detail::observer_truth(nominal_, attitude, x_.tail<6>(), tau,
                                plant_nu_dot(attitude, tau));
}

void SimulationLoop::disturbance_over(long n, const detail::PlantStepTimes& times, Vec6& delta_mid,
                                  Vec6& delta_end) const {
  if (shared_disturbance_) {
    delta_mid = shared_disturbance_->delta[static_cast<size_t>(2 * n + 1)];
    delta_end = shared_disturbance_->delta[static_cast<size_t>(2 * n + 2)];
  } else if (oscillator_disturbance_) {
    delta_mid = oscillator_disturbance_->at(static_cast<size_t>(2 * n + 1), times.mid);
    delta_end = oscillator_disturbance_->at(static_cast<size_t>(2 * n + 2), times.end);
  } else {
    delta_mid = scenario_.disturbance(times.mid).cwiseProduct(mask_);
    delta_end = scenario_.disturbance(times.end).cwiseProduct(mask_);
  }
}

bool SimulationLoop::after_plant_step(long n, const detail::PlantStepTimes& times,
                                  const Vec6& delta_end) {
  delta_now_ = delta_end;
  if (!trajectory_ && !shared_reference_)
    detail::eq11_reference_step(reference_model_, scenario_.reference.tau_d, mask_, h_,
                                times.mid, times.end, x_d_, tau_d_now_);
  if (!check_divergence(n + 1, times.end)) return false;
  metrics_.add_error(times.end, pose_error(x_.head<6>(), eta_d_at(n + 1, times.end)));
  return true;
}

void SimulationLoop::log_row(double t, const TrackingError& e, const Vec6& tau_cmd, const Vec6& tau,
                         const Vec6& delta, const Vec6& delta_true, const Vec6& eta_m,
                         const Vec6& nu_m) {
  LogRow row;
  row.t = t;
  row.eta = x_.head<6>();
  row.nu = x_.tail<6>();
  row.eta_d = e.reference.eta_d;
  if (trajectory_)
    row.nu_d = nominal_.J_inv_times(Attitude(e.reference.eta_d), e.reference.eta_d_dot);
  else
    row.nu_d = shared_reference_ ? shared_reference_->nu_d[static_cast<size_t>(k_)]
                                 : Vec6(x_d_.tail<6>());
  row.eta_e = e.eta_e;
  row.omega_e = e.omega_e;
  row.tau = tau;
  row.tau_cmd = tau_cmd;
  row.delta = delta;
  row.delta_true = delta_true;
  const Vec6* z1 = controller_->disturbance_estimate();
  row.z1 = z1 ? *z1 : kNanVector;
  row.s = controller_->s();
  row.f = actuation_.force();
  if (actuation_.has_thrusters()) row.residual = actuation_.allocation().residual;
  row.v_c = current_.velocity_ned();
  if (waves_) {
    const WaveKinematics w = waves_->at(t, x_.head<3>());
    row.wave_elevation = w.elevation;
    row.v_w = w.velocity;
  }
  row.eta_m = eta_m;
  row.nu_m = nu_m;
  if (navigation_) navigation_->fill(row.estimation);
  if (log_.size() < log_.capacity()) log_.push_back(row);  // never reallocates in the loop
}

bool SimulationLoop::check_divergence(long n, double t) {
  const char* cause = nullptr;
  const Vec6 eta_d = eta_d_at(n, t);
  const bool reference_finite = shared_reference_
                                    ? shared_reference_->finite[static_cast<size_t>(n)] != 0
                                    : eta_d.allFinite() && x_d_.allFinite();
  // The reference first: a plant that follows an infeasible reference fails with it.
  if (!reference_finite) {
    cause = "the reference became non-finite (NaN or Inf): the reference's fault";
    signal_cause_ = non_finite_signal(t);  // its input tau_d may be to blame
  } else if (std::abs(eta_d[kTheta]) >= kPitchLimitRad)
    cause =
        "the desired |theta_d| reached 89 deg, where J(eta_d) is singular: the reference's "
        "fault, not the controller's";
  else if (!x_.allFinite()) {
    cause = "the state became non-finite (NaN or Inf)";
    signal_cause_ = non_finite_signal(t);  // a signal may be to blame (once, at divergence)
  } else if (std::abs(x_[kTheta]) >= kPitchLimitRad)
    cause = "|theta| reached 89 deg, where J(eta) is singular";
  if (cause == nullptr) return true;
  status_ = RunStatus::Diverged;
  diverged_at_s_ = t;
  divergence_cause_ = cause;
  finished_ = true;
  return false;
}

std::string SimulationLoop::non_finite_signal(double t) const {
  const double t0 = std::max(0.0, t - h_);
  const auto blame = [&](const char* what, const VectorSignal& s) -> std::string {
    const std::optional<NonFiniteSample> f = first_non_finite(s, t0, t);
    if (!f) return "";
    return non_finite_text(what, s, *f, kPoseNames[static_cast<size_t>(f->index)]) +
           ", and the state then became non-finite";
  };
  std::string cause = blame("reference input tau_d", scenario_.reference.tau_d);
  if (cause.empty()) cause = blame("disturbance delta", scenario_.disturbance.delta);
  return cause;
}

RunResult SimulationLoop::result() const {
  RunResult r;
  r.controller = controller_name_;
  r.dofs = scenario_.dofs();
  r.status = status_;
  r.diverged_at_s = diverged_at_s_;
  r.divergence_cause = signal_cause_.empty() ? divergence_cause_ : signal_cause_;
  r.run_index = run_index_;
  r.delta_true_computed = !observer_truth_is_delta_;
  r.metrics = metrics_.finish();
  r.thruster_metrics = thruster_metrics_;
  if (navigation_) {
    r.estimation = navigation_->finish();
    r.measurements = navigation_->measurements();
  }
  if (k_ > 0) {
    r.thruster_metrics.fraction_infeasible =
        static_cast<double>(infeasible_count_) / static_cast<double>(k_);
    r.thruster_metrics.fraction_saturated =
        static_cast<double>(saturated_count_) / static_cast<double>(k_);
  }
  r.log = log_;
  return r;
}

RunResult SimulationLoop::take_result() {
  std::vector<LogRow> log = std::move(log_);
  log_.clear();
  RunResult r = result();  // everything but the log, which is moved, not copied
  r.log = std::move(log);
  return r;
}

Simulation::Simulation(const Scenario& scenario, const ControllerConfig& controller,
                       std::uint64_t run_index, SharedInputs shared) {
  if (scenario.vehicle.hull)
    auv_ = std::make_unique<AuvLoop>(scenario, controller, run_index);
  else
    loop_ = std::make_unique<SimulationLoop>(scenario, controller, run_index, std::move(shared));
}

Simulation::Simulation(const Scenario& scenario, const ControllerConfig& controller,
                       std::unique_ptr<Controller> custom, std::uint64_t run_index,
                       SharedInputs shared)
    : loop_(std::make_unique<SimulationLoop>(scenario, controller, std::move(custom), run_index,
                                             std::move(shared))) {}

Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

bool Simulation::step() { return auv_ ? auv_->step() : loop_->step(); }
bool Simulation::finished() const { return auv_ ? auv_->finished() : loop_->finished(); }
double Simulation::time() const { return auv_ ? auv_->time() : loop_->time(); }
RunResult Simulation::result() const { return auv_ ? auv_->result() : loop_->result(); }
RunResult Simulation::take_result() { return auv_ ? auv_->take_result() : loop_->take_result(); }

RunResult simulate(const Scenario& scenario, const ControllerConfig& controller,
                   std::uint64_t run_index, SharedInputs shared) {
  if (scenario.vehicle.hull) {  // a torpedo AUV and its autopilot: their own loop
    const auto start = std::chrono::steady_clock::now();
    AuvLoop sim(scenario, controller, run_index);
    while (sim.step()) {
    }
    RunResult r = sim.take_result();
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
  return simulate(scenario, controller, make_controller(controller), run_index,
                  std::move(shared));
}

RunResult simulate(const Scenario& scenario, const ControllerConfig& controller,
                   std::unique_ptr<Controller> custom, std::uint64_t run_index,
                   SharedInputs shared) {
  const auto start = std::chrono::steady_clock::now();
  SimulationLoop sim(scenario, controller, std::move(custom), run_index, std::move(shared));
  while (sim.step()) {
  }
  RunResult r = sim.take_result();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace uuvtrack
