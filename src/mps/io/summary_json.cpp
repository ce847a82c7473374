#include "mps/io/summary_json.hpp"

#include <nlohmann/json.hpp>

#include "mps/io/atomic_file.hpp"

namespace mps {

void RunSummary::finalize() {
  const double simulated = end_time - start_time;
  if (particle_steps_per_second == 0 && wall_seconds > 0)
    particle_steps_per_second =
        static_cast<double>(particles()) * static_cast<double>(steps) / wall_seconds;
  if (wall_seconds_per_simulated_second == 0 && simulated > 0)
    wall_seconds_per_simulated_second = wall_seconds / simulated;
  if (ppe_iterations_per_step == 0 && steps > 0)
    ppe_iterations_per_step = static_cast<double>(ppe_iterations) / static_cast<double>(steps);
  if (kernel_times.empty()) kernel_times = exec::Timers::global().entries();
}

void write_summary_json(const RunSummary& s, const std::string& path) {
  using nlohmann::json;
  double kernel_total = 0;
  for (const auto& k : s.kernel_times) kernel_total += k.seconds;
  json kernels = json::array();
  for (const auto& k : s.kernel_times)
    kernels.push_back({{"label", k.label},
                       {"seconds", k.seconds},
                       {"calls", k.calls},
                       {"items", k.items},
                       {"fraction", kernel_total > 0 ? k.seconds / kernel_total : 0.0}});
  json j = {
      {"case", s.case_name},
      {"status", s.status},
      {"particles",
       {{"fluid", s.fluid_particles},
        {"wall", s.wall_particles},
        {"dummy", s.dummy_particles},
        {"total", s.particles()}}},
      {"steps", s.steps},
      {"simulated_time",
       {{"start", s.start_time}, {"end", s.end_time}, {"duration", s.end_time - s.start_time}}},
      {"wall_seconds", s.wall_seconds},
      {"threads", s.threads},
      {"backend", s.backend},
      {"device", s.device},
      {"precision", s.precision},
      {"particle_steps_per_second", s.particle_steps_per_second},
      {"wall_seconds_per_simulated_second", s.wall_seconds_per_simulated_second},
      {"ppe",
       {{"iterations", s.ppe_iterations}, {"iterations_per_step", s.ppe_iterations_per_step}}},
      {"kernel_times", kernels},
      {"ranks", s.ranks},
  };
  if (!s.distributed.empty()) {
    json d = json::object();
    for (const auto& [key, value] : s.distributed) d[key] = value;
    j["distributed"] = d;
  }
  io::write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace mps
