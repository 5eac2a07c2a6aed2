#pragma once
/// A scenario: everything one comparison run needs, as plain validated data.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uuvtrack/control/controller_factory.h"
#include "uuvtrack/actuation/actuation.h"
#include "uuvtrack/environment/ocean_current.h"
#include "uuvtrack/sensing/eskf.h"
#include "uuvtrack/sensing/navigation_sensors.h"
#include "uuvtrack/sensing/sensors.h"
#include "uuvtrack/core/signal.h"
#include "uuvtrack/reference/auv_reference.h"
#include "uuvtrack/reference/trajectory.h"
#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack {

/// Time steps and output options.
struct SimulationOptions {
  double horizon_s = 60.0;         ///< T, s
  double plant_step_s = 1e-3;      ///< RK4 step of plant and reference, s
  double control_period_s = 1e-3;  ///< controller sample time, a whole multiple of the step, s
  int log_decimation = 10;         ///< log every n-th control instant
  double settling_time_s = 10.0;   ///< max |error| is taken after this time, s

  /// Plant steps per control period.
  int substeps() const;
  /// Number of control periods in the horizon.
  long control_steps() const;
};

/// Initial actual and desired states (6-vectors; components outside the DOF set are 0).
struct InitialState {
  Vec6 eta = Vec6::Zero();    ///< m, rad
  Vec6 nu = Vec6::Zero();     ///< m/s, rad/s
  Vec6 eta_d = Vec6::Zero();  ///< m, rad (Eq. 11 reference only)
  Vec6 nu_d = Vec6::Zero();   ///< m/s, rad/s (Eq. 11 reference only)
};

/// The desired trajectory: a geometric one given as a function of time, or the paper's
/// Eq. 11 (a vehicle model driven by tau_d from initial.eta_d, initial.nu_d).
struct ReferenceSpec {
  std::shared_ptr<const Trajectory> trajectory;  ///< set: a geometric reference
  VectorSignal tau_d;                            ///< Eq. 11 input, N and N m
  VehicleParameters model;  ///< the model tau_d drives: the scenario's vehicle as written
  std::string model_file;   ///< where that model came from
  /// A torpedo AUV's setpoint or path (auv_reference.h); then trajectory is null and tau_d zero.
  std::optional<AuvReferenceSpec> auv;
};

/// The scenario's `estimator: {eskf: {...}}` (docs/navigation.md): the filter's parameters
/// (by default those matching the navigation sensors) and the error of its initial estimate
/// against the true initial state.
struct EstimatorSpec {
  EskfParams eskf;
  Vec15 initial_error = Vec15::Zero();  ///< [dp m, dv m/s, dtheta rad, db_a, db_g]
};

/// A torpedo AUV's force controllers (`control:`, docs/auv.md "Force controllers"): the DOFs
/// they close, and the outer loops that give their references.
struct AuvControlSpec {
  /// A subset of x (surge, through the propeller), theta (pitch, the stern planes) and psi
  /// (yaw, the rudder).
  DofSet dofs = DofSet::from_bits(0b110001);
  double min_fin_speed = 0.3;   ///< m/s: below it the fins are held at zero (they cannot act)
  double heading_filter = 0.3;  ///< rad/s, omega of the heading reference filter
  double depth_gain = 0.1;      ///< rad/m, Kp_z of theta_d = Kp_z ((z - z_d) + z_int / T_z)
  double depth_integral_time = 100.0;  ///< s, T_z
  double depth_filter = 0.02;   ///< rad/s, the depth command's low-pass filter (z_d)
};

/// One number of AuvControlSpec, described once: its key under `control:`, its member, its
/// unit, its rule (kPositive or kNonNegative) and the loader's "expected ..." for a value that
/// breaks it. The loader takes its keys, checks and messages from kAuvControlFields: a new
/// number is a member and a row.
struct AuvControlField {
  const char* key;
  double AuvControlSpec::*member;
  const char* unit;
  GainRule rule;
  const char* expected;
};

/// AuvControlSpec's numbers (all optional, at the struct's defaults), in the loader's order.
inline constexpr auto kAuvControlFields = std::to_array<AuvControlField>({
    {"min_fin_speed", &AuvControlSpec::min_fin_speed, "m/s", GainRule::kNonNegative,
     "a speed >= 0 (m/s) below which the fins cannot act"},
    {"heading_filter", &AuvControlSpec::heading_filter, "rad/s", GainRule::kPositive,
     "a natural frequency > 0 (rad/s)"},
    {"depth_gain", &AuvControlSpec::depth_gain, "rad/m", GainRule::kPositive,
     "a gain > 0 (rad/m)"},
    {"depth_integral_time", &AuvControlSpec::depth_integral_time, "s", GainRule::kPositive,
     "a time > 0 (s)"},
    {"depth_filter", &AuvControlSpec::depth_filter, "rad/s", GainRule::kPositive,
     "a natural frequency > 0 (rad/s)"},
});

struct Scenario {
  std::string name;
  std::string description;
  std::string file;           ///< where it was loaded from ("<string>" for text)
  std::string vehicle_file;   ///< where the vehicle was loaded from
  VehicleParameters vehicle;  ///< the plant: the truth the controllers do not see
  SimulationOptions simulation;
  InitialState initial;
  ReferenceSpec reference;
  Disturbance disturbance;        ///< delta(t) and step windows
  std::optional<Vec6> tau_max;    ///< actuator limits |tau_i| <= tau_max_i (condition 3)
  std::uint64_t seed = 0;         ///< seeds every random process (docs/plant.md, random_streams.h)
  int actuator_delay = 0;         ///< commands applied this many control periods late
  EnvironmentParams environment;  ///< the ocean current
  SensorParams sensors;           ///< what the controller measures (default: the truth)
  NavigationSensorParams navigation;    ///< sensors.imu, dvl, depth, compass, usbl
  std::optional<EstimatorSpec> estimator;  ///< set: the controller sees the ESKF's estimate
  std::vector<ControllerConfig> controllers;
  /// A torpedo AUV's `control:` (only with a hull): its force controllers' DOFs and outer loops.
  std::optional<AuvControlSpec> auv_control;
  std::string source_text;  ///< the file's text as loaded (copied into output folders)
  /// What loading found suspicious but not wrong, one "file:line: key 'W': ..." each (W far
  /// from m g without a stated reason): printed as "warning: ...", listed in metrics.json.
  std::vector<std::string> warnings;

  DofSet dofs() const { return vehicle.dofs; }

  /// The controller config of that name, or nullptr.
  const ControllerConfig* find_controller(const std::string& controller_name) const;
};

}  // namespace uuvtrack
