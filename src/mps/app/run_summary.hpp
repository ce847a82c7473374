#pragma once
// Totals collected over a run, turned into summary.json at the end.
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "mps/exec/space.hpp"
#include "mps/io/case.hpp"
#include "mps/time/step_report.hpp"

namespace mps::app {

struct RunTotals {
  long steps = 0;
  long long particle_steps = 0;
  long long ppe_iterations = 0;
  double start_time = 0, end_time = 0, wall_s = 0;
  std::string status = "completed";

  void add(const StepReport& r) {
    ++steps;
    particle_steps += static_cast<long long>(r.particles);
    ppe_iterations += r.ppe_iterations;
  }
};

/// distributed: the decomposition's figures of a run on several ranks
/// (empty on one process).
void write_run_summary(const Case& c, const std::array<std::size_t, 3>& kinds, const RunTotals& t,
                       exec::Backend backend, const std::string& path, int ranks = 1,
                       std::vector<std::pair<std::string, double>> distributed = {});

}  // namespace mps::app
