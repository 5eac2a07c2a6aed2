#pragma once
/// The registry of AUV autopilots (auv_autopilot.h): controllers whose output is the fins' and
/// propeller's commands, for a vehicle with a hull. A scenario names one in `controllers:` as
/// it names a tracking controller (controller_registry.h); their gains are read the same way,
/// by section and key. Kept apart from the tracking controllers' registry: those output a
/// force on a DOF set, and everything that lists them (tuner, bindings, baselines) runs them on
/// any vehicle; an autopilot runs only on a torpedo AUV.

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "uuvtrack/control/auv_autopilot.h"
#include "uuvtrack/control/controller_registry.h"

namespace uuvtrack {

struct AutopilotType {
  /// Its name, summary and gain sections (each gain is read as one number; ControllerType's
  /// `make` and `check` are unused).
  ControllerType spec;
  /// An autopilot with these gains, in its initial state.
  std::function<std::unique_ptr<AuvAutopilot>(const GainValues&)> make;
};

/// The built-in autopilots: "depth-heading" (depth_heading_autopilot.h).
const std::vector<AutopilotType>& autopilot_registry();
/// The type of that name, or nullptr.
const AutopilotType* find_autopilot_type(std::string_view name);
/// "depth-heading, ..." for messages.
std::string autopilot_type_list();

/// An autopilot of config.type with config.gains (missing gains at their defaults). Throws
/// std::invalid_argument for a name that is not an autopilot.
std::unique_ptr<AuvAutopilot> make_autopilot(const std::string& type, const GainValues& gains);

}  // namespace uuvtrack
