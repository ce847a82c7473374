#include "mps/app/progress_observer.hpp"

namespace mps::app {

template <int D>
void ProgressObserver<D>::on_step(const StepReport& r, Solver<D>&) {
  if (progress_.due()) log_.info("{}", progress_.line(r.time, r.step, r.dt, r.particles));
}

template class ProgressObserver<2>;
template class ProgressObserver<3>;

}  // namespace mps::app
