#pragma once
/// The closed loop's implementation: Simulation (simulation.h) holds one and steps it. Inside
/// the library, a study's runs in vector lanes (simulation_lanes.h) take its step in parts.
/// Private to the library.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uuvtrack/actuation/actuation.h"
#include "uuvtrack/control/tracking_error.h"
#include "uuvtrack/core/rk4.h"
#include "uuvtrack/environment/ocean_current.h"
#include "uuvtrack/environment/waves.h"
#include "uuvtrack/sensing/sensors.h"
#include "uuvtrack/simulation/metrics.h"
#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/simulation/simulation.h"
#include "simulation/disturbance_oscillators.h"
#include "simulation/navigation_loop.h"
#include "simulation/observer_truth_lanes.h"
#include "simulation/plant_lanes.h"
#include "simulation/shared_input_tables.h"

namespace uuvtrack {

namespace detail {
struct PlantStepTimes;  // a plant step's start, middle and end (loop_times.h)
}

/// A control period between its parts (SimulationLoop::begin_control and what follows it).
struct ControlPeriod {
  Attitude attitude;        ///< the plant's, at the control instant
  Attitude attitude_d;      ///< the Eq. 11 reference's (unused for other references)
  Vec6 eta_m, nu_m;         ///< the measurement
  TrackingError e;          ///< what the controller sees
  Vec6 tau_cmd, tau;        ///< the law's force; the force of the plant step (N, N m)
};

class SimulationLoop {
 public:
  /// Allocates everything the run needs (log storage included); step() then allocates nothing.
  /// `run_index` (with scenario.seed) seeds the current and the sensor noise: run i of a Monte
  /// Carlo study. The scenario must outlive the simulation. `shared` may hold this scenario's
  /// reference and/or disturbance precomputed (shared_inputs.h): the run reads them instead of
  /// computing them, with the same bits.
  SimulationLoop(const Scenario& scenario, const ControllerConfig& controller,
                 std::uint64_t run_index = 0, SharedInputs shared = {});
  /// The same with a controller of the caller's (e.g. a test's or a user's own) in place of the
  /// one `controller.type` names; the config still gives the name and the nominal model. Every
  /// controller is reset() here, so a controller object may serve run after run.
  SimulationLoop(const Scenario& scenario, const ControllerConfig& controller,
                 std::unique_ptr<Controller> custom, std::uint64_t run_index = 0,
                 SharedInputs shared = {});

  /// Advances one control period. Returns false once the horizon is reached or the run
  /// diverged (then it does nothing more).
  bool step();
  bool finished() const { return finished_; }
  double time() const { return static_cast<double>(k_) * period_; }

