#pragma once
// Checkpoints every checkpoint_interval of simulated time (none when it is
// 0), and one of the final state when the run completes after the last.
#include <cstddef>
#include <cstdint>

#include <spdlog/logger.h>

#include "mps/app/frame_observer.hpp"
#include "mps/app/run_observer.hpp"
#include "mps/io/checkpoint_writer.hpp"

namespace mps::app {

template <int D>
class CheckpointObserver final : public RunObserver<D> {
 public:
  /// next_checkpoint: when the first one after the start is due;
  /// last_step: the step of the latest checkpoint so far (-1: none). The
  /// frames observer supplies the output schedule each checkpoint records.
  CheckpointObserver(spdlog::logger& log, io::CheckpointWriter<D> writer,
                     const FrameObserver<D>& frames, double interval, double next_checkpoint,
                     long last_step);

  void on_step(const StepReport& r, Solver<D>& solver) override;
  void on_finish(RunEnd end, Solver<D>& solver) override;

  /// A checkpoint now of p (the first `owned` on each rank) in the state s,
  /// off the schedule (the last good state). Collective with a decomposition.
  void write(const ParticleSet<D>& p, std::size_t owned, const SolverState& s,
             const exec::Buffer<Vec<D>>& search);

 private:
  spdlog::logger& log_;
  io::CheckpointWriter<D> writer_;
  const FrameObserver<D>& frames_;
  double interval_;
  double eps_;  ///< checkpoint times are met within this despite rounding of dt sums
  double next_checkpoint_;
  long last_step_;
};

extern template class CheckpointObserver<2>;
extern template class CheckpointObserver<3>;

}  // namespace mps::app
