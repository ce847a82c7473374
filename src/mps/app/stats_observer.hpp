#pragma once
// stats.csv: one row per step, the standard columns and this run's own.
#include <cstdint>
#include <string>

#include "mps/app/run_observer.hpp"
#include "mps/io/stats_csv.hpp"

namespace mps::app {

template <int D>
class StatsObserver final : public RunObserver<D> {
 public:
  /// A fresh run creates directory/stats.csv; a restart from last_step
  /// keeps its rows up to that step and appends after them.
  StatsObserver(const std::string& directory, bool restart, std::int64_t last_step);

  void on_step(const StepReport& r, Solver<D>& solver) override;
  void on_finish(RunEnd end, Solver<D>& solver) override;

 private:
  StatsWriter writer_;
};

extern template class StatsObserver<2>;
extern template class StatsObserver<3>;

}  // namespace mps::app
