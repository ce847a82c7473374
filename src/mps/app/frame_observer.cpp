#include "mps/app/frame_observer.hpp"

#include <utility>

namespace mps::app {

template <int D>
FrameObserver<D>::FrameObserver(io::FrameWriter<D> writer, double next_output, double interval)
    : writer_(std::move(writer)),
      next_output_(next_output),
      interval_(interval),
      eps_(1e-9 * interval) {}

template <int D>
void FrameObserver<D>::on_step(const StepReport&, Solver<D>& solver) {
  if (solver.time() < next_output_ - eps_) return;
  writer_.write(solver.particles(), solver.owned(), solver.time());
  while (next_output_ <= solver.time() + eps_) next_output_ += interval_;
}

template <int D>
void FrameObserver<D>::on_finish(RunEnd end, Solver<D>& solver) {
  if (end == RunEnd::completed && writer_.last_frame_time() < solver.time())
    writer_.write(solver.particles(), solver.owned(), solver.time());
}

template class FrameObserver<2>;
template class FrameObserver<3>;

}  // namespace mps::app
