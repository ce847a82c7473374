#pragma once
// What a run does when the solver diverges: it keeps the state before each
// step, and on a DivergenceError writes that last good state as a frame and
// a checkpoint (mps run then exits with code 3; docs/robustness.md).
#include <cstddef>
#include <string>

#include <spdlog/logger.h>

#include "mps/app/checkpoint_observer.hpp"
#include "mps/app/frame_observer.hpp"
#include "mps/time/divergence_error.hpp"
#include "mps/time/solver.hpp"

namespace mps::app {

template <int D>
class DivergencePolicy {
 public:
  /// directory: named in the log line that points at the last good frame.
  DivergencePolicy(spdlog::logger& log, FrameObserver<D>& frames,
                   CheckpointObserver<D>& checkpoints, std::string directory,
                   exec::Backend backend);

  /// Before each step: the state to fall back on.
  void remember(Solver<D>& solver);

  /// After the step following remember() threw e: puts the last good
  /// particles back into the solver's set and writes them out.
  void recover(const DivergenceError& e, Solver<D>& solver);

 private:
  spdlog::logger& log_;
  FrameObserver<D>& frames_;
  CheckpointObserver<D>& checkpoints_;
  std::string directory_;
  ParticleSet<D> particles_;
  std::size_t owned_ = 0;
  exec::Buffer<Vec<D>> search_;
  SolverState state_;
};

extern template class DivergencePolicy<2>;
extern template class DivergencePolicy<3>;

}  // namespace mps::app
