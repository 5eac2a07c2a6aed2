#pragma once
/// Two doubles in one 16-byte vector (GCC's and Clang's vector extensions: an SSE2 register on
/// x86-64, NEON on arm64, scalar code elsewhere), for the sliding-mode laws' loops over six
/// components as three pairs. GCC does not vectorize those loops from scalar code: their
/// sign(x) products and selections become branches or integer conversions. The laws' arithmetic
/// on pairs is ntsmc_law.h's, which gives, lane by lane, exactly the bits of scalar code.

#include <cstring>

#include "uuvtrack/core/types.h"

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

/// Where a component is in the DOF set, as a mask for `mask ? a : b`.
inline MaskPair in_set(const Vec6& dof_mask, int k) { return pair_at(dof_mask, k) != 0.0; }

}  // namespace uuvtrack
