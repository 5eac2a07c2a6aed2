// The observer's cube root against a long-double reference, on exact cubes and at the edges.

#include "core/cube_root.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using uuvtrack::cube_root;

/// |y - cbrt(x)| in units in the last place of y, with cbrt in long double.
double ulps_from_exact(double x, double y) {
  const long double exact = std::cbrt(static_cast<long double>(x));
  const double ulp = std::nextafter(std::abs(y), std::numeric_limits<double>::infinity()) -
                     std::abs(y);
  return static_cast<double>(std::abs(static_cast<long double>(y) - exact) / ulp);
}

TEST(CubeRoot, WithinOneUlpFromTheSmallestNormalTo1e300) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> decade(-307, 299), mantissa(1, 10);
  double worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    const double x = (i % 2 ? -1 : 1) * mantissa(rng) * std::pow(10.0, decade(rng));
    worst = std::max(worst, ulps_from_exact(x, cube_root(x)));
  }
  EXPECT_LE(worst, 1.0);
}

TEST(CubeRoot, WithinOneUlpWhereTheObserverWorks) {
  // The observer's errors e0 are small: 1e-12 .. 1 m/s and rad/s, densely.
  double worst = 0;
  for (double x = 1e-12; x < 1.0; x *= 1.0001)
    worst = std::max(worst, ulps_from_exact(x, cube_root(x)));
  EXPECT_LE(worst, 1.0);
}

TEST(CubeRoot, ExactOnPerfectCubesAndOdd) {
  for (int k = 1; k <= 100000; ++k) {
    const double c = static_cast<double>(k) * k * k;
    ASSERT_EQ(cube_root(c), k) << c;
    ASSERT_EQ(cube_root(-c), -k) << c;
    ASSERT_EQ(cube_root(c / 8.0), k / 2.0) << c;
  }
}

TEST(CubeRoot, EdgesAreTheLibrarys) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(cube_root(0.0), 0.0);
  EXPECT_TRUE(std::signbit(cube_root(-0.0)));
  EXPECT_EQ(cube_root(inf), inf);
  EXPECT_EQ(cube_root(-inf), -inf);
  EXPECT_TRUE(std::isnan(cube_root(std::numeric_limits<double>::quiet_NaN())));
  // The library's cbrt at run time (volatile: the compiler would fold a constant's cube root
  // itself, correctly rounded, where glibc's may differ in the last bit).
  const volatile double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(cube_root(tiny), std::cbrt(tiny));
  const volatile double largest = std::numeric_limits<double>::max();  // above 1e300
  EXPECT_EQ(cube_root(largest), std::cbrt(largest));
  const volatile double huge_negative = -1e301;
  EXPECT_EQ(cube_root(huge_negative), std::cbrt(huge_negative));
  EXPECT_LE(ulps_from_exact(1e300, cube_root(1e300)), 1.0);
  const double smallest = std::numeric_limits<double>::min();
  EXPECT_LE(ulps_from_exact(smallest, cube_root(smallest)), 1.0);
}

}  // namespace
