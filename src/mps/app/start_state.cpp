#include "mps/app/start_state.hpp"

#include <fmt/format.h>

#include <string>

#include "mps/io/case_error.hpp"

namespace mps::app {

template <int D>
void load_restart(const Case& c, const RunOptions& o, StartState<D>& s) {
  try {
    s.checkpoint = io::read_checkpoint<D>(o.restart, s.particles, s.search_positions);
  } catch (const io::CheckpointError& e) {
    throw CaseError("--restart " + std::string(e.what()));
  }
  const io::CheckpointInfo& k = s.checkpoint;
  if (k.particle_spacing != static_cast<double>(c.solver.particle_spacing))
    throw CaseError(
        fmt::format("--restart {}: written with simulation.particle_spacing = {}, but {} has {}",
                    o.restart, k.particle_spacing, o.case_file, c.solver.particle_spacing));
  if (!(k.time < c.end_time))
    throw CaseError(fmt::format(
        "--restart {}: the checkpoint is at t = {} s, not before simulation.end_time = {} s",
        o.restart, k.time, c.end_time));
}

template void load_restart<2>(const Case&, const RunOptions&, StartState<2>&);
template void load_restart<3>(const Case&, const RunOptions&, StartState<3>&);

}  // namespace mps::app
