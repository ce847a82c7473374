#pragma once
// Frames every output_interval of simulated time, and one of the final
// state when the run completes between two of them.
#include <cstddef>

#include "mps/app/run_observer.hpp"
#include "mps/io/frame_writer.hpp"

namespace mps::app {

template <int D>
class FrameObserver final : public RunObserver<D> {
 public:
  /// next_output: when the first frame after the start is due.
  FrameObserver(io::FrameWriter<D> writer, double next_output, double interval);

  void on_step(const StepReport& r, Solver<D>& solver) override;
  void on_finish(RunEnd end, Solver<D>& solver) override;

  /// A frame now, off the schedule (the initial state, the last good one).
  void write(const ParticleSet<D>& particles, std::size_t owned, double time) {
    writer_.write(particles, owned, time);
  }

  double next_output() const { return next_output_; }
  std::size_t frames() const { return writer_.frames(); }
  double last_frame_time() const { return writer_.last_frame_time(); }

 private:
  io::FrameWriter<D> writer_;
  double next_output_;
  double interval_;
  double eps_;  ///< frame times are met within this despite rounding of dt sums
};

extern template class FrameObserver<2>;
extern template class FrameObserver<3>;

}  // namespace mps::app
