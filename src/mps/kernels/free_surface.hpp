#pragma once
// Free-surface detection. A particle whose PND falls below beta n0 is on the
// surface (Koshizuka & Oka 1996). Optionally it must also have a one-sided
// neighbourhood: |(1/n0) sum_j w r_ij| > threshold * l0 (Khayyer, Gotoh &
// Shao 2009, Appl. Ocean Res. 31:111), which removes false surface particles
// inside the fluid.
#include <cmath>

#include "mps/core/vec.hpp"
#include "mps/kernels/weight.hpp"

namespace mps::kernels {

MPS_HD inline bool is_surface_by_pnd(Real n, Real n0, Real beta) {
  return n < beta * n0;
}

template <int D>
MPS_HD inline bool is_surface_by_distribution(const Vec<D>& weighted_offset_sum, Real n0, Real l0,
                                              Real threshold) {
  return norm(weighted_offset_sum) / n0 > threshold * l0;
}

/// Pair functor: sum_j w(r_ij) r_ij over the pairs within re, the numerator
/// of the neighbour-distribution test.
template <int D>
struct WeightedOffsetSum {
  Real re;
  Vec<D> sum = Vec<D>::zero();
  MPS_HD void operator()(Index, const Vec<D>& rij, Real r2) {
    sum += rij * weight_inside(std::sqrt(r2), re);
  }
};

}  // namespace mps::kernels
