#pragma once
/// |x|^y and cube roots for the six components of a vector at once: the fractional powers of
/// the sliding-mode laws (NTSMC's sig^(q/p)(omega_e) and sig^alpha(s), the FDO's sig^(2/3)),
/// their most expensive arithmetic.
///
/// On x86-64 with glibc, exp(y log|x|) and cbrt through glibc's vector math library (libmvec,
/// as GCC's vectorizer calls it), in the widest registers the processor has: two calls of four
/// components with AVX2, three of two with SSE2 (chosen once, at the first call). Elsewhere
/// std::pow and cube_root.h. Within 3e-14 relative of the exact power for |x| in [1e-15, 1e3] and y
/// in (0, 2] (tests/core/fractional_powers_test.cpp): the rounding of log|x| times y, far below the
/// 1e-12 the controllers' properties need. Zero, subnormal, infinite and NaN components are
/// std::pow's (std::cbrt's) answer.
///
/// The instruction sets' libmvec routines may differ in the last bit, so two processors of
/// different instruction sets may give results that differ in the last bits; one machine always
/// gives the same.

#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// The ways of computing the powers, by the number of components per library call.
enum class VectorMath {
  kScalar = 1,  ///< std::pow and cube_root.h, one component at a time
  kSse2 = 2,    ///< libmvec, two components per call
  kAvx2 = 4,    ///< libmvec, four components per call
};

/// The widest way this build and processor run: what abs_powers and cube_roots use.
VectorMath vector_math();
/// Whether this build and processor can run `m` (kScalar always).
bool vector_math_runs(VectorMath m);
/// "avx2", "sse2" or "scalar".
const char* vector_math_name(VectorMath m);

/// [|x_i|^y_i], i = 0..5.
Vec6 abs_powers(const Vec6& x, const Vec6& y);
/// The same computed the way `m` names (one this processor runs): for tests and benchmarks.
Vec6 abs_powers(const Vec6& x, const Vec6& y, VectorMath m);

/// [cbrt(x_i)], i = 0..5, for the observer's sig^(2/3): libmvec's cbrt within 2 ulp, or
/// cube_root.h's within 1 ulp where there is no libmvec.
Vec6 cube_roots(const Vec6& x);
Vec6 cube_roots(const Vec6& x, VectorMath m);

/// abs_powers and cube_roots of four components, for four runs' same DOF in lanes
/// (control/laws/ntsmc_batch.h): each component gets exactly the bits abs_powers and cube_roots give it
/// in a six-vector (the same library calls, lane by lane).
void abs_powers_of_four(const double* x, const double* y, double* out);
void cube_roots_of_four(const double* x, double* out);

}  // namespace uuvtrack
