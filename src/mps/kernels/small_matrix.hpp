#pragma once
// D x D matrices with a closed-form inverse (no pivoting loops: cheap on a GPU).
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

}  // namespace mps::kernels
