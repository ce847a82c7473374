#include "mps/app/run_summary.hpp"

#include <fstream>

#include "mps/io/summary_json.hpp"

namespace mps::app {

std::string host_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

void write_run_summary(const Case& c, const std::array<std::size_t, 3>& kinds, const RunTotals& t,
                       exec::Backend backend, const std::string& path) {
  RunSummary s;
  s.case_name = c.name;
  s.status = t.status;
  s.fluid_particles = kinds[0];
  s.wall_particles = kinds[1];
  s.dummy_particles = kinds[2];
  s.steps = t.steps;
  s.start_time = t.start_time;
  s.end_time = t.end_time;
  s.wall_seconds = t.wall_s;
  s.threads = exec::host_threads();
  s.backend = exec::to_string(backend);
  s.device = backend == exec::Backend::cuda ? exec::cuda_device_description() : host_description();
  s.precision = sizeof(Real) == 8 ? "double" : "single";
  s.ppe_iterations = t.ppe_iterations;
  if (t.wall_s > 0) s.particle_steps_per_second = double(t.particle_steps) / t.wall_s;
  s.finalize();
  write_summary_json(s, path);
}

}  // namespace mps::app
