#include "mps/app/stats_observer.hpp"

#include <string>
#include <vector>

namespace mps::app {

namespace {

const std::vector<std::string> kExtraColumns{
    "ppe_converged", "surface_particles", "gradient_fallbacks",
    "collisions",    "removed_particles", "mean_pnd_error",
    "clamped_share", "mean_pressure",     "wall_penetrations"};

StatsWriter open_stats(const std::string& path, bool restart, std::int64_t last_step) {
  return restart ? StatsWriter::reopen(path, kExtraColumns, last_step)
                 : StatsWriter(path, kExtraColumns);
}

StepStats to_stats(const StepReport& r) {
  StepStats s;
  s.step = r.step;
  s.time = r.time;
  s.dt = r.dt;
  s.particles = r.particles;
  s.ppe_iterations = r.ppe_iterations;
  s.ppe_residual = r.ppe_residual;
  s.kinetic_energy = r.kinetic_energy;
  s.max_speed = r.max_speed;
  return s;
}

}  // namespace

template <int D>
StatsObserver<D>::StatsObserver(const std::string& directory, bool restart, std::int64_t last_step)
    : writer_(open_stats(directory + "/stats.csv", restart, last_step)) {}

template <int D>
void StatsObserver<D>::on_step(const StepReport& r, Solver<D>&) {
  const double extras[] = {
      r.ppe_converged ? 1.0 : 0.0, double(r.surface_particles), double(r.gradient_fallbacks),
      double(r.collisions),        double(r.removed_particles), double(r.mean_pnd_error),
      double(r.clamped_share),     double(r.mean_pressure),     double(r.wall_penetrations)};
  writer_.write(to_stats(r), extras);
}

template <int D>
void StatsObserver<D>::on_finish(RunEnd, Solver<D>&) {
  writer_.flush();
}

template class StatsObserver<2>;
template class StatsObserver<3>;

}  // namespace mps::app
