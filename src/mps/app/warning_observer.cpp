#include "mps/app/warning_observer.hpp"

namespace mps::app {

template <int D>
void WarningObserver<D>::on_step(const StepReport& r, Solver<D>&) {
  if (!r.ppe_converged)
    log_.warn("step {}: the pressure solve did not converge ({} iterations, residual {:.3e})",
              r.step, r.ppe_iterations, r.ppe_residual);
  if (r.removed_particles > 0)
    log_.warn(
        "step {} (t = {:.6f} s): {} particle(s) left the domain and were removed, {} "
        "remain",
        r.step, r.time, r.removed_particles, r.particles);
}

template class WarningObserver<2>;
template class WarningObserver<3>;

}  // namespace mps::app
