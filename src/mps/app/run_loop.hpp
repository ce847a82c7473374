#pragma once
// The run loop: steps the solver until the end time (or max_steps) and
// tells the observers; nothing else.
#include <span>

#include "mps/app/divergence_policy.hpp"
#include "mps/app/run_observer.hpp"
#include "mps/time/solver.hpp"

namespace mps::app {

struct RunLimits {
  double end_time = 0;
  double time_eps = 0;  ///< a run within this of end_time is done
  long max_steps = -1;  ///< steps of this run (< 0: no limit)
};

template <int D>
RunEnd run_loop(Solver<D>& solver, const RunLimits& limits,
                std::span<RunObserver<D>* const> observers, DivergencePolicy<D>& divergence);

}  // namespace mps::app
