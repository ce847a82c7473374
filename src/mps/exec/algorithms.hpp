#pragma once
// Whole-array primitives with a host (OpenMP) and a CUDA (CUB) implementation.
#include <cstdint>

#include "mps/exec/buffer.hpp"
#include "mps/exec/config.hpp"

namespace mps::exec {

/// offsets[i] = sum of counts[0..i), offsets[n] = total; offsets has n + 1
/// entries. Returns the total. Both views live in the space b.
Offset exclusive_scan_counts(Backend b, const char* label, View<const Index> counts,
                             View<Offset> offsets);

/// Stable sort of (keys, values) by key, in place. Only the lowest key_bits
/// bits of the keys are significant (fewer bits, fewer radix passes).
void sort_pairs(Backend b, const char* label, View<std::uint32_t> keys, View<Index> values,
                int key_bits = 32);

}  // namespace mps::exec
