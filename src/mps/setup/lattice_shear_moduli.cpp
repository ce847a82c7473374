#include "mps/setup/lattice_shear_moduli.hpp"

#include <array>
#include <cmath>

#include "mps/kernels/surface_tension_kondo2007.hpp"

namespace mps {

namespace {

using V3 = std::array<double, 3>;
using M3 = std::array<V3, 3>;

V3 mul(const M3& a, const V3& v) {
  V3 r{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r[i] += a[i][k] * v[k];
  return r;
}

double dot(const V3& a, const V3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// R m R^T with R the rotation by 45 degrees about z.
M3 rotated(const M3& m) {
  const double c = std::sqrt(0.5);
  const M3 r{{{c, -c, 0}, {c, c, 0}, {0, 0, 1}}};
  M3 out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) out[i][j] += r[i][k] * m[k][l] * r[j][l];
  return out;
}

/// d^2/de^2 of the energy per particle, 1/2 sum_j E(|F(e) r_j|), at e = 0,
/// for a strain path with F'(0) = a and F''(0) = b:
///   d^2 E/de^2 = E'' (u.a r)^2 + E'/r (|a r|^2 - (u.a r)^2) + E' u.b r,
/// u = r/|r|.
double born_sum(int dim, const PairEnergy& e, const M3& a, const M3& b) {
  const int m = static_cast<int>(std::ceil(e.cutoff)) + 1;
  const int mz = dim == 3 ? m : 0;
  double sum = 0;
  for (int x = -m; x <= m; ++x)
    for (int y = -m; y <= m; ++y)
      for (int z = -mz; z <= mz; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        const V3 r{double(x), double(y), double(z)};
        const double len = std::sqrt(dot(r, r));
        if (len >= e.cutoff) continue;
        const V3 u{r[0] / len, r[1] / len, r[2] / len};
        const V3 ar = mul(a, r);
        const double along = dot(u, ar);
        sum += e.second(len) * along * along + e.first(len) / len * (dot(ar, ar) - along * along) +
               e.first(len) * dot(u, mul(b, r));
      }
  return 0.5 * sum;
}

}  // namespace

ShearModuli lattice_shear_moduli(int dim, const PairEnergy& e) {
  // F(e) = diag(1 + e, 1/(1 + e), 1): F' = diag(1, -1, 0), F'' = diag(0, 2, 0).
  const M3 a{{{1, 0, 0}, {0, -1, 0}, {0, 0, 0}}};
  const M3 b{{{0, 0, 0}, {0, 2, 0}, {0, 0, 0}}};
  return {born_sum(dim, e, a, b) / 4, born_sum(dim, e, rotated(a), rotated(b)) / 4};
}

ShearModuli kondo2007_lattice_shear_moduli(int dim, double re_over_l0) {
  // The force is -C p'(r) along e_ij towards j, attractive between l0 and
  // re: the pair energy is -C p(r), with C = 2 sigma / S for sigma = l0 = 1.
  const kernels::Kondo2007Potential<double> potential{1.0, re_over_l0};
  const double c = kernels::kondo2007_coefficient(dim, 1.0, 1.0, re_over_l0);
  PairEnergy e;
  e.cutoff = re_over_l0;
  e.first = [=](double r) {
    return -c * potential.slope(r);
  };
  e.second = [=](double r) {
    return -c * potential.curvature(r);
  };
  return lattice_shear_moduli(dim, e);
}

}  // namespace mps
