#pragma once
// The particle frames of a run: one VTU file per frame, listed in
// particles.pvd. A decomposed run gathers the ranks' owned particles into
// one file on rank 0, so that it writes the same frames as a serial run.
#include <cstddef>

#include "mps/core/particle_set.hpp"
#include "mps/io/case.hpp"
#include "mps/io/pvd_collection.hpp"
#include "mps/time/domain_exchange.hpp"

namespace mps::io {

template <int D>
class FrameWriter {
 public:
  /// A fresh run starts an empty collection; a restart passes the loaded
  /// one and the number of frames already written. ex: the decomposition,
  /// null on one process.
  FrameWriter(const OutputParams& output, PvdCollection pvd, std::size_t frames,
              DomainExchange<D>* ex);

  /// The first `owned` particles are this rank's (the ghosts follow).
  /// Collective with a decomposition: every rank calls it.
  void write(const ParticleSet<D>& particles, std::size_t owned, double time);

  std::size_t frames() const { return frames_; }
  /// -1 before the first frame.
  double last_frame_time() const { return last_frame_time_; }

 private:
  OutputParams output_;
  ParticleSet<D> host_;  ///< kept between frames: one allocation per run
  PvdCollection pvd_;
  std::size_t frames_ = 0;
  double last_frame_time_ = -1;
  DomainExchange<D>* ex_;
};

extern template class FrameWriter<2>;
extern template class FrameWriter<3>;

}  // namespace mps::io
