#pragma once
/// FinParams (fin.h) described once: the keys of a fin of the vehicle file's `fins:`.

#include <array>

#include "uuvtrack/actuation/fin.h"
#include "uuvtrack/core/param_field.h"

namespace uuvtrack {

/// A fin of the vehicle file's `fins:` list, one row per member, in the order the loader reads
/// and lists them (core/param_field.h). The loader reads the name (unique among the fins) and
/// the deflection limit (max_deflection in rad or max_deflection_deg) its own way.
inline constexpr auto kFinFields = std::to_array<ParamField<FinParams>>({
    {"name", &FinParams::name, "", FieldRule::kOwn, "a name for the fin (e.g. rudder)"},
    {"position", &FinParams::position, "m", FieldRule::kAny,
     "the fin's position from the CO, [x, y, z] in m"},
    {"axis", &FinParams::axis, "", FieldRule::kAny,
     "the hinge axis, a unit vector [x, y, z] perpendicular to x"},
    {"area", &FinParams::area, "m²", FieldRule::kPositive, "the fin's area in m^2 (> 0)"},
    {"lift_slope", &FinParams::lift_slope, "1/rad", FieldRule::kPositive,
     "C_L,delta in 1/rad (> 0)"},
    {"max_deflection", &FinParams::max_deflection, "rad", FieldRule::kOwn,
     "a deflection limit above 0 and below 90 deg"},
    {"time_constant", &FinParams::time_constant, "s", FieldRule::kPositive,
     "a time constant in s (> 0)"},
});

}  // namespace uuvtrack
