#pragma once
#include <cstddef>

#include "mps/exec/config.hpp"

namespace mps {

/// What one time step did; one row of stats.csv.
struct StepReport {
  long step = 0;
  double time = 0;  ///< simulated time at the end of the step
  Real dt = 0;
  std::size_t particles = 0;
  int ppe_iterations = 0;
  Real ppe_residual = 0;
  bool ppe_converged = true;
  Real kinetic_energy = 0;
  Real max_speed = 0;
  std::size_t surface_particles = 0;
  std::size_t gradient_fallbacks = 0;
  std::size_t collisions = 0;
  /// fluid particles put back in front of a wall (ops::keep_out_of_walls)
  std::size_t wall_penetrations = 0;
  std::size_t removed_particles = 0;  ///< left the domain during this step
  Real mean_pnd_error = 0;            ///< mean |n* - n0| / n0 over fluid particles off the surface
  /// Share of the fluid particles off the free surface whose PPE solution
  /// was negative and was set to 0: not Dirichlet particles, the clamp.
  Real clamped_share = 0;
  Real mean_pressure = 0;  ///< mean pressure (Pa) of the fluid particles off the free surface
};

}  // namespace mps
