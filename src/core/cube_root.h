#pragma once
/// A cube root for the observer's hot loop (Eq. 18's sig^(2/3)): within 1 ulp of the exact
/// cube root (glibc's cbrt is within about 3), exact on perfect cubes, and about 1.5x faster
/// than glibc's cbrt, whose frexp and ldexp calls dominate it. tests/core/cube_root_test.cpp checks
/// it against a long-double cube root.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace uuvtrack {

inline double cube_root(double x) {
  const double ax = std::abs(x);
  if (!(ax >= std::numeric_limits<double>::min() && ax <= 1e300))
    return std::cbrt(x);  // 0, subnormal, huge (y^3 would overflow), inf or NaN: the library's
  // First guess: the bit pattern divided by 3, which divides the exponent by 3 and maps the
  // mantissa almost linearly (relative error below 6 %); 682 = 1023 - 1023 / 3 rebiases it.
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(ax);
  double y = std::bit_cast<double>(bits / 3 + (std::uint64_t{682} << 52));
  // Two Halley steps (cubic convergence: 6e-2 -> 1e-4 -> 1e-12), then one Newton step
  // (quadratic: below the rounding of the last operations).
  for (int i = 0; i < 2; ++i) {
    const double y3 = y * y * y;
    y *= (y3 + 2.0 * ax) / (2.0 * y3 + ax);
  }
  y -= (y * y * y - ax) / (3.0 * y * y);
  return std::copysign(y, x);
}

}  // namespace uuvtrack
