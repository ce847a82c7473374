#include "mps/app/run_loop.hpp"

#include "mps/time/divergence_error.hpp"

namespace mps::app {

template <int D>
RunEnd run_loop(Solver<D>& solver, const RunLimits& limits,
                std::span<RunObserver<D>* const> observers, DivergencePolicy<D>& divergence) {
  RunEnd end = RunEnd::completed;
  long steps = 0;
  while (solver.time() < limits.end_time - limits.time_eps &&
         (limits.max_steps < 0 || steps < limits.max_steps)) {
    divergence.remember(solver);
    StepReport r;
    try {
      r = solver.step();
    } catch (const DivergenceError& e) {
      divergence.recover(e, solver);
      end = RunEnd::diverged;
      break;
    }
    ++steps;
    for (RunObserver<D>* o : observers) o->on_step(r, solver);
  }
  for (RunObserver<D>* o : observers) o->on_finish(end, solver);
  return end;
}

template RunEnd run_loop<2>(Solver<2>&, const RunLimits&, std::span<RunObserver<2>* const>,
                            DivergencePolicy<2>&);
template RunEnd run_loop<3>(Solver<3>&, const RunLimits&, std::span<RunObserver<3>* const>,
                            DivergencePolicy<3>&);

}  // namespace mps::app
