#pragma once
/// TorpedoHullParams (torpedo_hull_params.h) described once: the vehicle file's `hull:` keys.

#include <array>

#include "uuvtrack/model/torpedo_hull_params.h"
#include "uuvtrack/core/param_field.h"

namespace uuvtrack {

/// The vehicle file's `hull:` map, one row per key, in the order the loader reads and lists
/// them (core/param_field.h). rho and g are the vehicle's (its top-level keys), not the hull's.
inline constexpr auto kTorpedoHullFields = std::to_array<ParamField<TorpedoHullParams>>({
    {"length", &TorpedoHullParams::length, "m", FieldRule::kPositive,
     "the hull's length in m (> 0)"},
    {"diameter", &TorpedoHullParams::diameter, "m", FieldRule::kPositive,
     "the hull's diameter in m (> 0)"},
    {"r_G", &TorpedoHullParams::r_G, "m", FieldRule::kAny, "the CG from the CO, [x, y, z] in m"},
    {"r_B", &TorpedoHullParams::r_B, "m", FieldRule::kAny, "the CB from the CO, [x, y, z] in m"},
    {"added_roll_inertia_ratio", &TorpedoHullParams::added_roll_inertia_ratio, "",
     FieldRule::kNonNegative, "r44 >= 0 (A_44 = r44 I_x)"},
    {"zero_munk_terms", &TorpedoHullParams::zero_munk_terms, "", FieldRule::kAny, "true or false",
     true, 1},
    {"T_surge", &TorpedoHullParams::T_surge, "s", FieldRule::kPositive,
     "a time constant in s (> 0)"},
    {"T_sway", &TorpedoHullParams::T_sway, "s", FieldRule::kPositive,
     "a time constant in s (> 0)"},
    {"T_heave", &TorpedoHullParams::T_heave, "s", FieldRule::kPositive,
     "a time constant in s (> 0)"},
    {"zeta_roll", &TorpedoHullParams::zeta_roll, "", FieldRule::kNonNegative,
     "a relative damping ratio >= 0"},
    {"zeta_pitch", &TorpedoHullParams::zeta_pitch, "", FieldRule::kNonNegative,
     "a relative damping ratio >= 0"},
    {"T_yaw", &TorpedoHullParams::T_yaw, "s", FieldRule::kPositive, "a time constant in s (> 0)"},
    {"linear_damping_fade", &TorpedoHullParams::linear_damping_fade, "s/m",
     FieldRule::kNonNegative, "k >= 0 in s/m (D_L times exp(-k U_r))"},
    {"wetted_area_ratio", &TorpedoHullParams::wetted_area_ratio, "", FieldRule::kPositive,
     "S / (L d) > 0 (the lift-drag area's share)"},
    {"drag_coefficient", &TorpedoHullParams::drag_coefficient, "", FieldRule::kNonNegative,
     "a drag coefficient C_d >= 0"},
    {"cross_flow_strips", &TorpedoHullParams::cross_flow_strips, "", FieldRule::kWhole,
     "a whole number of strips from 1 to 1000", true, 20},
});

}  // namespace uuvtrack
