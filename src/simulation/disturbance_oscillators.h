#pragma once
/// A disturbance of constants, cos and cos^2 terms evaluated from shared oscillators: cos(w t)
/// and sin(w t) of each distinct frequency w, computed once at the loop's disturbance times.
/// Each periodic term is then a few products (signal.h's shifted_cos, the expression every
/// evaluation of a periodic term uses, so the bits are those of Disturbance::operator()).
///
/// A study that varies the disturbance's amplitudes and phases (the shipped one varies all
/// five phases) cannot share delta itself, but its runs share the oscillators: the frequencies
/// do not vary. Expressions in t cannot be split so: a disturbance with one has no oscillators.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/core/signal.h"

namespace uuvtrack {

/// cos(w t) and sin(w t) at the disturbance times of a scenario's loop: index n as
/// SharedDisturbance::delta (plant instant n at 2n, the middle of plant step n at 2n + 1).
struct SharedOscillators {
  std::vector<double> w;               ///< the distinct frequencies, rad/s, in first-seen order
  std::vector<double> cos_wt, sin_wt;  ///< at [n * w.size() + j]
};

/// The distinct frequencies of a disturbance's periodic terms in first-seen order (DOF by DOF,
/// term by term), or nullopt when a term is an expression.
std::optional<std::vector<double>> oscillator_frequencies(const Disturbance& d);

/// The memory that the oscillators of `frequencies` frequencies take over these options, bytes.
std::size_t shared_oscillators_bytes(const SimulationOptions& o, std::size_t frequencies);

/// The scenario's oscillators, or nullptr when its disturbance has an expression, no periodic
/// term, or oscillators larger than 512 MiB.
std::shared_ptr<const SharedOscillators> make_shared_oscillators(const Scenario& s);

/// A disturbance evaluated from oscillators that hold its frequencies.
class OscillatorDisturbance {
 public:
  /// Throws std::invalid_argument when `d` has an expression or a frequency `oscillators` lacks.
  OscillatorDisturbance(const Disturbance& d, const Vec6& mask,
                        std::shared_ptr<const SharedOscillators> oscillators);
  /// delta at disturbance time index n, whose time is t (s, for the step windows); masked.
  Vec6 at(std::size_t n, double t) const;
  /// The number of disturbance times the oscillators hold.
  std::size_t times() const;

 private:
  friend class OscillatorLanes;  // the same for four runs at once (oscillator_lanes.h)
  static constexpr std::size_t kConstant = static_cast<std::size_t>(-1);  // Term::j: none
  struct Term {
    int dof;
    bool squared;   // cos^2 rather than cos
    std::size_t j;  // the oscillator, or kConstant for a constant term
    SignalTerm term;
  };
  const Disturbance* disturbance_;
  Vec6 mask_;
  std::shared_ptr<const SharedOscillators> oscillators_;
  std::vector<Term> terms_;  // in Disturbance::operator()'s order
};

}  // namespace uuvtrack
