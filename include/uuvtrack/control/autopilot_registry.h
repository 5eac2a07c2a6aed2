#pragma once
/// The registry of AUV autopilots (auv_autopilot.h): controllers whose output is the fins' and
/// propeller's commands, for a vehicle with a hull. A scenario names one in `controllers:` as
/// it names a tracking controller (controller_registry.h); their gains are read the same way,
/// by section and key. Kept apart from the tracking controllers' registry: those output a
/// force on a DOF set, and everything that lists them (tuner, bindings, baselines) runs them on
/// any vehicle; an autopilot runs only on a torpedo AUV.

#include <algorithm>
#include <array>
#include <cstddef>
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

/// One gain of an autopilot's parameters struct, described once, in a table next to the struct
/// (kDepthHeadingGainFields in control/depth_heading_autopilot.h): its section and key, the
/// member that holds it (one number: the loader reads a scalar onto every DOF, the autopilot
/// takes the first), and what a GainSpec says of it. The struct's default is the gain's
/// default, a quarter and four times that its tuning bounds. The registry's sections
/// (autopilot_sections), the struct from a scenario's values (autopilot_params_from) and so
/// metrics.json's gains read this table: a new gain is a member and a row, nothing else.
template <class Params>
struct AutopilotGainField {
  const char* section;
  const char* key;
  double Params::*member;
  GainRule rule;
  const char* unit;
  const char* description;
};

/// The registry's gain sections of an autopilot: one GainSpec per row of `fields`, the sections
/// in the order their first rows come, the gains in their rows' order.
template <class Params, size_t N>
std::vector<GainSectionSpec> autopilot_sections(
    const std::array<AutopilotGainField<Params>, N>& fields) {
  const Params defaults{};
  std::vector<GainSectionSpec> sections;
  for (const AutopilotGainField<Params>& f : fields) {
    auto section = std::find_if(sections.begin(), sections.end(),
                                [&f](const GainSectionSpec& s) { return s.name == f.section; });
    if (section == sections.end()) section = sections.insert(sections.end(), {f.section, {}});
    const double value = defaults.*f.member;
    section->gains.push_back({f.key, f.rule, value, f.unit, value / 4, value * 4, "",
                              f.description});
  }
  return sections;
}

/// The parameters struct from an autopilot's gain values (all present): each gain's first DOF.
template <class Params, size_t N>
Params autopilot_params_from(const GainValues& values,
                             const std::array<AutopilotGainField<Params>, N>& fields) {
  Params params{};
  for (const AutopilotGainField<Params>& f : fields)
    params.*f.member = values.at(f.section, f.key)[0];
  return params;
}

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
