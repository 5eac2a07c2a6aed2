#pragma once
/// A scenario: everything one comparison run needs, as plain validated data.

#include <optional>
#include <string>
#include <vector>

#include "uuvtrack/controller_factory.h"
#include "uuvtrack/signal.h"
#include "uuvtrack/vehicle_model.h"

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

/// Initial actual and desired states.
struct InitialState {
  Vec5 eta = Vec5::Zero();    ///< m, rad
  Vec5 nu = Vec5::Zero();     ///< m/s, rad/s
  Vec5 eta_d = Vec5::Zero();  ///< m, rad
  Vec5 nu_d = Vec5::Zero();   ///< m/s, rad/s
};

struct Scenario {
  std::string name;
  std::string description;
  std::string file;          ///< where it was loaded from ("<string>" for text)
  std::string vehicle_file;  ///< where the vehicle was loaded from
  VehicleParameters vehicle;
  SimulationOptions simulation;
  InitialState initial;
  VectorSignal tau_d;           ///< reference input of Eq. 11, N and N m
  Disturbance disturbance;      ///< delta(t) and step windows
  std::optional<Vec5> tau_max;  ///< actuator limits |tau_i| <= tau_max_i (condition 3)
  std::vector<ControllerConfig> controllers;
  std::string source_text;  ///< the file's text as loaded (copied into output folders)

  /// The controller config of that name, or nullptr.
  const ControllerConfig* find_controller(const std::string& controller_name) const;
};

}  // namespace uuvtrack
