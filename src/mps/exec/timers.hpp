#pragma once
// Per-label wall-clock timers for every launch. On CUDA each labelled launch
// is synchronised so that the time belongs to its label.
#include <chrono>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "mps/exec/space.hpp"

namespace mps::exec {

struct TimerEntry {
  std::string label;
  double seconds = 0;
  std::size_t calls = 0;
  std::size_t items = 0;  // loop iterations summed over calls
};

class Timers {
 public:
  static Timers& global();
  void add(const char* label, double seconds, std::size_t items);
  std::vector<TimerEntry> entries() const;  // sorted by time, largest first
  double total_seconds() const;
  void reset();

 private:
  std::map<std::string, TimerEntry, std::less<>> entries_;
};

class ScopedTimer {
 public:
  ScopedTimer(Backend b, const char* label, std::size_t items)
      : backend_(b), label_(label), items_(items), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    // A destructor must not throw (it may run while an exception unwinds);
    // a failing launch has already reported itself through cuda_check.
    try {
      synchronize(backend_);
      const auto end = std::chrono::steady_clock::now();
      Timers::global().add(label_, std::chrono::duration<double>(end - start_).count(), items_);
    } catch (...) {
    }
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  Backend backend_;
  const char* label_;
  std::size_t items_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace mps::exec
