#pragma once
// The MPS weight function of Koshizuka & Oka (1996): w(r) = re/r - 1 for 0 < r < re.
#include <cmath>

#include "mps/exec/config.hpp"

namespace mps::kernels {

/// w(r) for a pair the caller knows to be inside 0 < r <= re (the neighbour
/// loop tests r^2 before the square root; at r = re it gives 0 as well).
/// Templated on the number type so that the lattice sums (always in double),
/// the kernels (in Real) and the host's lanes (kernels::RealLanes) share
/// this one definition.
template <class T>
MPS_HD inline T weight_inside(T r, T re) {
  return re / r - 1;
}

/// w(r), zero outside 0 < r < re.
template <class T>
MPS_HD inline T weight(T r, T re) {
  return (r > T(0) && r < re) ? weight_inside(r, re) : T(0);
}

/// Pairs per block, the lanes of the host's neighbour loop (neighbor_loop.hpp,
/// pair_lanes.hpp): eight doubles are one AVX-512 register.
inline constexpr int kPairBlock = 8;

/// Whether a pair at squared distance r2 is inside the radius (re2 = re^2).
/// Tested before the square root: the shared neighbour list is built for
/// the largest radius, so most of its pairs lie outside the smaller ones.
MPS_HD inline bool within(Real r2, Real re2) {
  return r2 > Real(0) && r2 < re2;
}

}  // namespace mps::kernels
