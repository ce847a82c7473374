#pragma once
// What a run does besides advancing the solver (statistics, frames,
// checkpoints, progress, the summary) is an observer of the run loop.
#include "mps/time/solver.hpp"
#include "mps/time/step_report.hpp"

namespace mps::app {

/// completed: end_time or max_steps reached. diverged: the solver threw a
/// DivergenceError and the DivergencePolicy has written the last good state.
enum class RunEnd { completed, diverged };

template <int D>
class RunObserver {
 public:
  virtual ~RunObserver() = default;

  /// After each step that succeeded; observers are called in the order
  /// the loop was given them, which is the order of their log lines.
  virtual void on_step(const StepReport& /*r*/, Solver<D>& /*solver*/) {}

  /// Once, when the loop ends.
  virtual void on_finish(RunEnd /*end*/, Solver<D>& /*solver*/) {}
};

}  // namespace mps::app
