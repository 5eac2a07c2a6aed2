#pragma once
// Moving four runs' vectors in and out of the lanes of one vector (run_lanes.h):
// (simulation/plant_lanes.h, control/laws/ntsmc_batch.cpp): loads, stores and the 4 x 4
// transpose, moves only, so the values' bits are kept. Private to the library. Always inlined:
// the callers are AVX2 and SSE2 functions (vehicle_dynamics.h says why).

#include <cstddef>
#include <cstring>

#include "model/run_lanes.h"
#include "model/vehicle_dynamics.h"

namespace uuvtrack::lane_moves {

using Lanes = RunLanes;

/// Four doubles from p, and back (any alignment).
[[gnu::always_inline]] inline Lanes load_lanes(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store_lanes(double* p, Lanes v) { std::memcpy(p, &v, sizeof v); }

/// The 4 x 4 transpose: rows r[0..3] (one per run) become columns (one per component), and back.
[[gnu::always_inline]] inline void transpose(Lanes (&r)[4]) {
  const Lanes t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6);
  const Lanes t1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);
  const Lanes t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6);
  const Lanes t3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
  r[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  r[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  r[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  r[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

/// Four runs' six-vectors (rows[l], one per run) as six lanes, one per component. kShuffle: by
/// a transpose (fast with AVX2; SSE2 does better element by element).
template <bool kShuffle>
[[gnu::always_inline]] inline void six_columns(const double* const (&rows)[kRunLanes],
                                               Lanes (&col)[6]) {
  if constexpr (kShuffle) {
    Lanes r[4];
    for (int l = 0; l < kRunLanes; ++l) r[l] = load_lanes(rows[l]);
    transpose(r);
    for (int j = 0; j < 4; ++j) col[j] = r[j];
  } else {
    for (int l = 0; l < kRunLanes; ++l)
      for (int j = 0; j < 4; ++j) col[j][l] = rows[l][j];
  }
  for (int l = 0; l < kRunLanes; ++l) col[4][l] = rows[l][4], col[5][l] = rows[l][5];
}

/// The reverse, into the rows of the lanes `keep` names.
template <bool kShuffle>
[[gnu::always_inline]] inline void six_rows(const Lanes (&col)[6], double* const (&rows)[kRunLanes],
                                            const bool (&keep)[kRunLanes]) {
  if constexpr (kShuffle) {
    Lanes r[4] = {col[0], col[1], col[2], col[3]};
    transpose(r);
    for (int l = 0; l < kRunLanes; ++l)
      if (keep[l]) store_lanes(rows[l], r[l]);
  } else {
    for (int l = 0; l < kRunLanes; ++l)
      if (keep[l])
        for (int j = 0; j < 4; ++j) rows[l][j] = col[j][l];
  }
  for (int l = 0; l < kRunLanes; ++l)
    if (keep[l]) rows[l][4] = col[4][l], rows[l][5] = col[5][l];
}

/// Four runs' attitudes in lanes: rows[l] points at run l's sphi, cphi, st, ct, sp, cp
/// (contiguous in Attitude: &attitude.sphi).
template <bool kShuffle>
[[gnu::always_inline]] inline AttitudeOf<Lanes> attitude_columns(
    const double* const (&rows)[kRunLanes]) {
  static_assert(offsetof(Attitude, cp) == offsetof(Attitude, sphi) + 5 * sizeof(double));
  Lanes c[6];
  six_columns<kShuffle>(rows, c);
  return {c[0], c[1], c[2], c[3], c[4], c[5]};
}

/// The first active lane, or -1 when none is.
inline int first_active(const bool (&active)[kRunLanes]) {
  for (int l = 0; l < kRunLanes; ++l)
    if (active[l]) return l;
  return -1;
}

/// src[l] = l for an active lane, else the first active lane (-1 when none is active): every
/// lane then computes on finite inputs, and only the active ones are kept. Returns the first.
inline int lane_sources(const bool (&active)[kRunLanes], int (&src)[kRunLanes]) {
  const int first = first_active(active);
  for (int l = 0; l < kRunLanes; ++l) src[l] = active[l] ? l : first;
  return first;
}

/// One run's vehicle constants into lane `lane` of the lanes' constants (every member of
/// VehicleConstants is a T or an array of T: the two are arrays of doubles and of lanes).
inline void set_lane(VehicleConstants<Lanes>& c, int lane, const VehicleConstants<double>& p) {
  constexpr size_t n = sizeof(VehicleConstants<double>) / sizeof(double);
  static_assert(sizeof(VehicleConstants<Lanes>) == n * sizeof(Lanes));
  Lanes* to = reinterpret_cast<Lanes*>(&c);
  const double* from = reinterpret_cast<const double*>(&p);
  for (size_t i = 0; i < n; ++i) to[i][lane] = from[i];
}

}  // namespace uuvtrack::lane_moves
