#include "mps/io/checkpoint_writer.hpp"

#include <utility>

#include "mps/io/checkpoint.hpp"

namespace mps::io {

template <int D>
CheckpointWriter<D>::CheckpointWriter(std::string directory, double particle_spacing,
                                      std::uint64_t written, DomainExchange<D>* ex)
    : directory_(std::move(directory)),
      particle_spacing_(particle_spacing),
      written_(written),
      ex_(ex),
      gathered_(exec::Backend::host),
      no_search_(exec::Backend::host) {}

template <int D>
std::string CheckpointWriter<D>::write(const ParticleSet<D>& p, std::size_t owned,
                                       const SolverState& s, const OutputSchedule& schedule,
                                       const exec::Buffer<Vec<D>>& search) {
  CheckpointInfo info;
  info.time = s.time;
  info.step = s.step;
  info.max_speed = s.max_speed;
  info.ppe_failures = s.consecutive_ppe_failures;
  info.next_output = schedule.next_output;
  info.frames = schedule.frames;
  info.next_checkpoint = schedule.next_checkpoint;
  info.checkpoints = ++written_;
  info.particle_spacing = particle_spacing_;
  if (!ex_) return write_checkpoint<D>(directory_, info, p, search);
  ex_->gather(p, owned, gathered_);
  if (ex_->rank() != 0) return "";
  return write_checkpoint<D>(directory_, info, gathered_, no_search_);
}

template class CheckpointWriter<2>;
template class CheckpointWriter<3>;

}  // namespace mps::io
