// The controllers' vector of fractional powers against a long-double pow, at the edges, and
// on the fast path where this machine has it.

#include "uuvtrack/fractional_powers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace uuvtrack {
namespace {

TEST(FractionalPowers, WithinThreeE14OfTheExactPowerWhereTheLawsWork) {
  // |omega_e| and |s| from 1e-15 to 1e3, powers q/p in (1, 2) and alpha in (0, 1), both signs
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> decade(-15, 3), power(0.05, 2.0);
  double worst = 0;
  for (int n = 0; n < 200000; ++n) {
    Vec6 x, y;
    for (int i = 0; i < 6; ++i) {
      x[i] = (i % 2 ? -1 : 1) * std::pow(10.0, decade(rng));
      y[i] = power(rng);
    }
    const Vec6 p = abs_powers(x, y);
    for (int i = 0; i < 6; ++i) {
      const long double exact =
          std::pow(std::abs(static_cast<long double>(x[i])), static_cast<long double>(y[i]));
      worst = std::max(worst, static_cast<double>(std::abs(p[i] - exact) / exact));
    }
  }
  EXPECT_LT(worst, 3e-14);
}

TEST(FractionalPowers, TheLawsPowersOfTheirTypicalErrors) {
  const Vec6 x = (Vec6() << 0.3, -2e-3, 1e-9, 0.0, -0.7, 12.0).finished();
  const Vec6 y = Vec6::Constant(7.0 / 5.0);
  const Vec6 p = abs_powers(x, y);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(p[i], std::pow(std::abs(x[i]), 1.4), 1e-14 * p[i]) << i;
  EXPECT_EQ(p[3], 0.0);  // a DOF outside the set: exactly zero
  EXPECT_EQ(abs_powers(Vec6::Ones(), y), Vec6::Ones());
}

TEST(FractionalPowers, EdgesAreStdPows) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const Vec6 x = (Vec6() << 0.0, -0.0, tiny, inf, -inf, nan).finished();
  for (double power : {0.0, 0.7, 1.4}) {
    const Vec6 p = abs_powers(x, Vec6::Constant(power));
    for (int i = 0; i < 6; ++i) {
      const double expected = std::pow(std::abs(x[i]), power);
      if (std::isnan(expected))
        EXPECT_TRUE(std::isnan(p[i])) << i;
      else
        EXPECT_EQ(p[i], expected) << i << " ^ " << power;
    }
  }
}

TEST(FractionalPowers, CubeRootsWithinTwoUlpsAndEdgesAreStdCbrts) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> decade(-300, 300);
  double worst = 0;
  for (int n = 0; n < 100000; ++n) {
    Vec6 x;
    for (int i = 0; i < 6; ++i) x[i] = (i % 2 ? -1 : 1) * std::pow(10.0, decade(rng));
    const Vec6 c = cube_roots(x);
    for (int i = 0; i < 6; ++i) {
      const long double exact = std::cbrt(static_cast<long double>(x[i]));
      const double ulp = std::nextafter(std::abs(c[i]), 2 * std::abs(c[i])) - std::abs(c[i]);
      worst = std::max(worst, static_cast<double>(std::abs(c[i] - exact) / ulp));
    }
  }
  EXPECT_LE(worst, 2.0);
  const double inf = std::numeric_limits<double>::infinity();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const Vec6 edges = (Vec6() << 0.0, -0.0, tiny, -inf, inf, -8.0).finished();
  const Vec6 c = cube_roots(edges);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(c[i], std::cbrt(edges[i])) << i;
  EXPECT_TRUE(std::signbit(c[1]));
  EXPECT_TRUE(std::isnan(cube_roots(Vec6::Constant(std::nan("")))[0]));
}

#if defined(__x86_64__) && defined(__GLIBC__)
TEST(FractionalPowers, UsesTheVectorLibraryOnX8664WithGlibc) {
  // The fast path is the one tested above on this machine, not a fallback.
  EXPECT_TRUE(abs_powers_vectorized());
}
#endif

}  // namespace
}  // namespace uuvtrack
