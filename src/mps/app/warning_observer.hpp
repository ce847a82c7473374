#pragma once
// Warnings about a step that went through but not as it should: a pressure
// solve that did not converge, particles that left the domain.
#include <spdlog/logger.h>

#include "mps/app/run_observer.hpp"

namespace mps::app {

template <int D>
class WarningObserver final : public RunObserver<D> {
 public:
  explicit WarningObserver(spdlog::logger& log) : log_(log) {}

  void on_step(const StepReport& r, Solver<D>& solver) override;

 private:
  spdlog::logger& log_;
};

extern template class WarningObserver<2>;
extern template class WarningObserver<3>;

}  // namespace mps::app
