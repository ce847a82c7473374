#include "mps/exec/timers.hpp"

#include <algorithm>

namespace mps::exec {

Timers& Timers::global() {
  static Timers timers;
  return timers;
}

void Timers::add(const char* label, double seconds, std::size_t items) {
  auto it = entries_.find(std::string_view(label));
  if (it == entries_.end()) it = entries_.emplace(label, TimerEntry{label, 0, 0, 0}).first;
  it->second.seconds += seconds;
  it->second.calls += 1;
  it->second.items += items;
}

std::vector<TimerEntry> Timers::entries() const {
  std::vector<TimerEntry> out;
  out.reserve(entries_.size());
  for (const auto& [label, e] : entries_) out.push_back(e);
  std::sort(out.begin(), out.end(),
            [](const TimerEntry& a, const TimerEntry& b) { return a.seconds > b.seconds; });
  return out;
}

double Timers::total_seconds() const {
  double t = 0;
  for (const auto& [label, e] : entries_) t += e.seconds;
  return t;
}

void Timers::reset() {
  entries_.clear();
}

}  // namespace mps::exec
