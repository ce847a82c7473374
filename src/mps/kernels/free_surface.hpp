#pragma once
// Free-surface detection. A particle whose PND falls below beta n0 is on the
// surface (Koshizuka & Oka 1996). Optionally it must also have a one-sided
// neighbourhood: |(1/n0) sum_j w r_ij| > threshold * l0 (Khayyer, Gotoh &
// Shao 2009, Appl. Ocean Res. 31:111), which removes false surface particles
// inside the fluid.
#include "mps/core/vec.hpp"

namespace mps::kernels {

MPS_HD inline bool is_surface_by_pnd(Real n, Real n0, Real beta) {
  return n < beta * n0;
}

template <int D>
MPS_HD inline bool is_surface_by_distribution(const Vec<D>& weighted_offset_sum, Real n0, Real l0,
                                              Real threshold) {
  return norm(weighted_offset_sum) / n0 > threshold * l0;
}

}  // namespace mps::kernels
