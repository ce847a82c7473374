#pragma once
// summary.json: what a run did and how fast, written once at the end (and
// when it stops early), for benchmarks and scripts.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mps/exec/timers.hpp"

namespace mps {

struct RunSummary {
  std::string case_name;
  std::string status = "completed";  ///< "completed", "diverged", "stopped", ...
  std::size_t fluid_particles = 0, wall_particles = 0, dummy_particles = 0;
  std::int64_t steps = 0;
  double start_time = 0, end_time = 0;  ///< simulated (s)
  double wall_seconds = 0;
  int threads = 1;
  std::string backend;                         ///< "host" or "cuda"
  std::string device;                          ///< CPU or GPU description
  std::string precision;                       ///< "double" or "single"
  std::int64_t ppe_iterations = 0;             ///< summed over all steps
  std::vector<exec::TimerEntry> kernel_times;  ///< of rank 0 in a run on several
  int ranks = 1;                               ///< MPI ranks
  /// Runs on several ranks: the decomposition's figures ("distributed").
  std::vector<std::pair<std::string, double>> distributed;

  // Derived by finalize() when left at 0.
  double particle_steps_per_second = 0;
  double wall_seconds_per_simulated_second = 0;
  double ppe_iterations_per_step = 0;

  std::size_t particles() const { return fluid_particles + wall_particles + dummy_particles; }

  /// Fills the derived rates from the counts (0 where undefined) and
  /// kernel_times from exec::Timers::global() when it is empty.
  void finalize();
};

/// Writes s as JSON to path, atomically. Keys: docs/output-format.md.
void write_summary_json(const RunSummary& s, const std::string& path);

}  // namespace mps
