#pragma once
/// The closed loop of one controller on one scenario (docs/plant.md has the block diagram).
/// At each control instant the sensors measure the true state (noise, bias, sample-and-hold,
/// delay: sensors.h), the controller, with its own nominal model, turns the measurement and the
/// reference into tau_cmd, and the actuation (actuator delay, tau_max box, thrust allocation and
/// thruster dynamics: actuation.h) turns that into the generalized force the plant receives.
/// The plant (the scenario's vehicle, the truth, in the ocean current through nu_r = nu - nu_c
/// at every RK stage) and an Eq. 11 reference are integrated with RK4 at the plant step, the
/// force held over each plant step (delta and tau_d evaluated at every RK stage). A geometric
/// reference is evaluated where it is needed. Metrics are taken at every plant step on the
/// true state. Without any plant section (no thrusters, current, sensors or delay) this is
/// version 0.1's loop, bit for bit.
///
/// Randomness (current, sensor noise) is seeded from the scenario's `seed` and the run index
/// (random_streams.h): a run is reproducible bit for bit.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uuvtrack/actuation/thrusters.h"
#include "uuvtrack/control/controller.h"
#include "uuvtrack/core/types.h"
#include "uuvtrack/model/auv_plant.h"
#include "uuvtrack/sensing/eskf.h"
#include "uuvtrack/simulation/metrics.h"
#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/simulation/shared_inputs.h"

