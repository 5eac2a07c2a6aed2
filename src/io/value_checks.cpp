#include "io/value_checks.h"

#include <fmt/format.h>

#include <cmath>

namespace uuvtrack::yaml_reading {

namespace {

/// The node of `node[key]` (or `node` itself when absent or not a map).
YAML::Node child_or(const YAML::Node& node, const char* key) {
  if (!node) return YAML::Node();  // absent: a null node (an invalid one throws on Mark())
  if (node.IsMap() && node[key]) return node[key];
  return node;
}

/// `node[i]` when it is a list that long, else `node`.
YAML::Node item_or(const YAML::Node& node, size_t i) {
  if (!node) return YAML::Node();
  if (node.IsSequence() && node.size() > i) return node[i];
  return node;
}

/// The components of v on the DOF set (the k-th written value is DOF dofs[k]).
void bounded(const Where& w, const YAML::Node& node, const Vec6& v, DofSet dofs, double bound,
             const char* unit) {
  for (int k = 0; k < dofs.size(); ++k)
    if (!(std::abs(v[dofs[k]]) <= bound))
      fail(w.index(static_cast<size_t>(k)), item_or(node, static_cast<size_t>(k)),
           fmt::format("a magnitude of at most {:g} ({}): larger values overflow the model", bound,
                       unit));
}

}  // namespace

void check_magnitudes(const Where& w, const YAML::Node& root, const Scenario& s) {
  const DofSet d = s.dofs();
  const Where wi = w.child("initial");
  const YAML::Node initial = root["initial"];
  bounded(wi.child("eta"), child_or(initial, "eta"), s.initial.eta, d, kMaxPose, "m or rad");
  bounded(wi.child("eta_d"), child_or(initial, "eta_d"), s.initial.eta_d, d, kMaxPose, "m or rad");
  bounded(wi.child("nu"), child_or(initial, "nu"), s.initial.nu, d, kMaxVelocity, "m/s or rad/s");
  bounded(wi.child("nu_d"), child_or(initial, "nu_d"), s.initial.nu_d, d, kMaxVelocity,
          "m/s or rad/s");
  const YAML::Node reference = root["reference"];
  bounded(w.child("reference.tau_d"), child_or(reference, "tau_d"), s.reference.tau_d(0.0), d,
          kMaxSignal, "N or N m, at t = 0");
  const YAML::Node disturbance = root["disturbance"];
  bounded(w.child("disturbance.delta"), child_or(disturbance, "delta"), s.disturbance.delta(0.0), d,
          kMaxSignal, "m/s^2 or rad/s^2, at t = 0");
  const YAML::Node steps = child_or(disturbance, "steps");
  for (size_t k = 0; k < s.disturbance.steps.size(); ++k)
    bounded(w.child("disturbance.steps").index(k).child("value"),
            child_or(item_or(steps, k), "value"), s.disturbance.steps[k].value, d, kMaxSignal,
            "m/s^2 or rad/s^2");
}

}  // namespace uuvtrack::yaml_reading
