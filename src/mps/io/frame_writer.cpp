#include "mps/io/frame_writer.hpp"

#include <string>
#include <utility>

#include "mps/io/vtu_writer.hpp"

namespace mps::io {

template <int D>
FrameWriter<D>::FrameWriter(const OutputParams& output, PvdCollection pvd, std::size_t frames,
                            DomainExchange<D>* ex)
    : output_(output), host_(exec::Backend::host), pvd_(std::move(pvd)), frames_(frames), ex_(ex) {
  if (!pvd_.entries().empty()) last_frame_time_ = pvd_.entries().back().time;
}

template <int D>
void FrameWriter<D>::write(const ParticleSet<D>& particles, std::size_t owned, double time) {
  if (ex_)
    ex_->gather(particles, owned, host_);
  else
    host_.copy_from(particles);
  const std::string name = vtu_frame_name(frames_);
  if (!ex_ || ex_->rank() == 0) {
    write_vtu<D>(output_.directory + "/" + name, host_, output_.fields, output_.encoding, time);
    pvd_.add(time, name);
  }
  ++frames_;
  last_frame_time_ = time;
}

template class FrameWriter<2>;
template class FrameWriter<3>;

}  // namespace mps::io
