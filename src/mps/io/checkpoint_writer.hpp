#pragma once
// What goes into a checkpoint of a run: the particles (gathered from every
// rank of a decomposition), the solver's state, and where the run's output
// schedule stands, so that a restart continues frames and checkpoints
// where this run left them.
#include <cstddef>
#include <cstdint>
#include <string>

#include "mps/core/particle_set.hpp"
#include "mps/exec/buffer.hpp"
#include "mps/time/domain_exchange.hpp"
#include "mps/time/solver.hpp"

namespace mps::io {

/// The run loop's counters that a checkpoint keeps besides the solver's.
struct OutputSchedule {
  double next_output = 0;
  std::uint64_t frames = 0;  ///< written so far
  double next_checkpoint = 0;
};

template <int D>
class CheckpointWriter {
 public:
  /// written: checkpoints of this run so far (a restart continues the
  /// count). ex: the decomposition, null on one process.
  CheckpointWriter(std::string directory, double particle_spacing, std::uint64_t written,
                   DomainExchange<D>* ex);

  /// Writes the particles p (the first `owned` on each rank) in the state
  /// s; returns the numbered path, or "" on ranks other than 0. Collective
  /// with a decomposition: rank 0 writes the gathered particles without
  /// search positions (a restart of it is then not bit-identical, and says
  /// so).
  std::string write(const ParticleSet<D>& p, std::size_t owned, const SolverState& s,
                    const OutputSchedule& schedule, const exec::Buffer<Vec<D>>& search);

 private:
  std::string directory_;
  double particle_spacing_;
  std::uint64_t written_;
  DomainExchange<D>* ex_;
  ParticleSet<D> gathered_;
  exec::Buffer<Vec<D>> no_search_;
};

extern template class CheckpointWriter<2>;
extern template class CheckpointWriter<3>;

}  // namespace mps::io
