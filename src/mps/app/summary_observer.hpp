#pragma once
// The end of a run: summary.json (written on rank 0) and the closing log
// lines, with the decomposition's traffic on several ranks.
#include <array>
#include <cstddef>
#include <string>

#include <spdlog/logger.h>

#include "mps/app/progress.hpp"
#include "mps/app/run_observer.hpp"
#include "mps/app/run_summary.hpp"
#include "mps/exec/space.hpp"
#include "mps/io/case.hpp"
#include "mps/time/domain_exchange.hpp"

namespace mps::app {

template <int D>
class SummaryObserver final : public RunObserver<D> {
 public:
  /// kinds: the fluid, wall and dummy particles at the start; progress
  /// measures the wall time; ex: the decomposition, null on one process.
  SummaryObserver(spdlog::logger& log, const Case& c, const std::array<std::size_t, 3>& kinds,
                  exec::Backend backend, double start_time, const Progress& progress,
                  DomainExchange<D>* ex);

  void on_step(const StepReport& r, Solver<D>&) override { totals_.add(r); }
  void on_finish(RunEnd end, Solver<D>& solver) override;

 private:
  spdlog::logger& log_;
  const Case& case_;
  std::array<std::size_t, 3> kinds_;
  exec::Backend backend_;
  const Progress& progress_;
  DomainExchange<D>* ex_;
  RunTotals totals_;
};

extern template class SummaryObserver<2>;
extern template class SummaryObserver<3>;

}  // namespace mps::app
