#include "core/fractional_powers.h"

#include <cmath>
#include <limits>

#include "core/cpu_features.h"
#include "core/cube_root.h"

#if defined(UUVTRACK_HAVE_LIBMVEC)
#include <immintrin.h>

// glibc's libmvec, by the x86-64 vector ABI's names: 'b' SSE2, 'd' AVX2; 'N2', 'N4' lanes,
// unmasked; 'v' a vector argument. exp and log since GLIBC_2.22, cbrt since 2.35. The AVX2 ones
// are declared, and called, only in functions compiled for AVX2, which run only on a processor
// that has it (vector_math()). Its AVX-512 ones ('e', eight lanes: all six components in one
// call) measured slower on this project's machine, an AMD EPYC: 42 against 26 ns for six
// powers, 32 against 20 ns for six cube roots with masked loads, and no faster from aligned
// buffers.
extern "C" __m128d _ZGVbN2v_exp(__m128d x);
extern "C" __m128d _ZGVbN2v_log(__m128d x);
extern "C" __m128d _ZGVbN2v_cbrt(__m128d x);
extern "C" __attribute__((target("avx2"))) __m256d _ZGVdN4v_exp(__m256d x);
extern "C" __attribute__((target("avx2"))) __m256d _ZGVdN4v_log(__m256d x);
extern "C" __attribute__((target("avx2"))) __m256d _ZGVdN4v_cbrt(__m256d x);
#endif

namespace uuvtrack {

namespace {

constexpr double kSmallest = std::numeric_limits<double>::min();  // smallest normal
constexpr double kLargest = std::numeric_limits<double>::max();

// Each kernel takes the six components, passes those that are not ordinary (zero, subnormal,
// infinite, NaN: 0 outside the DOF set) and the unused lanes in as 1, since a special value
// sends a libmvec call down its slow path, and returns the bits of the components it did not
// compute, which are then std::pow's (std::cbrt's).

#if defined(UUVTRACK_HAVE_LIBMVEC)

/// The lanes of `v` that are ordinary, as a mask, and `v` with the others replaced by 1.
__m128d ordinary_or_one(__m128d v, unsigned& ok_bits) {
  const __m128d a = _mm_andnot_pd(_mm_set1_pd(-0.0), v);
  const __m128d ok =
      _mm_and_pd(_mm_cmpge_pd(a, _mm_set1_pd(kSmallest)), _mm_cmple_pd(a, _mm_set1_pd(kLargest)));
  ok_bits = static_cast<unsigned>(_mm_movemask_pd(ok));
  return _mm_or_pd(_mm_and_pd(ok, v), _mm_andnot_pd(ok, _mm_set1_pd(1.0)));
}

/// powers_sse2 and cube_roots_sse2 of n components (n even).
unsigned powers_sse2(const double* x, const double* y, double* out, int n = 6) {
  unsigned skipped = 0;
  for (int i = 0; i < n; i += 2) {
    unsigned ok = 0;
    const __m128d a = _mm_andnot_pd(_mm_set1_pd(-0.0), ordinary_or_one(_mm_loadu_pd(x + i), ok));
    _mm_storeu_pd(out + i, _ZGVbN2v_exp(_mm_mul_pd(_ZGVbN2v_log(a), _mm_loadu_pd(y + i))));
    skipped |= (~ok & 3u) << i;
  }
  return skipped;
}

unsigned cube_roots_sse2(const double* x, double* out, int n = 6) {
  unsigned skipped = 0;
  for (int i = 0; i < n; i += 2) {
    unsigned ok = 0;
    _mm_storeu_pd(out + i, _ZGVbN2v_cbrt(ordinary_or_one(_mm_loadu_pd(x + i), ok)));
    skipped |= (~ok & 3u) << i;
  }
  return skipped;
}

/// Components i..i+3 of a six-vector, the lanes past the sixth 1.
__attribute__((target("avx2"))) __m256d load_four(const double* v, int i) {
  if (i == 0) return _mm256_loadu_pd(v);
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(v + 4)), _mm_set1_pd(1.0), 1);
}

__attribute__((target("avx2"))) void store_four(double* out, int i, __m256d r) {
  if (i == 0)
    _mm256_storeu_pd(out, r);
  else
    _mm_storeu_pd(out + 4, _mm256_castpd256_pd128(r));
}

/// The lanes of `v` that are ordinary, as a mask, and `v` with the others replaced by 1.
__attribute__((target("avx2"))) __m256d ordinary_or_one(__m256d v, unsigned& ok_bits) {
  const __m256d a = _mm256_andnot_pd(_mm256_set1_pd(-0.0), v);
  const __m256d ok = _mm256_and_pd(_mm256_cmp_pd(a, _mm256_set1_pd(kSmallest), _CMP_GE_OQ),
                                   _mm256_cmp_pd(a, _mm256_set1_pd(kLargest), _CMP_LE_OQ));
  ok_bits = static_cast<unsigned>(_mm256_movemask_pd(ok));
  return _mm256_blendv_pd(_mm256_set1_pd(1.0), v, ok);
}

/// |x|^y of four lanes, the lanes that are not ordinary (ok_bits clear) computed as for 1.
__attribute__((target("avx2"))) __m256d four_powers(__m256d x, __m256d y, unsigned& ok_bits) {
  const __m256d a = _mm256_andnot_pd(_mm256_set1_pd(-0.0), ordinary_or_one(x, ok_bits));
  return _ZGVdN4v_exp(_mm256_mul_pd(_ZGVdN4v_log(a), y));
}

