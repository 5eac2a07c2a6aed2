#pragma once
/// |x|^y and cube roots for the six components of a vector at once: the fractional powers of
/// the sliding-mode laws (NTSMC's sig^(q/p)(omega_e) and sig^alpha(s), the FDO's sig^(2/3)),
/// their most expensive arithmetic.
///
/// On x86-64 with glibc, exp(y log|x|) two components at a time through glibc's vector math
/// library (libmvec, as GCC's vectorizer calls it), about 2x faster than six calls of std::pow;
/// elsewhere std::pow. Within 3e-14 relative of std::pow for |x| in [1e-15, 1e3] and y in
/// (0, 2] (tests/fractional_powers_test.cpp): the rounding of log|x| times y, far below the
/// 1e-12 the controllers' properties need. Zero, subnormal, infinite and NaN components are
/// std::pow's answer.

#include "uuvtrack/types.h"

namespace uuvtrack {

/// [|x_i|^y_i], i = 0..5.
Vec6 abs_powers(const Vec6& x, const Vec6& y);

/// [cbrt(x_i)], i = 0..5, for the observer's sig^(2/3): through libmvec's cbrt on x86-64 with
/// glibc (within 1.5 ulp), elsewhere cube_root.h's (within 1 ulp); zero, subnormal, infinite
/// and NaN components are std::cbrt's.
Vec6 cube_roots(const Vec6& x);

/// Whether abs_powers and cube_roots use the vector library (false: scalar functions).
bool abs_powers_vectorized();

}  // namespace uuvtrack
