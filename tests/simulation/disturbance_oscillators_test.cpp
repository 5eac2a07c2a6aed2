// The disturbance from shared oscillators is the disturbance: the same bits at every time the
// loop takes it, whatever the amplitudes, phases and step windows; expressions have none.

#include "simulation/disturbance_oscillators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "uuvtrack/paper/builtin.h"
#include "support/test_support.h"

namespace uuvtrack {
namespace {

constexpr double kPi = std::numbers::pi;

using test::same_bits;

/// The disturbance times of a run, as the loop takes them (plant_step_times), by index.
std::vector<double> disturbance_times(const SimulationOptions& o) {
  std::vector<double> t{0.0};
  const int S = o.substeps();
  for (long k = 0; k < o.control_steps(); ++k)
    for (int j = 0; j < S; ++j) {
      const double start = static_cast<double>(k) * o.control_period_s + j * o.plant_step_s;
      t.push_back(start + 0.5 * o.plant_step_s);
      t.push_back(j + 1 == S ? static_cast<double>(k + 1) * o.control_period_s
                             : start + o.plant_step_s);
    }
  return t;
}

TEST(DisturbanceOscillators, OneOscillatorPerDistinctFrequencyInFirstSeenOrder) {
  const Scenario s = builtin_paper_scenario(1);  // 0.2 pi, 0.4 pi, 0.6 pi, 0.2 pi, 0.4 pi
  const auto w = oscillator_frequencies(s.disturbance);
  ASSERT_TRUE(w.has_value());
  ASSERT_EQ(w->size(), 3u);
  EXPECT_DOUBLE_EQ((*w)[0], 0.2 * kPi);
  EXPECT_DOUBLE_EQ((*w)[1], 0.4 * kPi);
  EXPECT_DOUBLE_EQ((*w)[2], 0.6 * kPi);
  Scenario short_run = s;
  short_run.simulation.horizon_s = 0.5;
  const auto o = make_shared_oscillators(short_run);
  ASSERT_NE(o, nullptr);
  const std::size_t times = 2 * 500 + 1;
  EXPECT_EQ(o->cos_wt.size(), times * 3);
  EXPECT_EQ(shared_oscillators_bytes(short_run.simulation, 3), times * 3 * 2 * sizeof(double));
  // cos(w t) and sin(w t) themselves, at t = 0.25 s (index 500)
  EXPECT_EQ(o->cos_wt[500 * 3 + 2], std::cos(0.6 * kPi * 0.25));
  EXPECT_EQ(o->sin_wt[500 * 3 + 2], std::sin(0.6 * kPi * 0.25));
}

TEST(DisturbanceOscillators, SameBitsAsTheDisturbanceForOtherPhasesAmplitudesAndWindows) {
  Scenario s = builtin_paper_scenario(2);  // periodic terms and step windows
  s.simulation.horizon_s = 40;             // past the paper's step at 30 s
  s.simulation.plant_step_s = 0.0005;      // two plant steps per control period
  ASSERT_FALSE(s.disturbance.steps.empty());
  const auto oscillators = make_shared_oscillators(s);
  ASSERT_NE(oscillators, nullptr);
  // What a study varies: amplitudes and phases, the frequencies kept; a constant term added.
  std::array<Signal, kMaxDofs> varied;
  for (int i = 0; i < kMaxDofs; ++i) {
    std::vector<SignalTerm> terms;
    for (const SignalTerm& t : s.disturbance.delta[i].terms())
      terms.push_back(cos_term(1.7 * t.a, t.w, t.phi + 0.3 * (i + 1), "a", "w", "phi"));
    terms.push_back(constant_term(0.01 * i, "c"));
    if (i == 2) terms.push_back(cos2_term(0.2, 0.4 * kPi, -1.1, "a", "w", "phi"));
    varied[static_cast<size_t>(i)] = Signal(terms);
  }
  s.disturbance.delta = VectorSignal(varied);
  const Vec6 mask = s.dofs().mask();
  const OscillatorDisturbance from_oscillators(s.disturbance, mask, oscillators);
  const std::vector<double> t = disturbance_times(s.simulation);
  ASSERT_EQ(from_oscillators.times(), t.size());
  int in_window = 0;
  for (std::size_t n = 0; n < t.size(); ++n) {
    const Vec6 direct = s.disturbance(t[n]).cwiseProduct(mask);
    ASSERT_TRUE(same_bits(from_oscillators.at(n, t[n]), direct)) << "t = " << t[n];
    in_window += t[n] >= s.disturbance.steps[0].start_s && t[n] < s.disturbance.steps[0].end_s;
  }
  EXPECT_GT(in_window, 0);
}

TEST(DisturbanceOscillators, AShiftedCosineIsTheCosineOfTheShiftedAngle) {
  // cos(w t) cos(phi) - sin(w t) sin(phi) = cos(w t + phi), to rounding (and exactly at phi = 0)
  for (double phi : {-kPi, -kPi / 3, 0.0, 0.5, kPi / 2, 2.9})
    for (double wt = -120; wt <= 120; wt += 0.37) {
      const SignalTerm term = cos_term(1, 1, phi, "1", "1", "phi");
      const double shifted = shifted_cos(term, std::cos(wt), std::sin(wt));
      EXPECT_NEAR(shifted, std::cos(wt + phi), 1e-15 * (2 + std::abs(wt))) << wt << " " << phi;
      if (phi == 0.0) {
        EXPECT_EQ(shifted, std::cos(wt));
      }
    }
}

TEST(DisturbanceOscillators, ExpressionsAndMissingFrequenciesHaveNone) {
  Scenario s = builtin_paper_scenario(1);
  s.simulation.horizon_s = 0.1;
  const auto oscillators = make_shared_oscillators(s);
  ASSERT_NE(oscillators, nullptr);
  Scenario other = s;  // a frequency the oscillators lack
  other.disturbance.delta = VectorSignal({Signal({cos_term(0.1, 3.0, 0, "0.1", "3", "0")}),
                                          Signal(), Signal(), Signal(), Signal(), Signal()});
  EXPECT_THROW(OscillatorDisturbance(other.disturbance, other.dofs().mask(), oscillators),
               std::invalid_argument);
  Scenario expression = s;  // an expression in t cannot be split into cos(w t) and sin(w t)
  expression.disturbance.delta = VectorSignal({Signal({expression_term("0.3*cos(0.2*pi*t)")}),
                                               Signal(), Signal(), Signal(), Signal(), Signal()});
  EXPECT_FALSE(oscillator_frequencies(expression.disturbance).has_value());
  EXPECT_EQ(make_shared_oscillators(expression), nullptr);
  EXPECT_THROW(OscillatorDisturbance(expression.disturbance, s.dofs().mask(), oscillators),
               std::invalid_argument);
  Scenario constant = s;  // nothing periodic: nothing to share
  constant.disturbance.delta = VectorSignal({Signal({constant_term(0.1, "0.1")}), Signal(),
                                             Signal(), Signal(), Signal(), Signal()});
  EXPECT_EQ(make_shared_oscillators(constant), nullptr);
}

}  // namespace
}  // namespace uuvtrack
