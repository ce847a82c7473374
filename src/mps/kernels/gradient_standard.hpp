#pragma once
// Standard MPS gradient with the minimum-pressure shift (eq. 5 of the paper;
// Koshizuka, Nobe & Oka 1998):
//   <grad p>_i = d/n0 sum_j (p_j - phat_i) r_ij / |r_ij|^2 w_ij,
// phat_i = min(p_i, min_j p_j). Subtracting the minimum keeps every pair
// force repulsive, which suppresses tensile instability.
#include "mps/core/vec.hpp"

namespace mps::kernels {

/// The scalar of the pair term, (p_j - phat_i) w / r^2 (T: Real, or the
/// host's kernels::RealLanes), as dp (w / r^2): the quotient is the
/// corrected gradient's moment scale as well (iribe_nakaza_moment_scale),
/// so one division serves both.
template <class T>
MPS_HD inline T gradient_pair_scale(T r2, T w, T dp) {
  return dp * (w / r2);
}

/// The pair term (p_j - phat_i) r_ij w / r^2 that both gradient models sum.
template <int D>
MPS_HD inline Vec<D> gradient_pair_term(const Vec<D>& rij, Real r2, Real w, Real dp) {
  return rij * gradient_pair_scale(r2, w, dp);
}

template <int D>
MPS_HD inline Vec<D> gradient_standard(const Vec<D>& pair_sum, Real n0) {
  return pair_sum * (Real(D) / n0);
}

}  // namespace mps::kernels
