#pragma once
// D x D matrices with a closed-form inverse, and a fixed-size Cholesky solve
// (no pivoting loops: cheap on a GPU).
#include <cmath>

#include "mps/core/vec.hpp"

namespace mps::kernels {

template <int D>
struct Mat {
  Real a[D][D];
  MPS_HD static Mat zero() {
    Mat m;
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) m.a[r][c] = Real(0);
    return m;
  }
};

/// m += s * (e outer e)
template <int D>
MPS_HD inline void add_outer(Mat<D>& m, const Vec<D>& e, Real s) {
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) m.a[r][c] += s * e[r] * e[c];
}

template <int D>
MPS_HD inline Vec<D> mul(const Mat<D>& m, const Vec<D>& v) {
  Vec<D> out = Vec<D>::zero();
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) out[r] += m.a[r][c] * v[c];
  return out;
}

MPS_HD inline Real determinant(const Mat<2>& m) {
  return m.a[0][0] * m.a[1][1] - m.a[0][1] * m.a[1][0];
}

MPS_HD inline Real determinant(const Mat<3>& m) {
  return m.a[0][0] * (m.a[1][1] * m.a[2][2] - m.a[1][2] * m.a[2][1]) -
         m.a[0][1] * (m.a[1][0] * m.a[2][2] - m.a[1][2] * m.a[2][0]) +
         m.a[0][2] * (m.a[1][0] * m.a[2][1] - m.a[1][1] * m.a[2][0]);
}

/// Inverse by the adjugate; the caller checks det beforehand.
MPS_HD inline Mat<2> inverse(const Mat<2>& m, Real det) {
  Mat<2> r;
  const Real s = Real(1) / det;
  r.a[0][0] = m.a[1][1] * s;
  r.a[0][1] = -m.a[0][1] * s;
  r.a[1][0] = -m.a[1][0] * s;
  r.a[1][1] = m.a[0][0] * s;
  return r;
}

MPS_HD inline Mat<3> inverse(const Mat<3>& m, Real det) {
  Mat<3> r;
  const Real s = Real(1) / det;
  r.a[0][0] = (m.a[1][1] * m.a[2][2] - m.a[1][2] * m.a[2][1]) * s;
  r.a[0][1] = (m.a[0][2] * m.a[2][1] - m.a[0][1] * m.a[2][2]) * s;
  r.a[0][2] = (m.a[0][1] * m.a[1][2] - m.a[0][2] * m.a[1][1]) * s;
  r.a[1][0] = (m.a[1][2] * m.a[2][0] - m.a[1][0] * m.a[2][2]) * s;
  r.a[1][1] = (m.a[0][0] * m.a[2][2] - m.a[0][2] * m.a[2][0]) * s;
  r.a[1][2] = (m.a[0][2] * m.a[1][0] - m.a[0][0] * m.a[1][2]) * s;
  r.a[2][0] = (m.a[1][0] * m.a[2][1] - m.a[1][1] * m.a[2][0]) * s;
  r.a[2][1] = (m.a[0][1] * m.a[2][0] - m.a[0][0] * m.a[2][1]) * s;
  r.a[2][2] = (m.a[0][0] * m.a[1][1] - m.a[0][1] * m.a[1][0]) * s;
  return r;
}

/// Solves a x = b for a symmetric positive definite N x N matrix (its upper
/// triangle is read) by Cholesky, in place: b becomes x and a its factor.
/// False where a pivot falls below tiny times its diagonal entry (the system
/// is singular or nearly so); a and b are then of no use. Fixed N, no
/// pivoting: the loops unroll on a GPU.
template <int N>
MPS_HD inline bool cholesky_solve(Real (&a)[N][N], Real (&b)[N], Real tiny) {
  for (int k = 0; k < N; ++k) {
    Real d = a[k][k];
    for (int m = 0; m < k; ++m) d -= a[m][k] * a[m][k];
    if (!(d > tiny * a[k][k])) return false;
    const Real l = std::sqrt(d);
    a[k][k] = l;
    for (int c = k + 1; c < N; ++c) {
      Real v = a[k][c];
      for (int m = 0; m < k; ++m) v -= a[m][k] * a[m][c];
      a[k][c] = v / l;
    }
  }
  for (int k = 0; k < N; ++k) {  // U^T y = b
    Real v = b[k];
    for (int m = 0; m < k; ++m) v -= a[m][k] * b[m];
    b[k] = v / a[k][k];
  }
  for (int k = N - 1; k >= 0; --k) {  // U x = y
    Real v = b[k];
    for (int m = k + 1; m < N; ++m) v -= a[k][m] * b[m];
    b[k] = v / a[k][k];
  }
  return true;
}

}  // namespace mps::kernels
