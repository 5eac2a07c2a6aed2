#include "uuvtrack/control/autopilot_registry.h"

#include <stdexcept>

#include "uuvtrack/control/depth_heading_autopilot.h"

namespace uuvtrack {

const std::vector<AutopilotType>& autopilot_registry() {
  static const std::vector<AutopilotType> types{depth_heading_autopilot_type()};
  return types;
}

const AutopilotType* find_autopilot_type(std::string_view name) {
  for (const AutopilotType& t : autopilot_registry())
    if (t.spec.name == name) return &t;
  return nullptr;
}

std::string autopilot_type_list() {
  std::string list;
  for (const AutopilotType& t : autopilot_registry())
    list += (list.empty() ? "" : ", ") + t.spec.name;
  return list;
}

std::unique_ptr<AuvAutopilot> make_autopilot(const std::string& type, const GainValues& gains) {
  const AutopilotType* t = find_autopilot_type(type);
  if (!t) throw std::invalid_argument("'" + type + "' is not an AUV autopilot (expected one of: " +
                                      autopilot_type_list() + ")");
  GainValues all = t->spec.defaults();
  for (const GainValues::Entry& e : gains.entries()) all.set(e.section, e.key, e.value);
  return t->make(all);
}

}  // namespace uuvtrack
