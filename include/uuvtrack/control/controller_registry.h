#pragma once
/// The controller registry: one entry per controller type, with its name, its gain sections
/// and keys (each gain's rule, default, unit and tuning bounds) and its factory. The scenario
/// loader, the results writer, the tuner and the bindings learn a controller's gains here, so
/// that adding a controller is one header/source pair (which defines its ControllerType) and
/// one line in src/control/controller_registry.cpp (or one register_controller() call at run time).

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "uuvtrack/control/controller.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// What values a gain may take.
enum class GainRule {
  kPositive,            ///< > 0
  kNonNegative,         ///< >= 0
  kOpenUnitInterval,    ///< in (0, 1)
  kOddPositiveInteger,  ///< 1, 3, 5, ... (fixed when tuning)
};

/// One gain of a section: one number per DOF.
struct GainSpec {
  std::string key;  ///< its key in the section, e.g. "kappa"
  GainRule rule = GainRule::kPositive;
  double default_value = 1.0;  ///< on every DOF
  std::string unit;            ///< e.g. "1/s", "m/s^2 and rad/s^2"
  double lower = 0.0;          ///< tuning bounds, within the rule
  double upper = 1.0;
  std::string expected;     ///< the loader's "expected ..." for a value that breaks the rule;
                            ///< empty: the rule's own text (rule_text)
  std::string description;  ///< one line, for docs and reports

  bool allows(double v) const;
  /// What a value must be, as the loader's messages say it.
  std::string expected_text() const;
  bool is_integer() const { return rule == GainRule::kOddPositiveInteger; }
};

/// A gain section of a controller's body, e.g. `ntsmc: {p, q, k, alpha, kappa}`.
struct GainSectionSpec {
  std::string name;
  std::vector<GainSpec> gains;
};

/// A controller's gains, each per DOF, by section and key, in the registry's order.
class GainValues {
 public:
  struct Entry {
    std::string section;
    std::string key;
    Vec6 value;
  };

  /// The value of section.key; throws std::out_of_range when absent.
  const Vec6& at(std::string_view section, std::string_view key) const;
  /// Sets (or adds, at the end) section.key.
  void set(std::string_view section, std::string_view key, const Vec6& value);
  bool contains(std::string_view section, std::string_view key) const;
  const std::vector<Entry>& entries() const { return entries_; }

  /// The same entries in the same order with equal values.
  friend bool operator==(const GainValues& a, const GainValues& b);

 private:
  std::vector<Entry> entries_;
};

/// One gain of a law's gains struct, described once, in a table next to the struct (e.g.
/// kNtsmcGainFields in control/laws/ntsmc.h): its key, the member that holds it, and what a
/// GainSpec says of it. The struct's default (on the first DOF) is the gain's default. The
/// registry's section (gain_section), the struct from a scenario's values (gains_from) and the
/// Python classes all read this table: a new gain is a member and a row, nothing else.
template <class Gains>
struct GainField {
  const char* key;
  Vec6 Gains::*member;
  GainRule rule;
  const char* unit;
  double lower;  ///< tuning bounds, within the rule
  double upper;
  const char* expected;  ///< as GainSpec::expected ("" for the rule's own text)
  const char* description;
};

/// The registry's section `name` of a gains struct: one GainSpec per row of `fields`, in order.
template <class Gains, size_t N>
GainSectionSpec gain_section(std::string name, const std::array<GainField<Gains>, N>& fields) {
  const Gains defaults{};
  GainSectionSpec section{std::move(name), {}};
  for (const GainField<Gains>& f : fields)
    section.gains.push_back({f.key, f.rule, (defaults.*f.member)[0], f.unit, f.lower, f.upper,
                             f.expected, f.description});
  return section;
}

/// The gains struct of section `section` from a controller's gain values (all present).
template <class Gains, size_t N>
Gains gains_from(const GainValues& values, std::string_view section,
                 const std::array<GainField<Gains>, N>& fields) {
  Gains gains{};
  for (const GainField<Gains>& f : fields) gains.*f.member = values.at(section, f.key);
  return gains;
}

/// A rule between gains that a section check cannot express (NTSMC's 1 < q/p < 2).
struct GainIssue {
  std::string section;  ///< where the loader reports it
  std::string key;
  std::string expected;  ///< "q/p in (1, 2) (got ...)"
};

/// One controller type.
struct ControllerType {
  std::string name;     ///< the type's name in scenarios, e.g. "pid"
  std::string summary;  ///< one line
  std::vector<GainSectionSpec> sections;
  /// A controller with these gains (all of the type's keys are present), not yet reset.
  std::function<std::unique_ptr<Controller>(const GainValues&)> make;
  /// Optional: a rule between gains, checked on the DOF set after each section is read.
  std::function<std::optional<GainIssue>(const GainValues&, DofSet)> check;
  /// Its name in legends, consoles and reports, e.g. "Computed torque"; empty: `name`.
  std::string display_name = "";
  /// Whose default gains these are: "paper" (the FDO-NTSMC paper prints them) or "uuvtrack"
  /// (ours: the paper gives none for this law).
  std::string defaults_by = "uuvtrack";

  /// display_name, or name when it has none.
  const std::string& shown_name() const { return display_name.empty() ? name : display_name; }

  /// Every gain at its default.
  GainValues defaults() const;
  /// The spec of section.key, or nullptr.
  const GainSpec* find(std::string_view section, std::string_view key) const;
};

/// Every controller type, the built-in ones first (fdo-ntsmc, ntsmc, bsmc, pid,
/// computed-torque, ismc, super-twisting, adrc), then those registered at run time. Safe to
/// read from any thread at any time: a registration makes a new list and leaves the old one,
/// and the types in it, valid and unchanged (a reader keeps the list it was given).
const std::vector<ControllerType>& controller_registry();

/// The type of that name, or nullptr.
const ControllerType* find_controller_type(std::string_view name);

/// Adds a type (e.g. a user's controller, see examples/). Throws std::invalid_argument when
/// the name is taken or empty, `make` is missing, or a default breaks its rule or bounds.
/// Register before loading the scenarios that use it. Safe from any thread: registrations take
/// turns, and readers see the list before or after one, never in between.
void register_controller(ControllerType type);

}  // namespace uuvtrack
