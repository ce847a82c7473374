#pragma once
// Small fixed-size vectors for D = 2 and 3, usable on host and device.
#include <cmath>

#include "mps/exec/config.hpp"

namespace mps {

template <int D>
struct Vec {
  static_assert(D == 2 || D == 3, "MPS is implemented for 2 and 3 dimensions");
  Real v[D];

  MPS_HD Real& operator[](int i) { return v[i]; }
  MPS_HD const Real& operator[](int i) const { return v[i]; }

  MPS_HD static Vec zero() {
    Vec r;
    for (int d = 0; d < D; ++d) r.v[d] = Real(0);
    return r;
  }
  MPS_HD static Vec filled(Real x) {
    Vec r;
    for (int d = 0; d < D; ++d) r.v[d] = x;
    return r;
  }
  MPS_HD Vec& operator+=(const Vec& o) {
    for (int d = 0; d < D; ++d) v[d] += o.v[d];
    return *this;
  }
  MPS_HD Vec& operator-=(const Vec& o) {
    for (int d = 0; d < D; ++d) v[d] -= o.v[d];
    return *this;
  }
  MPS_HD Vec& operator*=(Real s) {
    for (int d = 0; d < D; ++d) v[d] *= s;
    return *this;
  }
};

template <int D>
MPS_HD inline Vec<D> operator+(Vec<D> a, const Vec<D>& b) {
  return a += b;
}
template <int D>
MPS_HD inline Vec<D> operator-(Vec<D> a, const Vec<D>& b) {
  return a -= b;
}
template <int D>
MPS_HD inline Vec<D> operator*(Vec<D> a, Real s) {
  return a *= s;
}
template <int D>
MPS_HD inline Vec<D> operator*(Real s, Vec<D> a) {
  return a *= s;
}
template <int D>
MPS_HD inline Real dot(const Vec<D>& a, const Vec<D>& b) {
  Real s = 0;
  for (int d = 0; d < D; ++d) s += a.v[d] * b.v[d];
  return s;
}
template <int D>
MPS_HD inline Real norm2(const Vec<D>& a) {
  return dot(a, a);
}
template <int D>
MPS_HD inline Real norm(const Vec<D>& a) {
  return std::sqrt(dot(a, a));
}

}  // namespace mps
