#include "uuvtrack/fractional_powers.h"

#include <cmath>
#include <limits>

#if defined(UUVTRACK_HAVE_LIBMVEC)
#include <emmintrin.h>

// glibc's libmvec (GLIBC_2.22), two doubles per call in SSE registers: the x86-64 vector ABI's
// names of exp and log ('b': SSE, 'N2': two lanes unmasked, 'v': a vector argument). Each
// dispatches at load time to the best implementation the processor runs.
extern "C" __m128d _ZGVbN2v_exp(__m128d x);
extern "C" __m128d _ZGVbN2v_log(__m128d x);
extern "C" __m128d _ZGVbN2v_cbrt(__m128d x);  // GLIBC_2.35
#endif

#include "uuvtrack/cube_root.h"

namespace uuvtrack {

namespace {

bool ordinary(double ax) {  // positive, normal and finite: exp(y log x) needs no care
  return ax >= std::numeric_limits<double>::min() && ax <= std::numeric_limits<double>::max();
}

}  // namespace

bool abs_powers_vectorized() {
#if defined(UUVTRACK_HAVE_LIBMVEC)
  return true;
#else
  return false;
#endif
}

Vec6 abs_powers(const Vec6& x, const Vec6& y) {
#if defined(UUVTRACK_HAVE_LIBMVEC)
  // Lanes that are not ordinary (0 outside the DOF set) go in as 1: a special value sends a
  // vector call down its slow path. They are then std::pow's.
  alignas(16) double ax[6], out[6];
  for (int i = 0; i < 6; ++i) {
    const double a = std::abs(x[i]);
    ax[i] = ordinary(a) ? a : 1.0;
  }
  for (int i = 0; i < 6; i += 2) {
    const __m128d ln = _ZGVbN2v_log(_mm_load_pd(ax + i));
    _mm_store_pd(out + i, _ZGVbN2v_exp(_mm_mul_pd(ln, _mm_loadu_pd(y.data() + i))));
  }
  for (int i = 0; i < 6; ++i) {
    const double a = std::abs(x[i]);
    if (!ordinary(a)) out[i] = a == 0.0 && y[i] > 0.0 ? 0.0 : std::pow(a, y[i]);
  }
#else
  double out[6];
  for (int i = 0; i < 6; ++i) out[i] = std::pow(std::abs(x[i]), y[i]);
#endif
  return Vec6(out);
}

Vec6 cube_roots(const Vec6& x) {
#if defined(UUVTRACK_HAVE_LIBMVEC)
  alignas(16) double in[6], out[6];
  for (int i = 0; i < 6; ++i) in[i] = ordinary(std::abs(x[i])) ? x[i] : 1.0;  // as abs_powers
  for (int i = 0; i < 6; i += 2) _mm_store_pd(out + i, _ZGVbN2v_cbrt(_mm_load_pd(in + i)));
  for (int i = 0; i < 6; ++i)
    if (!ordinary(std::abs(x[i]))) out[i] = x[i] == 0.0 ? x[i] : std::cbrt(x[i]);  // +-0: itself
  return Vec6(out);
#else
  return x.unaryExpr([](double v) { return cube_root(v); });
#endif
}

}  // namespace uuvtrack
