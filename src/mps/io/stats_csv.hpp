#pragma once
// stats.csv: one row per step, for plots and for regression checks. The
// first eight columns are fixed (docs/output-format.md); the run adds its
// own named columns after them.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace mps {

struct StepStats {
  std::int64_t step = 0;
  double time = 0;  ///< simulated time at the end of the step (s)
  double dt = 0;
  std::size_t particles = 0;
  int ppe_iterations = 0;
  double ppe_residual = 0;    ///< relative residual of the last solve
  double kinetic_energy = 0;  ///< sum of m |u|^2 / 2 over fluid particles (J, or J/m in 2D)
  double max_speed = 0;       ///< m/s
};

class StatsWriter {
 public:
  static const std::vector<std::string>& standard_columns();

  /// Creates (truncates) path and writes the header.
  StatsWriter(const std::string& path, std::vector<std::string> extra_columns);

  /// For a restart from step last_step: keeps the rows with step <= last_step
  /// of an existing file (whose header must match, or be these columns'
  /// prefix: a file of an earlier version, its new fields left empty) and
  /// appends after them.
  /// A missing file is created as by the constructor.
  static StatsWriter reopen(const std::string& path, std::vector<std::string> extra_columns,
                            std::int64_t last_step);

  StatsWriter(StatsWriter&&) = default;
  StatsWriter& operator=(StatsWriter&&) = default;
  ~StatsWriter();

  /// One row; extras holds one value per extra column, in their order.
  void write(const StepStats& s, std::span<const double> extras = {});
  void flush();

  const std::vector<std::string>& extra_columns() const { return extra_; }
  std::string header() const;

 private:
  StatsWriter(std::string path, std::vector<std::string> extra_columns, bool append);

  std::string path_;
  std::vector<std::string> extra_;
  std::ofstream out_;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace mps
