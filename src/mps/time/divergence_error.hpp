#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mps {

/// The run cannot go on (NaN, escaping particles with out_of_domain = "error",
/// repeated PPE failure, collapsing dt). The app writes the last good state
/// and exits with code 3.
class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(const std::string& what, long step, double time, std::int64_t particle_id = -1)
      : std::runtime_error(what), step_(step), time_(time), particle_id_(particle_id) {}
  long step() const { return step_; }
  double time() const { return time_; }
  std::int64_t particle_id() const { return particle_id_; }

 private:
  long step_;
  double time_;
  std::int64_t particle_id_;
};

}  // namespace mps
