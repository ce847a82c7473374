#pragma once
// Fluid that passes through a wall of particles. The collision model keeps
// pairs of particles apart, but a wall is a lattice: the middle of a gap
// between two wall particles is l0/2 from each (2D), the centre of a square
// of four l0/sqrt(2) (3D), so a particle aimed at a gap meets no partner
// closer than the collision distance (0.5 l0) and threads the wall. Inside
// it the dummies carry no pressure and the gradient pushes it on outwards
// (docs/validation.md, "Fluid through walls": the lead particle of the
// impact case's front, one particle in two of the dam breaks, two in the
// floor of the lab crown). The wall is a surface, not a set of points: a fluid particle
// that has reached the plane of the wall's first layer is put back in front
// of it, at the collision distance, and its velocity into the wall is
// reflected with the collision's restitution (a wall of infinite mass).
// Where the wall is: the solid side is the weighted mean direction of the
// wall and dummy particles within reach, m = sum w r_ij / |sum w r_ij| (the
// neighbour-distribution sum of kernels/free_surface.hpp over them); the
// wall's first layer is at s = min_j r_ij . m over the wall particles closer
// than l0. In front of a wall, and at a concave corner (whose nearest wall
// particles are l0 away, m diagonal), no wall particle is closer than l0
// with r_ij . m <= 0: s > 0, or none at all. A particle in the plane of the
// first layer has two (2D) or four (3D) of it 0.5-0.71 l0 away with
// r_ij . m = 0, and one behind it has them at r_ij . m < 0.
#include <cmath>

#include "mps/core/vec.hpp"

namespace mps::kernels {

/// Pair functor: whether any pair is visited (a wall particle closer than
/// l0: the test that spares the particles away from walls the rest).
template <int D>
struct AnyPair {
  bool any = false;
  MPS_HD void operator()(Index, const Vec<D>&, Real) { any = true; }
};

/// Pair functor over the wall particles closer than l0: the smallest
/// r_ij . m, the distance along m to the wall's nearest layer.
template <int D>
struct NearestWallLayer {
  Vec<D> m;
  Real s;  ///< start above any distance in reach
  MPS_HD void operator()(Index, const Vec<D>& rij, Real) {
    const Real d = dot(rij, m);
    if (d < s) s = d;
  }
};

/// The correction of a fluid particle at distance s along m from the wall's
/// first layer: none while s > 0 (or no wall particle is closer than l0);
/// else moved by dx to the distance gap in front of it, and its velocity's
/// part into the wall reflected with restitution e.
template <int D>
struct WallPushBack {
  bool applies = false;
  Vec<D> dx = Vec<D>::zero();
  Vec<D> u = Vec<D>::zero();
};

template <int D>
MPS_HD inline WallPushBack<D> wall_push_back(const Vec<D>& m, Real s, const Vec<D>& u, Real gap,
                                             Real restitution) {
  WallPushBack<D> r;
  r.u = u;
  if (!(s <= Real(0))) return r;
  r.applies = true;
  r.dx = m * (s - gap);
  const Real un = dot(u, m);  // > 0: into the wall
  if (un > Real(0)) r.u = u - m * ((Real(1) + restitution) * un);
  return r;
}

}  // namespace mps::kernels
