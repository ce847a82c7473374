#pragma once
// Collision model of the Koshizuka-lab code: approaching pairs closer than
// the collision distance exchange an inelastic impulse (restitution e).
// Written as a gather: particle i computes only its own velocity change, with
// equal masses (a wall partner is treated like a fluid one, as in the book code).
#include "mps/core/vec.hpp"
#include "mps/exec/buffer.hpp"

namespace mps::kernels {

/// Velocity change of i from a pair at rij = r_j - r_i, uij = u_j - u_i.
template <int D>
MPS_HD inline Vec<D> collision_velocity_change(const Vec<D>& rij, Real r2, const Vec<D>& ui,
                                               const Vec<D>& uj, Real restitution) {
  const Real approach = dot(ui - uj, rij);  // > 0 when i moves towards j
  if (approach <= Real(0)) return Vec<D>::zero();
  // Reduced mass m/2 for equal masses: J/m = (1+e)/2 * relative normal speed.
  return rij * (-(Real(1) + restitution) * Real(0.5) * approach / r2);
}

/// Pair functor over the pairs closer than the collision distance: the
/// velocity change of i, against its partners' velocities before collision.
template <int D>
struct CollisionSum {
  exec::View<const Vec<D>> vel;
  Vec<D> ui;
  Real restitution;
  Vec<D> change = Vec<D>::zero();
  MPS_HD void operator()(Index j, const Vec<D>& rij, Real r2) {
    change += collision_velocity_change(rij, r2, ui, vel[static_cast<std::size_t>(j)], restitution);
  }
};

}  // namespace mps::kernels
