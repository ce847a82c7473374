#pragma once
// Corrected gradient of Iribe & Nakaza (2011), "An improvement of accuracy of
// the MPS method with a new gradient calculation model", JSCE B2 67(1) 36-48
// (eq. 6 of the paper; the same matrix as Khayyer & Gotoh's GC, JCP 230 (2011)):
//   <grad p>_i = [sum_j w e_ij (x) e_ij]^-1 sum_j w (p_j - phat_i)/|r_ij| e_ij.
// The normalisation cancels; we normalise the matrix by d/n0 so that it is
// the identity on a perfect lattice and its determinant is a meaningful,
// dimensionless conditioning test.
#include "mps/kernels/gradient_standard.hpp"
#include "mps/kernels/small_matrix.hpp"

namespace mps::kernels {

/// The scale of a pair's outer product r_ij (x) r_ij in the moment matrix
/// (T: Real, or the host's kernels::RealLanes).
template <class T>
MPS_HD inline T iribe_nakaza_moment_scale(T r2, T w) {
  return w / r2;
}

/// Adds w e (x) e (e = r_ij / |r_ij|) to the moment matrix.
template <int D>
MPS_HD inline void iribe_nakaza_add_moment(Mat<D>& m, const Vec<D>& rij, Real r2, Real w) {
  add_outer(m, rij, iribe_nakaza_moment_scale(r2, w));
}

/// Returns the corrected gradient, or the standard one (and sets fell_back)
/// where det((d/n0) M) <= det_min: near a free surface or in a splash the
/// neighbourhood is one-sided and the inverse is ill-conditioned.
template <int D>
MPS_HD inline Vec<D> gradient_iribe_nakaza2011(Mat<D> moment, const Vec<D>& pair_sum, Real n0,
                                               Real det_min, bool& fell_back) {
  const Real s = Real(D) / n0;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) moment.a[r][c] *= s;
  const Real det = determinant(moment);
  if (!(det > det_min)) {
    fell_back = true;
    return gradient_standard(pair_sum, n0);
  }
  fell_back = false;
  return mul(inverse(moment, det), pair_sum * s);
}

}  // namespace mps::kernels
