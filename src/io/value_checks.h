#pragma once
// Magnitudes that overflow the model (issue 8, class 6): an initial pose of 1e308 m gives
// -inf and nan in the first control step. Checked at load time on the loaded scenario, with
// messages naming the key. Private to the library (not installed).

#include <yaml-cpp/yaml.h>

#include "uuvtrack/simulation/scenario.h"
#include "io/yaml_reading.h"

namespace uuvtrack::yaml_reading {

/// The largest |eta_i| and |eta_d_i| accepted, m or rad (1000 km; angles are wrapped).
inline constexpr double kMaxPose = 1e6;
/// The largest |nu_i| and |nu_d_i| accepted, m/s or rad/s.
inline constexpr double kMaxVelocity = 1e3;
/// The largest |tau_d_i(0)|, |delta_i(0)| and step value accepted, N, N m, m/s^2, rad/s^2.
inline constexpr double kMaxSignal = 1e9;

/// Throws InputError "<file>:<line>: key 'initial.eta[0]': value '1e308': expected a
/// magnitude of at most 1e+06 (m or rad) ..." for the first value beyond its bound.
void check_magnitudes(const Where& w, const YAML::Node& root, const Scenario& s);

}  // namespace uuvtrack::yaml_reading
