#pragma once
// Checkpoints: the whole state of a run in one versioned binary file, so that
// `mps run CASE --restart FILE` continues it bit-identically (same binary,
// same backend and thread count). Host code; the format is documented in
// docs/robustness.md:
//
//   header (little-endian, 128 bytes)
//     char[8]  magic "MPSCKPT\0"
//     u32      version (kCheckpointVersion)
//     u32      dimension (2 | 3)
//     u32      sizeof(Real) (8 double, 4 single)
//     u32      flags (bit 0: search positions present)
//     u64      particle count n
//     f64      time, i64 step
//     f64      next output time, u64 frames written
//     f64      next checkpoint time, u64 checkpoints written
//     f64      max speed (Solver state for next_dt), i32 consecutive PPE failures, u32 zero
//     f64      particle spacing l0 of the case (checked on restart)
//     u64      payload bytes, u64 FNV-1a 64 hash of the payload
//     zero padding to 128 bytes
//   payload, arrays of n entries in particle order:
//     pos, vel (D Real each), pressure, pnd, pnd_k, pnd_km1 (Real),
//     kind, surface (u8), id (i64), then search positions (D Real) if flagged
#include <cstdint>
#include <stdexcept>
#include <string>

#include "mps/core/particle_set.hpp"

namespace mps::io {

inline constexpr std::uint32_t kCheckpointVersion = 1;

/// A checkpoint that cannot be used (missing, truncated, corrupt, another
/// version, dimension or precision). The app maps it to exit code 2; the
/// message names the file and what is wrong.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The scalars of a checkpoint: the solver's and the run loop's.
struct CheckpointInfo {
  std::uint32_t version = kCheckpointVersion;
  int dimension = 2;
  int real_bytes = sizeof(Real);
  std::uint64_t particles = 0;
  double time = 0;
  std::int64_t step = 0;
  double next_output = 0;
  std::uint64_t frames = 0;
  double next_checkpoint = 0;
  std::uint64_t checkpoints = 0;
  double max_speed = 0;
  std::int32_t ppe_failures = 0;
  double particle_spacing = 0;
  bool has_search_positions = false;
};

/// The file name of the checkpoint of a step: checkpoint_NNNNNN.bin.
std::string checkpoint_name(std::int64_t step);

/// Serialises a checkpoint (particles in any backend; copied to the host).
/// search_positions may be empty (then the restart rebuilds the neighbour
/// list at the current positions and is not bit-identical).
template <int D>
std::string encode_checkpoint(const CheckpointInfo& info, const ParticleSet<D>& particles,
                              const exec::Buffer<Vec<D>>& search_positions);

/// Writes encode_checkpoint() atomically to dir/checkpoint_NNNNNN.bin and to
/// dir/checkpoint_latest.bin; returns the numbered path. Throws
/// std::runtime_error naming the path when it cannot be written.
template <int D>
std::string write_checkpoint(const std::string& dir, const CheckpointInfo& info,
                             const ParticleSet<D>& particles,
                             const exec::Buffer<Vec<D>>& search_positions);

/// Reads and validates the header only (magic, version, sizes, hash of the
/// payload); throws CheckpointError.
CheckpointInfo read_checkpoint_info(const std::string& path);

/// Reads a whole checkpoint into host particles (resized) and host search
/// positions (empty if absent); throws CheckpointError, also when its
/// dimension is not D or its precision not Real.
template <int D>
CheckpointInfo read_checkpoint(const std::string& path, ParticleSet<D>& particles,
                               exec::Buffer<Vec<D>>& search_positions);

/// Decodes checkpoint bytes (what read_checkpoint does after reading the
/// file); name is used in messages.
template <int D>
CheckpointInfo decode_checkpoint(const std::string& bytes, const std::string& name,
                                 ParticleSet<D>& particles, exec::Buffer<Vec<D>>& search_positions);

}  // namespace mps::io
