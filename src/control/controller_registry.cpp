#include "uuvtrack/control/controller_registry.h"

#include <atomic>
#include <cmath>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "uuvtrack/control/laws/adrc.h"
#include "uuvtrack/control/laws/bsmc.h"
#include "uuvtrack/control/laws/computed_torque.h"
#include "uuvtrack/control/laws/ismc.h"
#include "uuvtrack/control/laws/ntsmc.h"
#include "uuvtrack/control/laws/pid.h"
#include "uuvtrack/control/laws/super_twisting.h"

namespace uuvtrack {

bool GainSpec::allows(double v) const {
  if (!std::isfinite(v)) return false;
  switch (rule) {
    case GainRule::kPositive:
      return v > 0;
    case GainRule::kNonNegative:
      return v >= 0;
    case GainRule::kOpenUnitInterval:
      return v > 0 && v < 1;
    case GainRule::kOddPositiveInteger:
      return v > 0 && v == std::floor(v) && std::fmod(v, 2.0) == 1.0;
  }
  return false;
}

std::string GainSpec::expected_text() const {
  if (!expected.empty()) return expected;
  switch (rule) {
    case GainRule::kPositive:
      return "a positive gain";
    case GainRule::kNonNegative:
      return "a gain >= 0";
    case GainRule::kOpenUnitInterval:
      return "a number in (0, 1)";
    case GainRule::kOddPositiveInteger:
      return "an odd positive integer";
  }
  return "";
}

const Vec6& GainValues::at(std::string_view section, std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.section == section && e.key == key) return e.value;
  throw std::out_of_range("no gain '" + std::string(section) + "." + std::string(key) + "'");
}

void GainValues::set(std::string_view section, std::string_view key, const Vec6& value) {
  for (Entry& e : entries_)
    if (e.section == section && e.key == key) {
      e.value = value;
      return;
    }
  entries_.push_back({std::string(section), std::string(key), value});
}

bool GainValues::contains(std::string_view section, std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.section == section && e.key == key) return true;
  return false;
}

bool operator==(const GainValues& a, const GainValues& b) {
  if (a.entries_.size() != b.entries_.size()) return false;
  for (size_t i = 0; i < a.entries_.size(); ++i) {
    const GainValues::Entry &x = a.entries_[i], &y = b.entries_[i];
    if (x.section != y.section || x.key != y.key || x.value != y.value) return false;
  }
  return true;
}

GainValues ControllerType::defaults() const {
  GainValues g;
  for (const GainSectionSpec& s : sections)
    for (const GainSpec& spec : s.gains)
      g.set(s.name, spec.key, Vec6::Constant(spec.default_value));
  return g;
}

const GainSpec* ControllerType::find(std::string_view section, std::string_view key) const {
  for (const GainSectionSpec& s : sections)
    if (s.name == section)
      for (const GainSpec& spec : s.gains)
        if (spec.key == key) return &spec;
  return nullptr;
}

namespace {

void validate(const ControllerType& type, const std::vector<ControllerType>& known) {
  if (type.name.empty()) throw std::invalid_argument("a controller type needs a name");
  for (const ControllerType& k : known)
    if (k.name == type.name)
      throw std::invalid_argument("controller type '" + type.name + "' is already registered");
  if (!type.make) throw std::invalid_argument("controller type '" + type.name + "' has no make");
  for (const GainSectionSpec& s : type.sections)
    for (const GainSpec& g : s.gains) {
      const std::string where = type.name + " " + s.name + "." + g.key;
      if (!g.allows(g.default_value))
        throw std::invalid_argument(where + ": the default breaks its rule");
      if (!g.is_integer() && !(g.lower <= g.default_value && g.default_value <= g.upper))
        throw std::invalid_argument(where + ": the default is outside its tuning bounds");
      if (!g.is_integer() && (!g.allows(g.lower) || !g.allows(g.upper) || g.lower >= g.upper))
        throw std::invalid_argument(where + ": the tuning bounds break its rule");
    }
}

/// The registry's lists: every version it has had, kept for the program's life, so that a list
/// (or a type in it) handed out stays valid and unchanged while a later registration makes the
/// next version. Readers take the current version without a lock; registrations take turns.
struct Versions {
  std::mutex registering;
  std::deque<std::vector<ControllerType>> all;  // a deque: its elements never move
  std::atomic<const std::vector<ControllerType>*> current{nullptr};

  Versions() {
    // The built-in types: one line each. Each is defined in its controller's source file.
    std::vector<ControllerType> builtin;
    for (ControllerType type :
         {fdo_ntsmc_controller_type(), ntsmc_controller_type(), bsmc_controller_type(),
          pid_controller_type(), computed_torque_controller_type(), ismc_controller_type(),
          super_twisting_controller_type(), adrc_controller_type()}) {
      validate(type, builtin);
      builtin.push_back(std::move(type));
    }
    current.store(&all.emplace_back(std::move(builtin)), std::memory_order_release);
  }
};

Versions& versions() {
  static Versions v;  // made once, on first use, by whichever thread comes first (thread-safe)
  return v;
}

}  // namespace

const std::vector<ControllerType>& controller_registry() {
  return *versions().current.load(std::memory_order_acquire);
}

const ControllerType* find_controller_type(std::string_view name) {
  for (const ControllerType& t : controller_registry())
    if (t.name == name) return &t;
  return nullptr;
}

void register_controller(ControllerType type) {
  Versions& v = versions();
  const std::lock_guard<std::mutex> lock(v.registering);
  std::vector<ControllerType> next = *v.current.load(std::memory_order_acquire);
  validate(type, next);
  next.push_back(std::move(type));
  v.current.store(&v.all.emplace_back(std::move(next)), std::memory_order_release);
}

}  // namespace uuvtrack
