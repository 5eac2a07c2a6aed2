#pragma once
/// What this processor runs, checked once: the vector code chooses its widest build by it
/// (fractional_powers.h, plant_lanes.h, ntsmc_batch.h).

namespace uuvtrack {

/// Whether the processor runs AVX2 (always false off x86-64).
bool processor_has_avx2();

}  // namespace uuvtrack
