#pragma once
/// Two doubles in one 16-byte vector (GCC's and Clang's vector extensions: an SSE2 register on
/// x86-64, NEON on arm64, scalar code elsewhere), for the sliding-mode laws' loops over six
/// components as three pairs. GCC does not vectorize those loops from scalar code: their
/// sign(x) products and selections become branches or integer conversions. Each function here
/// gives, lane by lane, exactly the bits of its scalar counterpart.

#include <cmath>
#include <cstring>

#include "uuvtrack/types.h"

namespace uuvtrack {

using DoublePair = double __attribute__((vector_size(16)));
using MaskPair = long long __attribute__((vector_size(16)));  ///< all ones where a comparison holds

/// Components 2k and 2k + 1 of a six-vector (k = 0, 1, 2).
inline DoublePair pair_at(const Vec6& v, int k) {
  DoublePair p;
  std::memcpy(&p, v.data() + 2 * k, sizeof p);
  return p;
}
inline void set_pair(Vec6& v, int k, DoublePair p) { std::memcpy(v.data() + 2 * k, &p, sizeof p); }

/// sign(x) of types.h: 1, 0 or -1 (0 for NaN).
inline DoublePair sign(DoublePair x) {
  const DoublePair zero = {0.0, 0.0}, one = {1.0, 1.0};
  return x > zero ? one : (x < zero ? -one : zero);
}

/// std::abs: the sign bit cleared (so that -0 gives +0, as std::abs does).
inline DoublePair abs(DoublePair x) {
  const MaskPair magnitude = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
  return reinterpret_cast<DoublePair>(reinterpret_cast<MaskPair>(x) & magnitude);
}

inline DoublePair sqrt(DoublePair x) { return DoublePair{std::sqrt(x[0]), std::sqrt(x[1])}; }

/// Where a component is in the DOF set, as a mask for `mask ? a : b`.
inline MaskPair in_set(const Vec6& dof_mask, int k) { return pair_at(dof_mask, k) != 0.0; }

}  // namespace uuvtrack
