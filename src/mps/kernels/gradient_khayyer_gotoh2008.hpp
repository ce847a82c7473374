#pragma once
// The CMPS gradient of Khayyer & Gotoh (2008), "Development of CMPS method
// for accurate water-surface tracking in breaking waves", Coastal Eng. J.
// 50(2) 179-207:
//   <grad p>_i = d/n0 sum_j [(p_i + p_j) - (phat_i + phat_j)] r_ij / |r_ij|^2 w_ij,
// phat the minimum-pressure shift of each particle (gradient_pairs.hpp,
// MinimumPressure). The bracket is symmetric in i and j and r_ij is not, so
// the pair force on i is minus the one on j: the pressure forces between
// fluid particles cancel and a free body keeps its linear momentum. The
// standard gradient's (p_j - phat_i) and the corrected one's matrix are not
// symmetric, and their pair forces do not cancel.
// The price: the bracket is (p_i - phat_i) + (p_j - phat_j), and for a
// linear field on a perfect lattice p - phat is the same at every particle,
// so the gradient of a linear field is zero. The forces see p - phat only,
// never the level of p; every one is repulsive (docs/validation.md, "The
// momentum-conserving gradient, khayyer_gotoh2008").
#include "mps/core/vec.hpp"

namespace mps::kernels {

/// The symmetric bracket (p_i + p_j) - (phat_i + phat_j). Written in this
/// order, it is the same number seen from i and from j (IEEE addition
/// commutes), so the pair forces cancel to the bit before the sums.
template <class T>
MPS_HD inline T khayyer_gotoh_pair_difference(T pi, T pj, T phat_i, T phat_j) {
  return (pi + pj) - (phat_i + phat_j);
}

}  // namespace mps::kernels
