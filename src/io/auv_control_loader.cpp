#include "io/auv_control_loader.h"

#include <fmt/format.h>

#include "uuvtrack/actuation/fin_propeller_allocation.h"

namespace uuvtrack {

using namespace yaml_reading;

DofSet auv_reachable_dofs(const VehicleParameters& v) {
  unsigned bits = v.propeller ? 1u << kX : 0u;
  for (const FinParams& f : v.fins) bits |= 1u << fin_moment_dof(f);
  return DofSet::from_bits(bits);
}

std::string auv_reach_text(DofSet dofs) {
  std::string out;
  for (int i = 0; i < dofs.size(); ++i) {
    const int d = dofs[i];
    out += i == 0 ? "" : (i + 1 == dofs.size() ? " and " : ", ");
    out += d == kX ? "x (the propeller)" : d == kTheta ? "theta (the stern planes)" : "psi (the rudder)";
  }
  return out.empty() ? "nothing" : out;
}

AuvControlSpec auv_control(const Where& w, const YAML::Node& node, const VehicleParameters& v,
                           const AuvReferenceSpec* reference) {
  require_map(w, node);
  check_keys(w, node, {"dofs", "min_fin_speed", "heading_filter", "depth_gain",
                       "depth_integral_time", "depth_filter"});
  AuvControlSpec c;
  const Where wd = w.child("dofs");
  const YAML::Node dofs = node["dofs"];
  if (!dofs) fail_missing(w, node, "dofs", "the DOFs the force controllers close, e.g. [x, theta, psi]");
  const std::string expected = "a non-empty list of DOF names in order, e.g. [x, theta, psi]";
  if (!dofs.IsSequence() || dofs.size() == 0) fail(wd, dofs, expected);
  unsigned bits = 0;
  for (size_t k = 0; k < dofs.size(); ++k) {
    const std::string name = dofs[k].IsScalar() ? dofs[k].Scalar() : "";
    int dof = -1;
    for (int i = 0; i < kMaxDofs; ++i)
      if (kPoseNames[static_cast<size_t>(i)] == name) dof = i;
    if (dof < 0 || (bits >> dof) != 0) fail(wd, dofs, expected);
    bits |= 1u << dof;
  }
  c.dofs = DofSet::from_bits(bits);
  const DofSet reach = auv_reachable_dofs(v);
  std::string unreachable;
  int count = 0;
  for (int d : c.dofs)
    if (!reach.contains(d)) {
      unreachable += (unreachable.empty() ? "" : ", ") + std::string(kPoseNames[static_cast<size_t>(d)]);
      ++count;
    }
  if (!unreachable.empty())
    fail(wd, dofs,
         fmt::format("DOFs the actuators of the torpedo AUV '{}' reach by a force: its fins and "
                     "propeller reach {}; {} unreachable (y and z are reached through guidance, "
                     "phi not at all)",
                     v.name, auv_reach_text(reach), unreachable + (count > 1 ? " are" : " is")));
  const auto number = [&](const char* key, double& out, const char* what) {
    if (node[key]) out = checked_number(w.child(key), node[key], kPositive, what);
  };
  if (node["min_fin_speed"])
    c.min_fin_speed = checked_number(w.child("min_fin_speed"), node["min_fin_speed"], kNonNegative,
                                     "a speed >= 0 (m/s) below which the fins cannot act");
  number("heading_filter", c.heading_filter, "a natural frequency > 0 (rad/s)");
  number("depth_gain", c.depth_gain, "a gain > 0 (rad/m)");
  number("depth_integral_time", c.depth_integral_time, "a time > 0 (s)");
  number("depth_filter", c.depth_filter, "a natural frequency > 0 (rad/s)");
  if (reference && reference->setpoint && !reference->setpoint->speed && c.dofs.contains(kX))
    fail(wd, dofs,
         "DOFs without x, or a setpoint with `speed` (m/s): the force controllers close x (the "
         "surge speed) and the setpoint gives only an rpm");
  return c;
}

}  // namespace uuvtrack
