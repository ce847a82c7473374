#pragma once
// The progress line (simulated time, steps per second, ETA), every
// output.progress_interval_s of wall time.
#include <spdlog/logger.h>

#include "mps/app/progress.hpp"
#include "mps/app/run_observer.hpp"

namespace mps::app {

template <int D>
class ProgressObserver final : public RunObserver<D> {
 public:
  ProgressObserver(spdlog::logger& log, Progress& progress) : log_(log), progress_(progress) {}

  void on_step(const StepReport& r, Solver<D>& solver) override;

 private:
  spdlog::logger& log_;
  Progress& progress_;
};

extern template class ProgressObserver<2>;
extern template class ProgressObserver<3>;

}  // namespace mps::app
