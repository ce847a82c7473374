#include "mps/app/run_summary.hpp"

#include "mps/io/summary_json.hpp"

namespace mps::app {

void write_run_summary(const Case& c, const std::array<std::size_t, 3>& kinds, const RunTotals& t,
                       exec::Backend backend, const std::string& path, int ranks,
                       std::vector<std::pair<std::string, double>> distributed) {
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
  s.device = exec::device_description(backend);
  s.precision = sizeof(Real) == 8 ? "double" : "single";
  s.ppe_iterations = t.ppe_iterations;
  if (t.wall_s > 0) s.particle_steps_per_second = double(t.particle_steps) / t.wall_s;
  s.ranks = ranks;
  s.distributed = std::move(distributed);
  s.finalize();
  write_summary_json(s, path);
}

}  // namespace mps::app
