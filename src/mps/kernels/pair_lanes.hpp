#pragma once
// Eight pairs at once on the host: the neighbour loop's lane path
// (neighbor_loop.hpp, SumsInLanes) hands a functor a block of kPairBlock list
// entries as vectors, and the functor adds them to sums kept one per lane.
// GCC's vector extensions, not intrinsics: g++ builds them for any target
// (eight doubles are one AVX-512 register, two AVX2 ones), and a vector built
// from eight scalar loads measured 3x faster than AVX-512 gathers
// (docs/performance.md, "The pair loops in lanes"). Host only: the device visits
// each pair alone.
#include <cstddef>
#include <utility>

#include "mps/core/vec.hpp"
#include "mps/kernels/weight.hpp"

#if !defined(__CUDA_ARCH__)

namespace mps::kernels {

template <class T>
struct LaneVector {
  typedef T type __attribute__((vector_size(kPairBlock * sizeof(T))));
};

/// kPairBlock Reals, one per lane.
using RealLanes = LaneVector<Real>::type;
/// The result of comparing RealLanes: all bits set in a lane where true.
using LaneMask = decltype(RealLanes{} < RealLanes{});

/// x in every lane. nvcc's front end takes a scalar operand in vector
/// arithmetic but not in a comparison or a lane select (m ? a : b), so
/// those get both operands as vectors.
inline RealLanes lanes_of(Real x) {
  return RealLanes{} + x;
}

/// RealLanes{g(0), ..., g(7)}. Built in one expression, a vector stays in
/// registers; written lane by lane (v[t] = ...), g++ stores the lanes and
/// reloads them as a vector, and the reload waits for the stores (about
/// three times slower in the PND pass).
template <class V, class G, std::size_t... t>
inline V make_lanes(G g, std::index_sequence<t...>) {
  return V{g(static_cast<int>(t))...};
}
template <class V = RealLanes, class G>
inline V make_lanes(G g) {
  return make_lanes<V>(g, std::make_index_sequence<kPairBlock>{});
}

/// A block of kPairBlock consecutive list entries of particle i. Lane t is
/// entry k0 + t: its index j, r_ij by coordinate, r2 and, for functors that
/// weigh, w. A lane the loop does not visit (past the list's end, refused by
/// the kind filter, outside 0 < r2 < radius2) has visit = 0, w = 0 and
/// r2 = 1, so that every term formed as a product with w is an exact zero:
/// adding it leaves a sum unchanged, and no lane divides by zero.
template <int D>
struct PairLanes {
  Index j[kPairBlock];
  RealLanes d[D];
  RealLanes r2;
  RealLanes w;
  LaneMask visit;

  /// v[j] of every lane: eight scalar loads into one vector.
  template <class View>
  RealLanes gather(const View& v) const {
    return make_lanes([&](int t) { return v[static_cast<std::size_t>(j[t])]; });
  }
  /// Component c of the Vec<D> v[j] of every lane.
  template <class View>
  RealLanes gather(const View& v, int c) const {
    return make_lanes([&](int t) { return v[static_cast<std::size_t>(j[t])][c]; });
  }
};

/// The sum of the lanes, always in the same order, so that results are
/// deterministic: the upper half onto the lower (one vector addition), then
/// the same again.
inline Real lane_sum(const RealLanes& s) {
  const Real a0 = s[0] + s[4], a1 = s[1] + s[5], a2 = s[2] + s[6], a3 = s[3] + s[7];
  return (a0 + a2) + (a1 + a3);
}

static_assert(kPairBlock == 8, "lane_sum adds eight lanes");

}  // namespace mps::kernels

#endif
