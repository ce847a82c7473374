#pragma once
// The one loop over a particle's neighbours (in the spirit of Cabana's
// neighbour parallel-for): every operator and the PPE assembly visit pairs
// through it, and the pair physics is a functor from src/mps/kernels. The
// shared list is built for the largest radius in use; each caller passes its
// own radius and a kind filter, and the functor sees only the pairs inside
// both. Later tuning (warp per particle, shared-memory tiles, SIMD) happens
// here and nowhere else.
#include <cstddef>

#include "mps/core/particle_set.hpp"
#include "mps/kernels/weight.hpp"
#include "mps/neighbor/neighbor_search.hpp"

namespace mps {

/// Kind filters: which neighbours j a pair functor sees.
struct AnyNeighbor {
  template <int D>
  MPS_HD bool operator()(const ParticleView<D>&, Index) const {
    return true;
  }
};

/// Fluid and wall particles: dummies carry no pressure and no PND of their own.
struct NonDummyNeighbor {
  template <int D>
  MPS_HD bool operator()(const ParticleView<D>& p, Index j) const {
    return !p.is_dummy(static_cast<std::size_t>(j));
  }
};

/// Calls f(j, r_ij, r2) for each neighbour j of i that passes keep(p, j) and
/// lies within 0 < r2 < radius2 (r_ij = r_j - r_i), in list order, so that
/// every sum a functor forms has a fixed order. The kind is tested before the
/// distance (one byte before a position); coincident particles (r2 = 0) are
/// never visited, since every pair model divides by r.
template <int D, class Filter, class F>
MPS_HD inline void for_each_neighbor(const ParticleView<D>& p, const NeighborList& nl,
                                     std::size_t i, Real radius2, Filter keep, F& f) {
  const Vec<D> xi = p.pos[i];
  const Offset end = nl.offsets[i + 1];
  for (Offset k = nl.offsets[i]; k < end; ++k) {
    const Index j = nl.index[k];
    if (!keep(p, j)) continue;
    const Vec<D> rij = p.pos[j] - xi;
    const Real r2 = norm2(rij);
    if (!kernels::within(r2, radius2)) continue;
    f(j, rij, r2);
  }
}

}  // namespace mps
