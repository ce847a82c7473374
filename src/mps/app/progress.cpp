#include "mps/app/progress.hpp"

#include <cmath>
#include <cstdio>

namespace mps::app {

Progress::Progress(double start_time, double end_time, double interval_s, long first_step)
    : start_time_(start_time),
      end_time_(end_time),
      interval_s_(interval_s),
      start_(Clock::now()),
      last_(start_),
      first_step_(first_step) {}

bool Progress::due() const {
  return std::chrono::duration<double>(Clock::now() - last_).count() >= interval_s_;
}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  const long t = std::lround(s);
  char buf[64];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm%02lds", t / 3600, (t / 60) % 60, t % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

std::string Progress::line(double time, long step, double dt, std::size_t particles) {
  const auto now = Clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // The first line has no previous line to compare with: use the whole run.
  const double steps_per_s = last_step_ >= 0
                                 ? (since_last > 0 ? double(step - last_step_) / since_last : 0.0)
                                 : (elapsed > 0 ? double(step - first_step_) / elapsed : 0.0);
  const double done = time - start_time_;
  const double left = end_time_ - time;
  const double eta = done > 0 ? elapsed * left / done : NAN;
  last_ = now;
  last_step_ = step;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "t = %.5f / %.5f s (%5.1f %%) | step %ld | dt %.3e s | %.1f steps/s | %zu "
                "particles | elapsed %s | ETA %s",
                time, end_time_, 100.0 * done / (end_time_ - start_time_), step, dt, steps_per_s,
                particles, format_duration(elapsed).c_str(), format_duration(eta).c_str());
  return buf;
}

}  // namespace mps::app
