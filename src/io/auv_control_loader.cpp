#include "io/auv_control_loader.h"

#include <fmt/format.h>

#include <string>
#include <vector>

#include "uuvtrack/actuation/fin_propeller_allocation.h"

namespace uuvtrack {

using namespace yaml_reading;

namespace {

/// kAuvControlFields' rules are the two the loader maps onto its checks.
constexpr bool rules_are_signs() {
  for (const AuvControlField& f : kAuvControlFields)
    if (f.rule != GainRule::kPositive && f.rule != GainRule::kNonNegative) return false;
  return true;
}
static_assert(rules_are_signs(), "kAuvControlFields: a rule other than kPositive, kNonNegative");

}  // namespace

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
  std::vector<std::string> keys{"dofs"};
  for (const AuvControlField& f : kAuvControlFields) keys.emplace_back(f.key);
  check_keys(w, node, keys);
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
  for (const AuvControlField& f : kAuvControlFields)
    if (node[f.key])
      c.*f.member = checked_number(w.child(f.key), node[f.key],
                                   f.rule == GainRule::kNonNegative ? kNonNegative : kPositive,
                                   f.expected);
  if (reference && reference->setpoint && !reference->setpoint->speed && c.dofs.contains(kX))
    fail(wd, dofs,
         "DOFs without x, or a setpoint with `speed` (m/s): the force controllers close x (the "
         "surge speed) and the setpoint gives only an rpm");
  return c;
}

}  // namespace uuvtrack
