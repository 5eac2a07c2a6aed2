// The controllers' vector of fractional powers against a long-double pow, at the edges, in
// every way this machine runs (SSE2 and AVX2 libmvec, scalar), and the widest of them
// chosen.

#include "core/fractional_powers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace uuvtrack {
namespace {

/// The ways of computing the powers this build and processor run.
std::vector<VectorMath> ways_here() {
  std::vector<VectorMath> ways;
  for (VectorMath m : {VectorMath::kScalar, VectorMath::kSse2, VectorMath::kAvx2})
    if (vector_math_runs(m)) ways.push_back(m);
  return ways;
}

TEST(FractionalPowers, WithinThreeE14OfTheExactPowerWhereTheLawsWork) {
  // |omega_e| and |s| from 1e-15 to 1e3, powers q/p in (1, 2) and alpha in (0, 1), both signs
  for (VectorMath m : ways_here()) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> decade(-15, 3), power(0.05, 2.0);
    double worst = 0;
    for (int n = 0; n < 100000; ++n) {
      Vec6 x, y;
      for (int i = 0; i < 6; ++i) {
        x[i] = (i % 2 ? -1 : 1) * std::pow(10.0, decade(rng));
        y[i] = power(rng);
      }
      const Vec6 p = abs_powers(x, y, m);
      for (int i = 0; i < 6; ++i) {
        const long double exact =
            std::pow(std::abs(static_cast<long double>(x[i])), static_cast<long double>(y[i]));
        worst = std::max(worst, static_cast<double>(std::abs(p[i] - exact) / exact));
      }
    }
    EXPECT_LT(worst, 3e-14) << vector_math_name(m);
  }
}

TEST(FractionalPowers, TheLawsPowersOfTheirTypicalErrors) {
  const Vec6 x = (Vec6() << 0.3, -2e-3, 1e-9, 0.0, -0.7, 12.0).finished();
  const Vec6 y = Vec6::Constant(7.0 / 5.0);
  for (VectorMath m : ways_here()) {
    const Vec6 p = abs_powers(x, y, m);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(p[i], std::pow(std::abs(x[i]), 1.4), 1e-14 * p[i]) << i << vector_math_name(m);
    EXPECT_EQ(p[3], 0.0);  // a DOF outside the set: exactly zero
    EXPECT_EQ(abs_powers(Vec6::Ones(), y, m), Vec6::Ones());
  }
}

TEST(FractionalPowers, EdgesAreStdPows) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const Vec6 x = (Vec6() << 0.0, -0.0, tiny, inf, -inf, nan).finished();
  for (VectorMath m : ways_here()) {
    for (double power : {0.0, 0.7, 1.4}) {
      const Vec6 p = abs_powers(x, Vec6::Constant(power), m);
      for (int i = 0; i < 6; ++i) {
        const double expected = std::pow(std::abs(x[i]), power);
        if (std::isnan(expected))
          EXPECT_TRUE(std::isnan(p[i])) << i << vector_math_name(m);
        else
          EXPECT_EQ(p[i], expected) << i << " ^ " << power << vector_math_name(m);
      }
    }
    // an edge among ordinary components leaves theirs as computed
    const Vec6 mixed = (Vec6() << 0.5, 0.0, 2.0, inf, 3.0, 0.25).finished();
    const Vec6 p = abs_powers(mixed, Vec6::Constant(0.7), m);
    for (int i : {0, 2, 4, 5})
      EXPECT_NEAR(p[i], std::pow(mixed[i], 0.7), 3e-14 * p[i]) << i << vector_math_name(m);
    EXPECT_EQ(p[1], 0.0);
    EXPECT_EQ(p[3], inf);
  }
}

