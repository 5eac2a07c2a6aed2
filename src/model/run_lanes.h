#pragma once
// Four runs in the lanes of one vector, one run per lane: the type of every batched computation
// (simulation/plant_lanes.h, control/laws/ntsmc_batch.h). Private to the library. Files that
// compute in it (lane_moves.h) build with -Wno-psabi: without AVX, GCC warns that a 32-byte
// vector's calling convention differs from an AVX build's (CMakeLists.txt says why that is safe).

namespace uuvtrack {

/// Four doubles, one per run (GCC's and Clang's vector extensions).
using RunLanes = double __attribute__((vector_size(32)));
inline constexpr int kRunLanes = 4;

}  // namespace uuvtrack
