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
  if (r.wall_penetrations > 0) {
    wall_penetrations_ += r.wall_penetrations;
    ++wall_penetration_steps_;
  }
}

template <int D>
void WarningObserver<D>::on_finish(RunEnd, Solver<D>&) {
  if (wall_penetrations_ > 0)
    log_.warn(
        "walls: {} time(s) in {} step(s) a fluid particle reached the plane of a wall's first "
        "layer and was put back in front of it (scheme.wall_penetration; stats.csv "
        "wall_penetrations)",
        wall_penetrations_, wall_penetration_steps_);
}

template class WarningObserver<2>;
template class WarningObserver<3>;

}  // namespace mps::app