TEST(FractionalPowers, CubeRootsWithinTwoUlpsAndEdgesAreStdCbrts) {
  for (VectorMath m : ways_here()) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> decade(-300, 300);
    double worst = 0;
    for (int n = 0; n < 50000; ++n) {
      Vec6 x;
      for (int i = 0; i < 6; ++i) x[i] = (i % 2 ? -1 : 1) * std::pow(10.0, decade(rng));
      const Vec6 c = cube_roots(x, m);
      for (int i = 0; i < 6; ++i) {
        const long double exact = std::cbrt(static_cast<long double>(x[i]));
        const double ulp = std::nextafter(std::abs(c[i]), 2 * std::abs(c[i])) - std::abs(c[i]);
        worst = std::max(worst, static_cast<double>(std::abs(c[i] - exact) / ulp));
      }
    }
    EXPECT_LE(worst, 2.0) << vector_math_name(m);
    const double inf = std::numeric_limits<double>::infinity();
    const double tiny = std::numeric_limits<double>::denorm_min();
    const Vec6 edges = (Vec6() << 0.0, -0.0, tiny, -inf, inf, -8.0).finished();
    const Vec6 c = cube_roots(edges, m);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(c[i], std::cbrt(edges[i])) << i << vector_math_name(m);
    EXPECT_TRUE(std::signbit(c[1]));
    EXPECT_TRUE(std::isnan(cube_roots(Vec6::Constant(std::nan("")), m)[0]));
  }
}

TEST(FractionalPowers, TheDefaultIsTheWidestWayThisMachineRuns) {
  const std::vector<VectorMath> ways = ways_here();
  EXPECT_EQ(vector_math(), ways.back());
  const Vec6 x = (Vec6() << 0.3, -2e-3, 1e-9, 0.0, -0.7, 12.0).finished();
  const Vec6 y = (Vec6() << 1.4, 0.7, 1.4, 0.7, 1.4, 0.7).finished();
  EXPECT_EQ(abs_powers(x, y), abs_powers(x, y, vector_math()));
  EXPECT_EQ(cube_roots(x), cube_roots(x, vector_math()));
#if defined(__x86_64__) && defined(__GLIBC__)
  // the vector library, not a fallback (SSE2 is part of x86-64)
  EXPECT_TRUE(vector_math_runs(VectorMath::kSse2));
#endif
  EXPECT_TRUE(vector_math_runs(VectorMath::kScalar));
}

}  // namespace
}  // namespace uuvtrack

namespace uuvtrack {
namespace {

TEST(FractionalPowers, FourRunsLanesGiveEachComponentItsSixVectorBits) {
  // ntsmc_batch.cpp computes one DOF of four runs in one call: each value must get the bits it
  // gets at any place of a six-vector, ordinary or not.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> decade(-15, 3), power(0.05, 2.0);
  const double edges[] = {0.0, -0.0, 4e-320, std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::quiet_NaN(), 1e-300, -1e300};
  for (int n = 0; n < 20000; ++n) {
    double x[4], y[4], pow_out[4], cbrt_out[4];
    for (int l = 0; l < 4; ++l) {
      x[l] = (l % 2 ? -1 : 1) * std::pow(10.0, decade(rng));
      if (n % 7 == l) x[l] = edges[(n / 7) % 7];
      y[l] = power(rng);
    }
    abs_powers_of_four(x, y, pow_out);
    cube_roots_of_four(x, cbrt_out);
    const int place = n % 6;
    for (int l = 0; l < 4; ++l) {
      Vec6 x6 = Vec6::Constant(0.5), y6 = Vec6::Constant(0.7);
      x6[place] = x[l], y6[place] = y[l];
      const double p = abs_powers(x6, y6)[place], c = cube_roots(x6)[place];
      ASSERT_EQ(std::memcmp(&p, &pow_out[l], sizeof p), 0) << x[l] << "^" << y[l];
      ASSERT_EQ(std::memcmp(&c, &cbrt_out[l], sizeof c), 0) << "cbrt " << x[l];
    }
  }
}

}  // namespace
}  // namespace uuvtrack
