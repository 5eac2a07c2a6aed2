// Signals: the term vocabulary, expressions, step windows and their descriptions.

#include "uuvtrack/core/signal.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "uuvtrack/paper/builtin.h"

namespace uuvtrack {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Signal, VocabularyTermsEvaluateAsWritten) {
  const SignalTerm c = cos_term(0.3, 0.2 * pi, -pi / 3, "0.3", "0.2*pi", "-pi/3");
  const SignalTerm c2 = cos2_term(30, 0.1 * pi, 0, "30", "0.1*pi", "0");
  for (double t : {0.0, 1.7, 12.25, 59.9}) {
    // to rounding: a periodic term is cos(w t) cos(phi) - sin(w t) sin(phi) (shifted_cos),
    // which does not round w t + phi; at phi = 0 exactly cos(w t)
    EXPECT_NEAR(c(t), 0.3 * std::cos(0.2 * pi * t - pi / 3), 1e-15);
    EXPECT_DOUBLE_EQ(c2(t), 30 * std::pow(std::cos(0.1 * pi * t), 2));
  }
  EXPECT_EQ(c.text, "0.3*cos(0.2*pi*t - pi/3)");
  EXPECT_EQ(c2.text, "30*cos^2(0.1*pi*t)");
}

TEST(Signal, ExpressionsAgreeWithTheVocabulary) {
  const SignalTerm e = expression_term("0.3*cos(0.2*pi*t - pi/3)");
  const SignalTerm c = cos_term(0.3, 0.2 * pi, -pi / 3, "0.3", "0.2*pi", "-pi/3");
  for (double t = 0; t < 10; t += 0.77) EXPECT_NEAR(e(t), c(t), 1e-15);
  EXPECT_THROW(expression_term("0.3*cos(0.2*pi*t"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(evaluate_constant("-pi/3"), -pi / 3);
  EXPECT_THROW(evaluate_constant("2*t"), std::invalid_argument);  // no t in a constant
}

TEST(Signal, OneExpressionEvaluatesFromManyThreadsAtOnce) {
  // A scenario is shared by the runs of `run --jobs`; each evaluates its expressions at its own
  // times. One parser for all (as before) let a thread's t be overwritten by another's between
  // setting it and evaluating: wrong values, at random.
  const Signal s({expression_term("0.5*sin(0.7*t) + t^2/100 - cos(3*t)")});
  constexpr int kThreads = 8, kTimes = 20000;
  std::vector<double> alone(kTimes);
  for (int i = 0; i < kTimes; ++i) alone[static_cast<size_t>(i)] = s(0.001 * i);
  std::vector<int> wrong(kThreads, 0);
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k)
    threads.emplace_back([&, k] {
      for (int i = 0; i < kTimes; ++i) {
        const int j = (i * (k + 1) + k * 997) % kTimes;  // each thread its own order of times
        const double v = s(0.001 * j);
        if (std::memcmp(&v, &alone[static_cast<size_t>(j)], sizeof v) != 0)
          ++wrong[static_cast<size_t>(k)];
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(wrong, std::vector<int>(kThreads, 0));
}

TEST(Signal, ManyExpressionsOnOneThreadKeepTheirOwnValues) {
  // More expressions than a thread keeps compiled at once: each still gives its own value.
  std::vector<Signal> signals;
  for (int i = 0; i < 100; ++i)
    signals.emplace_back(std::vector<SignalTerm>{expression_term(std::to_string(i) + " + t")});
  for (int round = 0; round < 3; ++round)
    for (int i = 0; i < 100; ++i) EXPECT_EQ(signals[static_cast<size_t>(i)](0.5), i + 0.5);
}

/// evaluate_constant(text), or "error: ..." when it refuses it.
std::string constant_or_error(const std::string& text) {
  try {
    const double v = evaluate_constant(text);
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof v);
    return std::to_string(bits);
  } catch (const std::invalid_argument&) {
    return "error";
  }
}

TEST(Signal, APlainNumberIsReadAsMuParserReadsIt) {
  // A number written plainly is read without a parser (signal.cpp): the same bits as muParser
  // gives, which reads "(x)" (not plain) itself; the same refusals.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-10, 10);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::vector<std::string> texts{"0", "-0", "40", "-12", "1.", ".5", "-.5", "1e3", "1E-3",
                                 "1e+5", "+1", "1e999", "-1e999", "1e-310", "--1", "1-2",
                                 "1e", "e", ".", "-", "0x10", "007", "1.5e-05", "2.5e308"};
  for (int k = 0; k < 3000; ++k) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    texts.push_back(fmt::format("{}", v));       // the shortest text (a study's vary: values)
    texts.push_back(fmt::format("{:.17g}", v));  // seventeen digits
    texts.push_back(fmt::format("{:.3f}", mantissa(rng)));
  }
  for (const std::string& text : texts)
    EXPECT_EQ(constant_or_error(text), constant_or_error("(" + text + ")")) << text;
  EXPECT_EQ(evaluate_constant("-2.0943951023931957"), -2.0943951023931957);
  EXPECT_EQ(evaluate_constant("0.2*pi"), 0.2 * pi);
}

TEST(Signal, ExpressionsEvaluatedInAnyOrderKeepTheirOwnValues) {
  // A thread's cache looks first after the expression found last: the order in which they are
  // evaluated must not matter (forwards, backwards, by strides, one repeated).
  std::vector<Signal> signals;
  for (int i = 0; i < 40; ++i)
    signals.emplace_back(std::vector<SignalTerm>{expression_term(std::to_string(i) + " * t")});
  for (int stride : {1, 39, 7, 0}) {
    int i = 5;
    for (int n = 0; n < 120; ++n, i = (i + stride) % 40)
      EXPECT_EQ(signals[static_cast<size_t>(i)](2.0), 2.0 * i) << "stride " << stride;
  }
}

TEST(Signal, VectorSignalSumsTermsPerDof) {
  const Signal s({constant_term(50, "50"), cos_term(1, 2, 0, "1", "2", "0")});
  const VectorSignal v(
      {s, Signal{}, Signal{}, Signal{}, Signal({cos2_term(2, 2, 0, "2", "2", "0")}), Signal{}});
  const Vec6 at = v(0.4);
  EXPECT_DOUBLE_EQ(at[0], 50 + std::cos(0.8));
  EXPECT_DOUBLE_EQ(at[1], 0.0);
  EXPECT_DOUBLE_EQ(at[4], 2 * std::cos(0.8) * std::cos(0.8));
  EXPECT_EQ(v.describe()[0], "50 + 1*cos(2*t)");
  EXPECT_EQ(v.describe()[1], "0");
}

TEST(Signal, VectorSignalGivesEachComponentsOwnSumBitForBit) {
  // Frequencies shared within and across DOF, more distinct ones (20) than the evaluation holds
  // at once (16), constants and an expression between them: each component must be exactly
  // what its Signal sums term by term, in a copy of the vector signal too.
  std::array<Signal, kMaxDofs> c;
  for (int i = 0; i < kMaxDofs; ++i) {
    std::vector<SignalTerm> terms;
    terms.push_back(constant_term(0.5 * i, "c"));
    for (int k = 0; k < 5; ++k) {
      const double w = 0.1 * pi * (1 + (3 * i + k) % 20);  // 20 distinct, shared across DOF
      const double phi = -0.3 * k + 0.1 * i;
      terms.push_back(k % 2 ? cos2_term(1.5 + k, w, phi, "a", "w", "phi")
                            : cos_term(0.7 - k, w, phi, "a", "w", "phi"));
    }
    if (i == 2) terms.push_back(expression_term("sqrt(t + 1)"));
    c[static_cast<size_t>(i)] = Signal(terms);
  }
  const VectorSignal v(c);
  const VectorSignal copy = v;
  for (double t : {0.0, 0.37, 12.5, 59.999}) {
    const Vec6 at = v(t), again = copy(t);
    for (int i = 0; i < kMaxDofs; ++i) {
      const double own = c[static_cast<size_t>(i)](t);
      EXPECT_EQ(std::memcmp(&at[i], &own, sizeof own), 0) << "DOF " << i << ", t = " << t;
      EXPECT_EQ(std::memcmp(&again[i], &own, sizeof own), 0) << "DOF " << i << ", t = " << t;
    }
  }
  EXPECT_EQ(v.describe(), copy.describe());
}

TEST(Signal, StepWindowsAreHalfOpen) {
  Disturbance d;
  d.steps.push_back({30.0, 40.0, Vec6::Constant(5.0)});
  EXPECT_DOUBLE_EQ(d(29.999)[0], 0.0);
  EXPECT_DOUBLE_EQ(d(30.0)[0], 5.0);
  EXPECT_DOUBLE_EQ(d(39.999)[4], 5.0);
  EXPECT_DOUBLE_EQ(d(40.0)[4], 0.0);
}

TEST(Signal, ThePapersScenarioReadsAsThePaperWritesIt) {
  const Scenario s = builtin_paper_scenario(2);
  EXPECT_EQ(s.reference.tau_d.describe()[0], "50");
  EXPECT_EQ(s.reference.tau_d.describe()[kTheta], "-12*cos^2(0.1*pi*t)");
  EXPECT_EQ(s.disturbance.delta.describe()[2], "0.6*cos(0.6*pi*t - pi/6)");
  ASSERT_EQ(s.disturbance.steps.size(), 1u);
  EXPECT_DOUBLE_EQ(s.disturbance(35.0)[kTheta], 5.0 + 0.2 * std::cos(0.2 * pi * 35.0 - pi / 2));
}

}  // namespace
}  // namespace uuvtrack