__attribute__((target("avx2"))) unsigned powers_avx2(const double* x, const double* y,
                                                     double* out) {
  unsigned skipped = 0;
  for (int i = 0; i < 6; i += 4) {
    unsigned ok = 0;
    store_four(out, i, four_powers(load_four(x, i), load_four(y, i), ok));
    skipped |= (~ok & 15u) << i;
  }
  return skipped & 63u;
}

__attribute__((target("avx2"))) unsigned cube_roots_avx2(const double* x, double* out) {
  unsigned skipped = 0;
  for (int i = 0; i < 6; i += 4) {
    unsigned ok = 0;
    store_four(out, i, _ZGVdN4v_cbrt(ordinary_or_one(load_four(x, i), ok)));
    skipped |= (~ok & 15u) << i;
  }
  return skipped & 63u;
}

__attribute__((target("avx2"))) unsigned powers_of_four_avx2(const double* x, const double* y,
                                                             double* out) {
  unsigned ok = 0;
  _mm256_storeu_pd(out, four_powers(_mm256_loadu_pd(x), _mm256_loadu_pd(y), ok));
  return ~ok & 15u;
}

__attribute__((target("avx2"))) unsigned cube_roots_of_four_avx2(const double* x, double* out) {
  unsigned ok = 0;
  _mm256_storeu_pd(out, _ZGVdN4v_cbrt(ordinary_or_one(_mm256_loadu_pd(x), ok)));
  return ~ok & 15u;
}

#endif  // UUVTRACK_HAVE_LIBMVEC

/// The components the vector calls skipped (bit i: component i), by std::pow.
void pow_where_skipped(const double* x, const double* y, double* out, unsigned skipped) {
  for (int i = 0; skipped != 0; ++i, skipped >>= 1) {
    if (!(skipped & 1u)) continue;
    const double a = std::abs(x[i]);
    out[i] = a == 0.0 && y[i] > 0.0 ? 0.0 : std::pow(a, y[i]);
  }
}

/// The same for cube roots, by std::cbrt.
void cbrt_where_skipped(const double* x, double* out, unsigned skipped) {
  for (int i = 0; skipped != 0; ++i, skipped >>= 1)
    if (skipped & 1u) out[i] = x[i] == 0.0 ? x[i] : std::cbrt(x[i]);  // +-0: itself
}

VectorMath widest_vector_math() {
#if defined(UUVTRACK_HAVE_LIBMVEC)
  if (processor_has_avx2()) return VectorMath::kAvx2;
  return VectorMath::kSse2;  // part of x86-64
#else
  return VectorMath::kScalar;
#endif
}

}  // namespace

VectorMath vector_math() {
  static const VectorMath widest = widest_vector_math();
  return widest;
}

bool vector_math_runs(VectorMath m) {
  return static_cast<int>(m) <= static_cast<int>(vector_math());
}

const char* vector_math_name(VectorMath m) {
  switch (m) {
    case VectorMath::kAvx2:
      return "avx2";
    case VectorMath::kSse2:
      return "sse2";
    case VectorMath::kScalar:
      break;
  }
  return "scalar";
}

Vec6 abs_powers(const Vec6& x, const Vec6& y) { return abs_powers(x, y, vector_math()); }

Vec6 abs_powers(const Vec6& x, const Vec6& y, VectorMath m) {
  Vec6 out;
  unsigned skipped = 63u;
#if defined(UUVTRACK_HAVE_LIBMVEC)
  if (m == VectorMath::kAvx2)
    skipped = powers_avx2(x.data(), y.data(), out.data());
  else if (m == VectorMath::kSse2)
    skipped = powers_sse2(x.data(), y.data(), out.data());
#else
  (void)m;
#endif
  pow_where_skipped(x.data(), y.data(), out.data(), skipped);
  return out;
}

void abs_powers_of_four(const double* x, const double* y, double* out) {
  unsigned skipped = 15u;
#if defined(UUVTRACK_HAVE_LIBMVEC)
  const VectorMath m = vector_math();
  if (m == VectorMath::kAvx2)
    skipped = powers_of_four_avx2(x, y, out);
  else if (m == VectorMath::kSse2)
    skipped = powers_sse2(x, y, out, 4);
#endif
  pow_where_skipped(x, y, out, skipped);
}

Vec6 cube_roots(const Vec6& x) { return cube_roots(x, vector_math()); }

Vec6 cube_roots(const Vec6& x, VectorMath m) {
  if (m == VectorMath::kScalar) return x.unaryExpr([](double v) { return cube_root(v); });
  Vec6 out;
  unsigned skipped = 63u;
#if defined(UUVTRACK_HAVE_LIBMVEC)
  if (m == VectorMath::kAvx2)
    skipped = cube_roots_avx2(x.data(), out.data());
  else if (m == VectorMath::kSse2)
    skipped = cube_roots_sse2(x.data(), out.data());
#endif
  cbrt_where_skipped(x.data(), out.data(), skipped);
  return out;
}

void cube_roots_of_four(const double* x, double* out) {
  const VectorMath m = vector_math();
  if (m == VectorMath::kScalar) {
    for (int i = 0; i < 4; ++i) out[i] = cube_root(x[i]);
    return;
  }
  unsigned skipped = 15u;
#if defined(UUVTRACK_HAVE_LIBMVEC)
  if (m == VectorMath::kAvx2)
    skipped = cube_roots_of_four_avx2(x, out);
  else if (m == VectorMath::kSse2)
    skipped = cube_roots_sse2(x, out, 4);
#endif
  cbrt_where_skipped(x, out, skipped);
}

}  // namespace uuvtrack
