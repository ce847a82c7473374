#include "mps/app/checkpoint_observer.hpp"

#include <string>
#include <utility>

namespace mps::app {

template <int D>
CheckpointObserver<D>::CheckpointObserver(spdlog::logger& log, io::CheckpointWriter<D> writer,
                                          const FrameObserver<D>& frames, double interval,
                                          double next_checkpoint, long last_step)
    : log_(log),
      writer_(std::move(writer)),
      frames_(frames),
      interval_(interval),
      eps_(1e-9 * interval),
      next_checkpoint_(next_checkpoint),
      last_step_(last_step) {}

template <int D>
void CheckpointObserver<D>::on_step(const StepReport&, Solver<D>& solver) {
  if (interval_ <= 0 || solver.time() < next_checkpoint_ - eps_) return;
  // Advanced first: the checkpoint records when the next one is due.
  while (next_checkpoint_ <= solver.time() + eps_) next_checkpoint_ += interval_;
  write(solver.particles(), solver.owned(), solver.state(), solver.search_positions());
}

template <int D>
void CheckpointObserver<D>::on_finish(RunEnd end, Solver<D>& solver) {
  if (end == RunEnd::completed && interval_ > 0 && last_step_ != solver.step_count())
    write(solver.particles(), solver.owned(), solver.state(), solver.search_positions());
}

template <int D>
void CheckpointObserver<D>::write(const ParticleSet<D>& p, std::size_t owned, const SolverState& s,
                                  const exec::Buffer<Vec<D>>& search) {
  last_step_ = s.step;
  const io::OutputSchedule schedule{frames_.next_output(), frames_.frames(), next_checkpoint_};
  const std::string path = writer_.write(p, owned, s, schedule, search);
  if (!path.empty()) log_.info("checkpoint: {} (step {}, t = {:.6f} s)", path, s.step, s.time);
}

template class CheckpointObserver<2>;
template class CheckpointObserver<3>;

}  // namespace mps::app
