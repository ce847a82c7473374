#pragma once
// The one loop over a particle's neighbours (in the spirit of Cabana's
// neighbour parallel-for): every operator and the PPE assembly visit pairs
// through it, and the pair physics is a functor from src/mps/kernels. The
// shared list is built for the largest radius in use; each caller passes its
// own radius and a kind filter, and the functor sees only the pairs inside
// both. Later tuning (warp per particle, shared-memory tiles) happens here
// and nowhere else; the host's SIMD is here (lanes of kPairBlock pairs).
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "mps/core/particle_set.hpp"
#include "mps/kernels/pair_lanes.hpp"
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

/// Fluid particles only (fuerstenau2020's curvature and its slip at walls).
struct FluidNeighbor {
  template <int D>
  MPS_HD bool operator()(const ParticleView<D>& p, Index j) const {
    return p.is_fluid(static_cast<std::size_t>(j));
  }
};

/// Wall and dummy particles: the solid (kernels/wall_penetration.hpp).
struct SolidNeighbor {
  template <int D>
  MPS_HD bool operator()(const ParticleView<D>& p, Index j) const {
    return !p.is_fluid(static_cast<std::size_t>(j));
  }
};

/// Wall particles only, without their dummies.
struct WallNeighbor {
  template <int D>
  MPS_HD bool operator()(const ParticleView<D>& p, Index j) const {
    return p.kind[static_cast<std::size_t>(j)] == kind_code(Kind::wall);
  }
};

/// A pair functor that weighs its pairs declares the radius of its weight,
/// f.weight_radius(), and takes f(j, r_ij, r2, w) with
/// w = kernels::weight_inside(sqrt(r2), weight_radius()): the loop computes
/// w, so that on the host the square roots and divisions of a block of
/// pairs run as SIMD instructions. The value is the one the functor would
/// compute itself (the same two IEEE operations).
template <class F>
concept WeighsPairs = requires(const F& f) {
  f.weight_radius();
};

using kernels::kPairBlock;

/// A functor may sum in lanes on the host (kernels/pair_lanes.hpp): it
/// declares F::Lanes, its sums with one value per lane (zero when
/// value-initialised), f.add_block(lanes, b), which adds every lane of a
/// kernels::PairLanes<D> without a branch (a lane not visited carries w = 0,
/// r2 = 1 and visit = 0), and f.merge(lanes), which adds the lanes to its
/// own sums with kernels::lane_sum; f.start_lanes(lanes), where declared,
/// sets lanes that do not start at zero (a minimum). Lane t sums the entries t, t + 8,
/// t + 16, ... of i's list in list order, so a sum differs from the per-pair
/// loop's only in the order of its additions: by at most 2 (N - 1) eps
/// sum_j |term_j| over N pairs (NeighborLoop.LaneLoopMatchesPerPairLoopToRoundOff
/// in tests/unit/test_kernels.cpp). A minimum is the same in any order.
/// Each functor keeps its per-pair operator() as well, for the device.
template <class F>
concept SumsInLanes = requires {
  typename F::Lanes;
}
&&!std::is_void_v<typename F::Lanes>;

/// Calls f(j, r_ij, r2) (or f(j, r_ij, r2, w), see WeighsPairs) for each
/// neighbour j of i that passes keep(p, j) and lies within 0 < r2 < radius2
/// (r_ij = r_j - r_i), in list order, so that every sum a functor forms has
/// a fixed order. Coincident particles (r2 = 0) are never visited, since
/// every pair model divides by r.
///
/// Each pair is one iteration, the kind tested before the distance (one
/// byte before a position), except for a functor that sums in lanes on the
/// host (SumsInLanes): there the list is walked in blocks of kPairBlock,
/// each block's positions loaded into vectors, its r2, visit mask and
/// weights formed for all eight lanes at once (those of the lanes not
/// visited are computed and dropped) and the block added without a branch.
template <int D, class Filter, class F>
MPS_HD inline void for_each_neighbor(const ParticleView<D>& p, const NeighborList& nl,
                                     std::size_t i, Real radius2, Filter keep, F& f_out) {
  // The functor's sums live in a local copy: through the reference, g++
  // kept them in memory when it did not inline this loop, and every pair
  // then waited for the store of the previous one (about 10 cycles a pair).
  F f = f_out;
  const Vec<D> xi = p.pos[i];
  const Offset begin = nl.offsets[i];
  const Offset end = nl.offsets[i + 1];
#if !defined(__CUDA_ARCH__)
  if constexpr (SumsInLanes<F>) {
    using kernels::LaneMask;
    using kernels::RealLanes;
    constexpr int B = kPairBlock;
    typename F::Lanes lanes{};
    if constexpr (requires { f.start_lanes(lanes); }) f.start_lanes(lanes);
    for (Offset k0 = begin; k0 < end; k0 += B) {
      const int m = end - k0 < B ? static_cast<int>(end - k0) : B;
      kernels::PairLanes<D> b;
      for (int t = 0; t < B; ++t) b.j[t] = nl.index[t < m ? k0 + t : k0];
      // Lanes past the end repeat the block's first entry: a defined
      // position, never visited.
      const LaneMask kept =
          kernels::make_lanes<LaneMask>([&](int t) { return t < m && keep(p, b.j[t]) ? -1 : 0; });
      // The operations of p.pos[j] - xi and norm2, lane by lane.
      RealLanes r2 = kernels::lanes_of(0);
      for (int d = 0; d < D; ++d) {
        b.d[d] = b.gather(p.pos, d) - xi[d];
        r2 += b.d[d] * b.d[d];
      }
      b.visit = kept & (r2 > kernels::lanes_of(0)) & (r2 < kernels::lanes_of(radius2));
      b.r2 = b.visit ? r2 : kernels::lanes_of(1);
      if constexpr (WeighsPairs<F>) {
        const RealLanes root = kernels::make_lanes([&](int t) { return std::sqrt(b.r2[t]); });
        b.w = b.visit ? kernels::weight_inside(root, kernels::lanes_of(f.weight_radius()))
                      : kernels::lanes_of(0);
      } else {
        b.w = kernels::lanes_of(0);
      }
      f.add_block(lanes, b);
    }
    f.merge(lanes);
    f_out = f;
    return;
  }
#endif
  for (Offset k = begin; k < end; ++k) {
    const Index j = nl.index[k];
    if (!keep(p, j)) continue;
    const Vec<D> rij = p.pos[j] - xi;
    const Real r2 = norm2(rij);
    if (!kernels::within(r2, radius2)) continue;
    if constexpr (WeighsPairs<F>)
      f(j, rij, r2, kernels::weight_inside(std::sqrt(r2), f.weight_radius()));
    else
      f(j, rij, r2);
  }
  f_out = f;
}

}  // namespace mps
