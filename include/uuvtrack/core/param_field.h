#pragma once
/// One field of a parameters struct, described once, in a table next to the struct, for every
/// place that reads or shows it: the vehicle loader (its key, the check on its value and the
/// message for one that breaks it, its default when the key may be left out) and the Python
/// bindings (its key, its value, its unit). The AUV's hull, fins and propeller have theirs
/// (kTorpedoHullFields in model/torpedo_hull_fields.h, kFinFields in actuation/fin_fields.h,
/// kPropellerFields in actuation/propeller_fields.h): a new number is a member and a row.

#include <string>
#include <variant>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// What a number read under the field's own key must be. A Vec3 is three numbers, a bool
/// true or false, whatever the rule.
enum class FieldRule {
  kOwn,          ///< the loader reads it its own way (a name, a choice of keys, a derived value)
  kAny,          ///< any finite number
  kPositive,     ///< > 0
  kNonNegative,  ///< >= 0
  kFraction,     ///< in [0, 1)
  kWhole,        ///< a whole number from 1 to 1000
};

template <class Params>
struct ParamField {
  using Member = std::variant<double Params::*, int Params::*, bool Params::*, Vec3 Params::*,
                              std::string Params::*>;
  const char* key;   ///< its key in the vehicle file's map and in Python
  Member member;
  const char* unit;  ///< UTF-8, "" for a pure number
  FieldRule rule;
  const char* expected;   ///< the loader's "expected ..." (for a missing key too)
  bool optional = false;  ///< may be left out: then it is `fallback`
  double fallback = 0;
};

}  // namespace uuvtrack
