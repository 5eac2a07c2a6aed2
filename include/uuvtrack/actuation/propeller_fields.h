#pragma once
/// PropellerParams (propeller.h) described once: the vehicle file's `propeller:` keys.

#include <array>

#include "uuvtrack/actuation/propeller.h"
#include "uuvtrack/core/param_field.h"

namespace uuvtrack {

/// The vehicle file's `propeller:` map, one row per member, in the order the loader lists them
/// (core/param_field.h). The loader reads the slopes its own way: kt_slope and kq_slope, or
/// the point kt_max, kq_max at j_max (PVS's form), after kq0.
inline constexpr auto kPropellerFields = std::to_array<ParamField<PropellerParams>>({
    {"diameter", &PropellerParams::diameter, "m", FieldRule::kPositive,
     "the propeller's diameter in m (> 0)"},
    {"kt0", &PropellerParams::kt0, "", FieldRule::kPositive, "K_T at J = 0 (> 0)"},
    {"kt_slope", &PropellerParams::kt_slope, "", FieldRule::kOwn,
     "dK_T/dJ (or give kt_max, kq_max at j_max)"},
    {"kq0", &PropellerParams::kq0, "", FieldRule::kNonNegative, "K_Q at J = 0 (>= 0)"},
    {"kq_slope", &PropellerParams::kq_slope, "", FieldRule::kOwn,
     "dK_Q/dJ (or give kt_max, kq_max at j_max)"},
    {"wake_fraction", &PropellerParams::wake_fraction, "", FieldRule::kFraction,
     "w in [0, 1) (V_a = (1 - w) U)", true, 0},
    {"thrust_deduction", &PropellerParams::thrust_deduction, "", FieldRule::kFraction,
     "t in [0, 1) (X = (1 - t) T)", true, 0},
    {"roll_moment_factor", &PropellerParams::roll_moment_factor, "", FieldRule::kAny,
     "k_K, the share of the torque felt in roll (K = k_K Q)", true, 1},
    {"max_rpm", &PropellerParams::max_rpm, "rpm", FieldRule::kPositive,
     "the largest shaft speed in rpm (> 0)"},
    {"time_constant", &PropellerParams::time_constant, "s", FieldRule::kPositive,
     "a time constant in s (> 0)"},
});

}  // namespace uuvtrack
