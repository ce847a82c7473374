#pragma once
// Where a run starts: a fresh state built from the geometry, or a
// checkpoint given with --restart.
#include "mps/app/run_command.hpp"
#include "mps/core/particle_set.hpp"
#include "mps/exec/buffer.hpp"
#include "mps/io/case.hpp"
#include "mps/io/checkpoint.hpp"

namespace mps::app {

template <int D>
struct StartState {
  ParticleSet<D> particles{exec::Backend::host};
  exec::Buffer<Vec<D>> search_positions{exec::Backend::host};
  io::CheckpointInfo checkpoint;  ///< meaningful with a restart only
};

/// Loads and checks --restart FILE against the case; throws CaseError.
template <int D>
void load_restart(const Case& c, const RunOptions& o, StartState<D>& s);

}  // namespace mps::app
