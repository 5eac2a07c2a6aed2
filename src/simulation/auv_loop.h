#pragma once
/// The closed loop of a torpedo AUV (docs/auv.md): a vehicle with a hull, fins and a propeller
/// (auv_plant.h), an autopilot that commands them (auv_autopilot.h) and a setpoint or a path
/// (auv_reference.h, path_follower.h). At each control instant the sensors measure the true
/// pose and velocity, the path follower (if any) turns the measured position into the heading,
/// depth and speed references, and the autopilot into the fins' and propeller's commands; the
/// plant (pose, velocity and actuator states together) steps by RK4 at the plant step with the
/// commands and the current held over each step. It runs alone: the vector lanes
/// (simulation_lanes.h) batch the force-controlled vehicles only.
///
/// Its LogRow columns: eta, nu the true state; eta_d = [x_c, y_c, z_ref, 0, theta_d, psi_d]
/// with (x_c, y_c) the path's point nearest the vehicle (a setpoint: the vehicle's own x, y),
/// nu_d = [u_d, 0, 0, 0, 0, r_d]; tau the actuators' force, tau_cmd the force the commands
/// would give at the state; delta, z1, s zero. The metrics' pose error is eta - eta_d.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "uuvtrack/control/auv_autopilot.h"
#include "uuvtrack/control/controller_factory.h"
#include "uuvtrack/environment/ocean_current.h"
#include "uuvtrack/model/auv_plant.h"
#include "uuvtrack/reference/path_follower.h"
#include "uuvtrack/sensing/sensors.h"
#include "uuvtrack/simulation/metrics.h"
#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/simulation/simulation.h"
#include "simulation/auv_force_control.h"

namespace uuvtrack {

class AuvLoop {
 public:
  /// Throws std::invalid_argument when the scenario's vehicle has no hull, the controller is
  /// neither an autopilot nor a force controller with the scenario's `control:` DOFs
  /// (auv_force_control.h), or the vehicle lacks what it commands (a rudder, a stern plane, a
  /// propeller).
  AuvLoop(const Scenario& scenario, const ControllerConfig& controller, std::uint64_t run_index);
  // The force control refers to plant_'s fins and propeller: the loop stays where it is made.
  AuvLoop(const AuvLoop&) = delete;
  AuvLoop& operator=(const AuvLoop&) = delete;

  bool step();
  bool finished() const { return finished_; }
  double time() const { return static_cast<double>(k_) * period_; }
  RunResult result() const;
  RunResult take_result();

 private:
  struct Period {
    AutopilotReference reference;
    AutopilotCommand command;
    std::optional<PathFollowerOutput> path;
    Vec6 eta_m, nu_m, eta_d, nu_d;
  };
  void control(Period& p);
  AuvActuators commands_of(const AutopilotCommand& c) const;
  void log(const Period& p, double t);
  /// The period's eta_d with a setpoint's untracked x, y at the vehicle's own.
  Vec6 eta_d_now(const Period& p) const;
  void add_plant_step_metrics(double t, const Period& p);
  bool check_state(double t);

  const Scenario& scenario_;
  AuvPlant plant_;
  std::unique_ptr<AuvAutopilot> autopilot_;  // an autopilot's run, or
  std::unique_ptr<AuvForceControl> force_;   // a force controller's
  std::optional<PathFollower> path_;
  std::string controller_name_;
  std::uint64_t run_index_;
  Sensors sensors_;
  bool sensors_identity_;
  OceanCurrent current_;
  double period_, h_;
  int substeps_;
  long control_steps_;
  int decimation_;
  std::vector<int> role_;  // per actuator: 0 rudder, 1 stern plane, 2 propeller
  AuvState x_;
  AuvActuators c_;
  long k_ = 0;
  bool finished_ = false;
  RunStatus status_ = RunStatus::Ok;
  double diverged_at_s_ = 0;
  std::string divergence_cause_;
  MetricsAccumulator metrics_;
  Period last_;
  // actuator and path metrics
  std::vector<long> saturated_;
  std::vector<double> effort_;
  AuvAllocationMetrics allocation_metrics_;
  bool fin_saturated_ = false, fins_effective_ = true;  // the period's, for the log
  double settle_t_prev_ = -1, settle_e_prev_ = 0, settle_v_prev_ = 0;
  double cross_iae_ = 0, cross_ise_ = 0, vertical_ise_ = 0, settled_time_ = 0, cross_max_ = 0;
  double completed_at_ = std::nan("");
  std::vector<LogRow> log_;
  std::vector<AuvLogRow> auv_log_;
};

}  // namespace uuvtrack
