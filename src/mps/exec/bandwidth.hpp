#pragma once
// A STREAM-like copy, run with parallel_for on a backend, to put measured
// kernel bandwidths (the PPE's SpMV above all) against what the memory of
// the same machine delivers in the same process.
#include <cstddef>

#include "mps/exec/space.hpp"

namespace mps::exec {

/// Size of the last-level cache the backend's loops see: the L2 of the CUDA
/// device, or the host's L3 (sysconf, then /sys; 32 MiB if neither says).
/// On a virtual machine the host figure may be the whole socket's L3.
std::size_t last_level_cache_bytes(Backend b);

struct CopyBandwidth {
  double best_gbs = 0;  ///< (read + write bytes) / fastest repeat, 1e9 B/s
  double mean_gbs = 0;  ///< (read + write bytes) / mean repeat time
  std::size_t bytes_per_array = 0;
  int repeats = 0;
};

/// Copies one array of bytes_per_array bytes (8-byte elements) into another
/// with parallel_for on b (label "bandwidth_copy"), repeats times after one
/// untimed pass, and counts 2 x bytes_per_array per copy (read + write, the
/// STREAM convention: write-allocate traffic on a CPU is not counted).
CopyBandwidth measure_copy_bandwidth(Backend b, std::size_t bytes_per_array, int repeats);

/// measure_copy_bandwidth(b, bytes, repeats).best_gbs.
double copy_bandwidth_gbs(Backend b, std::size_t bytes_per_array, int repeats);

}  // namespace mps::exec