  /// Whether this run's plant steps can go in the lanes of one vector with other runs'
  /// (plant_lanes.h, simulation_lanes.h): one plant step per control period, no current. Any
  /// vehicle (runs in one group share their models' shape); thrusters are stepped by each run.
  bool plant_steps_in_lanes() const;
  /// step() in parts, for runs in lanes (simulation_lanes.h), so that several runs' laws and
  /// plant steps can be computed together between them:
  ///   begin_control(p)     the measurement and p.e, the tracking error the controller sees;
  ///   (the law)            p.tau_cmd = controller().compute(p.e), or the same from lanes;
  ///   apply_force(p)       p.tau, the force of the plant step;
  ///   record(p, truth)     the metrics and log row, with the observer's truth (below);
  ///   (the observer)       controller().applied(p.e, p.tau, control_period_s()), or lanes;
  ///   begin_plant_step(p)  the plant step's inputs;
  ///   end_period(x_next)   the state the plant step reached, and the rest of the period.
  /// end_period returns what step() returns. Together they give step()'s bits. begin_control
  /// only when plant_steps_in_lanes() and !finished(), end_period only after a
  /// begin_plant_step (each throws std::logic_error otherwise).
  /// With errors_given_later, p.e gets only its inputs: the caller computes eta_e, omega_e and
  /// Theta_e as this run would (tracking_error_lanes.h) before the law.
  void begin_control(ControlPeriod& p, bool errors_given_later = false);
  void actuate(ControlPeriod& p);
  /// actuate(p) in its two parts, so that runs in lanes can compute their observers' truths
  /// together between them (observer_truth_lanes.h): apply_force(p) gives p.tau, the force of
  /// the plant step; record(p, delta_true) the period's metrics and log row. actuate(p) is
  /// apply_force(p), then record(p, observer_truth(p)).
  void apply_force(ControlPeriod& p);
  /// The observer's truth that record needs this period: computed at observer_truth_inputs(p)
  /// (observer_truth.h) when needs_observer_truth(), else this period's delta.
  Vec6 observer_truth(const ControlPeriod& p) const;
  /// Whether this period's record needs the observer's truth computed: it logs a row or its
  /// controller has an observer, and the plant is not the controller's model (or the current or
  /// the waves act). Else the truth is this period's delta.
  bool needs_observer_truth() const;
  /// The state, force and delta the observer's truth is computed from (p's attitude and force).
  ObserverTruthInputs observer_truth_inputs(const ControlPeriod& p) const;
  void record(const ControlPeriod& p, const Vec6& delta_true);
  /// With deltas_given, in.delta_mid and in.delta_end are taken as they are: the caller
  /// computed them as this run would (oscillator_lanes.h, from disturbance_oscillators()).
  void begin_plant_step(const ControlPeriod& p, PlantStepInputs& in, bool deltas_given = false);
  bool end_period(const Vec12& x_next);
  Controller& controller() { return *controller_; }
  /// The run's disturbance when it is evaluated from shared oscillators, else nullptr.
  const OscillatorDisturbance* disturbance_oscillators() const {
    return shared_disturbance_ || !oscillator_disturbance_ ? nullptr : &*oscillator_disturbance_;
  }
  /// The control instant k of the period in progress (t = k T).
  long control_step() const { return k_; }
  /// The controller's own model.
  const VehicleModel& nominal() const { return nominal_; }
  double control_period_s() const { return period_; }
  /// The truth's model, plant step h (s).
  const VehicleModel& plant() const { return plant_; }
  double plant_step_s() const { return h_; }

  /// The result so far; call after the last step() for the whole run.
  RunResult result() const;
  /// The same with the log moved out instead of copied (a log is about 5 MB for the paper's
  /// run): call once, after the last step(); result() then has an empty log.
  RunResult take_result();

 private:
  void log_row(double t, const TrackingError& e, const Vec6& tau_cmd, const Vec6& tau,
               const Vec6& delta, const Vec6& delta_true, const Vec6& eta_m, const Vec6& nu_m);
  /// The plant's body acceleration at the state x_ (attitude its), under the force tau and
  /// delta_now_, in the current and the waves as the plant step sees them (m/s^2, rad/s^2).
  Vec6 plant_nu_dot(const Attitude& attitude, const Vec6& tau) const;
  /// The plant's body acceleration in the sea at time t (s): the water's velocity, the
  /// current's (NED, v_c) plus the waves' at the body, enters nu_r as the current does, and the
  /// waves' acceleration a_w its inertial force (M_A + Froude-Krylov) [R^T a_w; 0].
  Vec6 nu_dot_in_sea(const Attitude& attitude, const Vec12& x, const Vec6& tau,
                     const Vec6& delta, double t, const Vec6& v_c) const;
  /// The observer's truth at the state x_ under the applied force tau (observer_truth.h):
  /// delta_now_ itself when the plant is the controller's model and nothing else acts.
  Vec6 delta_true_now(const Attitude& attitude, const Vec6& tau) const;
  /// The reference at the current control instant k_ (time t; the final row at k_ = K).
  ReferenceSample reference_now(double t, const Attitude& attitude_d) const;
  /// The tracking error of the pose eta (attitude its sin and cos) and velocity nu at time t,
  /// in the controller's model, into e (only its inputs with inputs_only).
  void error_now(TrackingError& e, double t, const Vec6& eta, const Attitude& attitude,
                 const Vec6& nu, const Attitude& attitude_d, bool inputs_only = false) const;
  /// The control at t = k_ T (the plant's attitude there in p.attitude): measurement, tracking
  /// error, law, actuation, the control's metrics and log row; p.tau is the force of the first
  /// plant step.
  void control(ControlPeriod& p);
  /// The measurement and tracking error at t = k_ T, from p.attitude (only the error's inputs
  /// with inputs_only).
  void control_error(ControlPeriod& p, bool inputs_only = false);
  void navigate(double t, const Attitude& attitude);  ///< the estimator's control instant
  /// Integrates plant and reference over the control period from t = k_ T, the force of the
  /// first plant step `tau0` given (the later ones from the actuation), `attitude` the plant's
  /// at t. Returns false when the run diverged.
  bool integrate_period(const Vec6& tau0, Attitude attitude);
  /// The thrusters' metrics of the plant step about to be taken (nothing without thrusters).
  void note_thrust();
  /// delta at the middle and end of plant step n (times: its times).
  void disturbance_over(long n, const detail::PlantStepTimes& times, Vec6& delta_mid,
                        Vec6& delta_end) const;
  /// After plant step n reached x_: delta moves on, the Eq. 11 reference steps (unless it is
  /// shared), the state is checked and the errors taken. Returns false when the run diverged.
  bool after_plant_step(long n, const detail::PlantStepTimes& times, const Vec6& delta_end);
  /// The period's end: the force held, k_ moves on, the final row at the horizon. `ok`: the
  /// period did not diverge. Returns what step() returns.
  bool finish_period(bool ok);
  /// The desired pose at plant instant n, time t (the reference state, or the trajectory's
  /// pose).
  Vec6 eta_d_at(long n, double t) const;
  /// Checks the state at plant instant n (time t); on failure records why and stops the run.
  bool check_divergence(long n, double t);

