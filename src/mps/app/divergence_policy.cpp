#include "mps/app/divergence_policy.hpp"

#include <utility>

namespace mps::app {

template <int D>
DivergencePolicy<D>::DivergencePolicy(spdlog::logger& log, FrameObserver<D>& frames,
                                      CheckpointObserver<D>& checkpoints, std::string directory,
                                      exec::Backend backend)
    : log_(log),
      frames_(frames),
      checkpoints_(checkpoints),
      directory_(std::move(directory)),
      particles_(backend),
      search_(backend) {}

template <int D>
void DivergencePolicy<D>::remember(Solver<D>& solver) {
  particles_.copy_from(solver.particles());
  owned_ = solver.owned();
  exec::deep_copy(search_, solver.search_positions());
  state_ = solver.state();
}

template <int D>
void DivergencePolicy<D>::recover(const DivergenceError& e, Solver<D>& solver) {
  // e.step() is the solver's count when it noticed; the step that failed
  // is the one after the last good state.
  log_.error("the run diverged at step {} (t = {:.6f} s): {}", state_.step + 1, e.time(), e.what());
  ParticleSet<D>& particles = solver.particles();
  particles.copy_from(particles_);
  if (frames_.last_frame_time() < state_.time) frames_.write(particles, owned_, state_.time);
  log_.error("the last good state (step {}, t = {:.6f} s) is frame {} in {}", state_.step,
             state_.time, frames_.frames() - 1, directory_);
  checkpoints_.write(particles, owned_, state_, search_);
}

template class DivergencePolicy<2>;
template class DivergencePolicy<3>;

}  // namespace mps::app
