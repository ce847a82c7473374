#pragma once
// The progress line of a run: simulated time, steps per second and ETA.
#include <chrono>
#include <string>

namespace mps::app {

class Progress {
 public:
  Progress(double start_time, double end_time, double interval_s, long first_step = 0);

  /// True when a new line is due (every interval_s of wall time).
  bool due() const;
  /// Formats the line and restarts the interval.
  std::string line(double time, long step, double dt, std::size_t particles);
  double elapsed_s() const;

 private:
  using Clock = std::chrono::steady_clock;
  double start_time_, end_time_, interval_s_;
  Clock::time_point start_, last_;
  long first_step_ = 0;
  long last_step_ = -1;
};

/// "1h02m03s"-style duration.
std::string format_duration(double seconds);

}  // namespace mps::app