namespace uuvtrack {

/// The estimator's columns of a logged sample (docs/navigation.md).
struct EstimationLog {
  Vec15 variance = Vec15::Zero();  ///< the ESKF covariance's diagonal (error-state units^2)
  /// The latest innovation of each aiding sensor: DVL u v w (m/s), depth (m), compass (rad),
  /// USBL n e d (m); NaN before its first measurement.
  Eigen::Matrix<double, kLoggedInnovations, 1> innovation =
      Eigen::Matrix<double, kLoggedInnovations, 1>::Zero();
  double nees = 0;  ///< of the estimated error states against the truth (15, or 15 + aiding biases)
};

/// An aiding sensor's bias as the filter estimated it, at the run's end.
struct AidingBiasResult {
  bool estimated = false;  ///< a state of the filter (estimator.eskf.aiding_biases)
  int axes = 1;            ///< DVL 3 (body u v w, m/s); depth 1 (m), compass 1 (rad)
  Vec3 estimate = Vec3::Zero(), sigma = Vec3::Zero(), truth = Vec3::Zero();
};

/// What the estimator did over a run.
struct EstimationMetrics {
  Vec6 rms_eta = Vec6::Zero();  ///< RMS of eta_hat - eta at control instants (angles wrapped)
  Vec6 rms_nu = Vec6::Zero();   ///< RMS of nu_hat - nu
  double mean_nees = 0;         ///< over control instants
  int nees_dimension = kErrorStates;
  /// Per aiding sensor (dvl, depth, compass, usbl): measurements received, rejected by the
  /// gate, too late for the history, and the mean NIS of the accepted ones (NaN for none).
  std::array<AidingStatistics, 4> sensors{};
  /// The DVL's, depth sensor's and compass's biases (in that order), when estimated.
  std::array<AidingBiasResult, 3> aiding_biases{};
};

/// One aiding measurement as the run's estimator received it: when it was valid and when it
/// arrived, its value, and what the filter did with it (NAME.measurements.csv).
struct MeasurementRecord {
  AidingMeasurement measurement;
  MeasurementOutcome outcome;
};

/// One logged sample (see docs/output-format.md for the columns and units).
/// 6-vectors; components outside the run's DOF set are 0.
/// eta, nu, eta_e and omega_e are the true state's; eta_m, nu_m what the controller measured.
struct LogRow {
  double t = 0;
  Vec6 eta, eta_d, nu, nu_d, eta_e, omega_e, tau, tau_cmd, delta, z1, s;
  /// The observer's truth: the true inertial acceleration less what the controller's model
  /// predicts from the state and the applied force (m/s^2, rad/s^2). It is delta where the
  /// plant is the controller's model and only delta acts (the paper's conditions).
  Vec6 delta_true = Vec6::Zero();
  ThrustVector f;  ///< thruster forces over the next plant step, N (no thrusters: empty)
  Vec6 residual = Vec6::Zero();  ///< the allocation's tau_req - B f_cmd on the DOF set, N, N m
  Vec3 v_c = Vec3::Zero();       ///< the current's NED velocity, m/s
  double wave_elevation = 0;     ///< the sea surface above the vehicle's (x, y), m (up)
  Vec3 v_w = Vec3::Zero();       ///< the waves' water velocity at the body, NED, m/s
  Vec6 eta_m = Vec6::Zero();     ///< measured pose, m, rad (with an estimator: eta_hat)
  Vec6 nu_m = Vec6::Zero();      ///< measured velocity, m/s, rad/s (with an estimator: nu_hat)
  EstimationLog estimation;      ///< with an estimator
};

/// What the thrusters did in a run (all zero without thrusters).
struct ThrusterMetrics {
  double thrust_effort = 0;        ///< int sum_i |f_i| dt over plant steps, N s
  double max_residual_norm = 0;    ///< max over control periods of |tau_req - B f_cmd| (N, N m)
  double fraction_infeasible = 0;  ///< share of control periods whose tau_req was infeasible
  double fraction_saturated = 0;   ///< share of control periods with a thruster at a limit
  ThrustVector max_abs_force;      ///< max |f_i| per thruster, N
};

/// A torpedo AUV's columns of a logged sample (docs/auv.md), beside its LogRow.
struct AuvLogRow {
  AuvActuators actuators;  ///< the fins' deflections (rad), then the propeller's rpm
  AuvActuators commands;   ///< their commands (unsaturated, as the autopilot gave them)
  double psi_d = 0;    ///< the guidance's (or setpoint's) heading reference, rad (continuous)
  double theta_d = 0;  ///< the depth loop's pitch reference, rad
  double u_d = 0;      ///< surge speed reference, m/s (NaN: the propeller holds an rpm)
  // path following only (else 0)
  double cross_track = 0;     ///< y_e, m (> 0: right of the path)
  double vertical_track = 0;  ///< z - z_path, m (> 0: below)
  double along_path = 0;      ///< distance along the path, m
  double crab_angle = 0;      ///< the guidance's crab compensation, rad
  int leg = 0;                ///< the active leg (0-based)
  // a force controller's allocation only (docs/auv.md, "Force controllers")
  bool fin_saturated = false;  ///< a fin's command was clamped at its limit this period
  bool fins_effective = true;  ///< the speed was at least the fins' minimum speed
};

/// What a force controller's allocation did on a torpedo AUV (times in s, counted by control
/// periods).
struct AuvAllocationMetrics {
  double min_fin_speed = 0;              ///< m/s: below it the fins cannot act (held at zero)
  double fin_saturation_time_s = 0;      ///< a fin's command clamped at its limit
  double propeller_saturation_time_s = 0;  ///< the rpm clamped at its limit
  double fins_ineffective_time_s = 0;    ///< below min_fin_speed
};

/// What a path-following run did (docs/auv.md). Cross-track figures count from the settling
/// distance along the path on; time integrals over plant steps (trapezoidal).
struct PathMetrics {
  double settling_distance = 0;      ///< m along the path
  double leg_settling_distance = 0;  ///< m along each leg (the turns onto the legs left out)
  double cross_track_IAE = 0;        ///< int |y_e| dt after settling, m s
  double cross_track_RMS = 0;        ///< m, after settling
  double max_abs_cross_track = 0;    ///< m, after settling
  double vertical_track_RMS = 0;     ///< m, after settling
  double time_to_complete_s = 0;     ///< when the last waypoint was reached (NaN: not reached)
  bool completed = false;
};

/// What a torpedo AUV's actuators did.
struct AuvMetrics {
  std::vector<std::string> actuators;  ///< their log names (delta_r, delta_s, n, ...)
  std::vector<double> fraction_saturated;  ///< share of control periods with the command beyond the limit
  std::vector<double> effort;  ///< int |a| dt per actuator (rad s, rpm s)
  std::optional<PathMetrics> path;
  std::optional<AuvAllocationMetrics> allocation;  ///< a force controller's run
};

enum class RunStatus { Ok, Diverged };

struct RunResult {
  std::string controller;       ///< the controller's name in the scenario
  DofSet dofs = DofSet::all();  ///< the vehicle's DOF set: which components mean something
  RunStatus status = RunStatus::Ok;
  double diverged_at_s = 0;      ///< when status is Diverged
  std::string divergence_cause;  ///< when status is Diverged
  std::uint64_t run_index = 0;   ///< with the scenario's seed, seeds the random processes
  Metrics metrics;
  /// Whether delta_true was computed (a current, waves, or a controller's model that is not
  /// the plant): then it may differ from delta and the CSV has its columns.
  bool delta_true_computed = false;
  ThrusterMetrics thruster_metrics;
  std::optional<EstimationMetrics> estimation;  ///< with an estimator
  /// With an estimator: every aiding measurement that arrived, in arrival order.
  std::vector<MeasurementRecord> measurements;
  std::optional<AuvMetrics> auv;                ///< a torpedo AUV's run
  std::vector<LogRow> log;
  std::vector<AuvLogRow> auv_log;  ///< a torpedo AUV's run: one per log row
  double wall_time_s = 0;
};

/// Pitch beyond which a run counts as diverged: J(eta) is singular at 90 deg.
inline constexpr double kPitchLimitRad = 89.0 * 3.14159265358979323846 / 180.0;

class SimulationLoop;  // the loop's implementation (private to the library)
class AuvLoop;         // a torpedo AUV's loop (private to the library)

/// A torpedo AUV's actuator columns, in its plant's order (fins in the file's order, then the
/// propeller): a fin named rudder is delta_r, one named stern_plane delta_s, another fin
/// delta_<name>; the propeller n. Empty for a vehicle without a hull.
std::vector<std::string> auv_actuator_columns(const VehicleParameters& vehicle);

/// One run, stepped a control period at a time.
class Simulation {
 public:
  /// Allocates everything the run needs (log storage included); step() then allocates nothing.
  /// A vehicle with a hull (a torpedo AUV) runs its own loop (docs/auv.md) with the autopilot
  /// `controller.type` names (autopilot_registry.h).
  /// `run_index` (with scenario.seed) seeds the current and the sensor noise: run i of a Monte
  /// Carlo study. The scenario must outlive the simulation. `shared` may hold this scenario's
  /// reference and/or disturbance precomputed (shared_inputs.h): the run reads them instead of
  /// computing them, with the same bits.
  Simulation(const Scenario& scenario, const ControllerConfig& controller,
             std::uint64_t run_index = 0, SharedInputs shared = {});
  /// The same with a controller of the caller's (e.g. a test's or a user's own) in place of the
  /// one `controller.type` names; the config still gives the name and the nominal model. Every
  /// controller is reset() here, so a controller object may serve run after run.
  Simulation(const Scenario& scenario, const ControllerConfig& controller,
             std::unique_ptr<Controller> custom, std::uint64_t run_index = 0,
             SharedInputs shared = {});
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  ~Simulation();

  /// Advances one control period. Returns false once the horizon is reached or the run
  /// diverged (then it does nothing more).
  bool step();
  bool finished() const;
  /// The time reached, s.
  double time() const;

  /// The result so far; call after the last step() for the whole run.
  RunResult result() const;
  /// The same with the log moved out instead of copied (a log is about 5 MB for the paper's
  /// run): call once, after the last step(); result() then has an empty log.
  RunResult take_result();

 private:
  std::unique_ptr<SimulationLoop> loop_;  // the vehicles a force drives
  std::unique_ptr<AuvLoop> auv_;          // or a torpedo AUV
};

/// Runs one controller of the scenario to the end (or to divergence), timing it.
RunResult simulate(const Scenario& scenario, const ControllerConfig& controller,
                   std::uint64_t run_index = 0,
                   SharedInputs shared = {});
/// The same with a controller of the caller's in place of the one `controller.type` names.
RunResult simulate(const Scenario& scenario, const ControllerConfig& controller,
                   std::unique_ptr<Controller> custom, std::uint64_t run_index = 0,
                   SharedInputs shared = {});

}  // namespace uuvtrack
