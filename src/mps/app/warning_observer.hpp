#pragma once
// Warnings about a step that went through but not as it should: a pressure
// solve that did not converge, particles that left the domain; and, once at
// the end, how many fluid particles were put back in front of a wall (a
// count per step would flood the log of a splash).
#include <spdlog/logger.h>

#include <cstddef>

#include "mps/app/run_observer.hpp"

namespace mps::app {

template <int D>
class WarningObserver final : public RunObserver<D> {
 public:
  explicit WarningObserver(spdlog::logger& log) : log_(log) {}

  void on_step(const StepReport& r, Solver<D>& solver) override;
  void on_finish(RunEnd end, Solver<D>& solver) override;

 private:
  spdlog::logger& log_;
  std::size_t wall_penetrations_ = 0;
  long wall_penetration_steps_ = 0;
};

extern template class WarningObserver<2>;
extern template class WarningObserver<3>;

}  // namespace mps::app