  const Scenario& scenario_;
  std::shared_ptr<const SharedReference> shared_reference_;      ///< or nullptr: computed here
  std::shared_ptr<const SharedDisturbance> shared_disturbance_;  ///< or nullptr: computed here
  std::optional<OscillatorDisturbance> oscillator_disturbance_;   ///< delta from shared oscillators
  VehicleModel plant_;            ///< the truth
  VehicleModel nominal_;          ///< the controller's own model
  VehicleModel reference_model_;  ///< the model tau_d drives (Eq. 11 references)
  const Trajectory* trajectory_;  ///< a geometric reference, or nullptr for Eq. 11
  Vec6 mask_;
  std::string controller_name_;
  std::unique_ptr<Controller> controller_;
  std::uint64_t run_index_;
  Sensors sensors_;        ///< what the controller sees
  bool sensors_identity_;  ///< the controller sees the truth itself
  std::unique_ptr<NavigationLoop> navigation_;  ///< with an estimator: what the controller sees
  Actuation actuation_;    ///< delay, box, allocation, thruster dynamics
  OceanCurrent current_;   ///< nu_c, stepped at every plant step
  bool has_current_;
  std::optional<Waves> waves_;  ///< the sea, or none (a calm one)
  /// The plant is the controller's model and only delta acts: delta_true is delta.
  bool observer_truth_is_delta_;
  double period_;
  double h_;
  int substeps_;
  long control_steps_;
  int decimation_;
  long k_ = 0;
  Vec12 x_;         ///< plant state [eta; nu]
  Vec12 x_d_;       ///< Eq. 11 reference state [eta_d; nu_d] (zero for a trajectory)
  Vec6 delta_now_;  ///< delta at the current time (control instant, then each plant step)
  /// Between begin_plant_step and end_period: the plant step's delta at its end.
  std::optional<Vec6> delta_end_of_begun_period_;
  Vec6 tau_d_now_;  ///< tau_d at the current time
  Vec6 last_tau_ = Vec6::Zero(), last_tau_cmd_ = Vec6::Zero();
  Vec6 last_eta_m_ = Vec6::Zero(), last_nu_m_ = Vec6::Zero();
  MetricsAccumulator metrics_;
  ThrusterMetrics thruster_metrics_;
  long infeasible_count_ = 0, saturated_count_ = 0;
  std::vector<LogRow> log_;
  bool finished_ = false;
  RunStatus status_ = RunStatus::Ok;
  double diverged_at_s_ = 0;
  const char* divergence_cause_ = "";  ///< a literal: recording it must not allocate
  /// Which signal (tau_d, delta) and DOF was non-finite when the state became so, or "".
  std::string non_finite_signal(double t) const;
  std::string signal_cause_;  ///< set once, at a divergence a signal caused
};

}  // namespace uuvtrack
