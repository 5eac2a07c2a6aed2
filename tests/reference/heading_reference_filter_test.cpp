// The heading reference filter against its closed form, its rate against a difference
// quotient, and the short way round across +-pi.

#include "uuvtrack/reference/heading_reference_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "uuvtrack/core/types.h"

namespace uuvtrack {
namespace {

TEST(HeadingReferenceFilter, StepFromRestIsTheCriticallyDampedClosedForm) {
  const double omega = 0.4;
  for (const double h : {0.01, 0.3}) {
    HeadingReferenceFilter f(omega);
    f.reset(0.0);
    double t = 0, peak = 0;
    for (int k = 0; k < static_cast<int>(std::lround(12.0 / h)); ++k) {
      f.step(1.0, h);
      t += h;
      peak = std::max(peak, f.psi_d());
    }
    // psi_d(t) = 1 - (1 + omega t) exp(-omega t), whatever the step: it is exact.
    EXPECT_NEAR(f.psi_d(), 1 - (1 + omega * t) * std::exp(-omega * t), 1e-12) << "h " << h;
    EXPECT_NEAR(f.r_d(), omega * omega * t * std::exp(-omega * t), 1e-12) << "h " << h;
    EXPECT_LE(peak, 1.0);  // no overshoot
  }
}

TEST(HeadingReferenceFilter, RateIsTheHeadingsDerivative) {
  HeadingReferenceFilter f(0.5);
  f.reset(0.2, 0.05);
  f.step(-0.8, 2.0);
  const double h = 1e-5;
  HeadingReferenceFilter g = f;
  g.step(-0.8, h);
  EXPECT_NEAR((g.psi_d() - f.psi_d()) / h, f.r_d(), 1e-5);
}

TEST(HeadingReferenceFilter, TurnsTheShortWayAcrossPi) {
  HeadingReferenceFilter f(0.5);
  f.reset(3.0);
  f.step(-3.0, 0.5);  // -3.0 is 0.283 rad on from 3.0 through pi: the heading increases
  EXPECT_GT(f.r_d(), 0.0);
  for (int k = 0; k < 200; ++k) f.step(-3.0, 0.5);
  EXPECT_NEAR(f.psi_d(), -3.0, 1e-9);
  EXPECT_GE(f.psi_d(), -kPi);
  EXPECT_LT(f.psi_d(), kPi);
}

TEST(HeadingReferenceFilter, RejectsANonPositiveFrequency) {
  EXPECT_THROW(HeadingReferenceFilter(0.0), std::invalid_argument);
  EXPECT_THROW(HeadingReferenceFilter(NAN), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
