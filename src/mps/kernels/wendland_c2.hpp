#pragma once
// The Wendland C2 kernel (Wendland 1995, Adv. Comput. Math. 4:389), support
// h, without its normalisation: the smooth weight of fuerstenau2020's colour
// (kernels/curvature.hpp) and of the concentration that particle shifting
// flattens (kernels/particle_shifting.hpp). Unlike the MPS weight re/r - 1 it
// is finite at r = 0, and its lattice sum has a restoring gradient in 3D as
// well as 2D (docs/validation.md, "Particle shifting").
#include <cmath>

#include "mps/exec/config.hpp"

namespace mps::kernels {

/// Wendland C2 without its normalisation, W(q) = (1 - q)^4 (1 + 4 q), q = r/h,
/// for a pair the caller knows to be inside r < h. Templated on the number
/// type so that the kernels (Real) and the host's lanes (kernels::RealLanes)
/// form the same IEEE terms from this one definition.
template <class T>
MPS_HD inline T wendland_c2_inside(T r, Real h) {
  const T q = r / h;
  const T a = 1 - q;
  return a * a * a * a * (1 + Real(4) * q);
}

/// -W'(r) / r = 20 (1 - q)^3 / h^2 (finite at r -> 0), inside r < h.
template <class T>
MPS_HD inline T wendland_c2_minus_slope_over_r_inside(T r, Real h) {
  const T q = r / h;
  const T a = 1 - q;
  return Real(20) * a * a * a / (h * h);
}

/// W, zero from r = h on.
MPS_HD inline Real wendland_c2(Real r, Real h) {
  return r / h >= Real(1) ? Real(0) : wendland_c2_inside(r, h);
}

/// -W'(r) / r, zero from r = h on.
MPS_HD inline Real wendland_c2_minus_slope_over_r(Real r, Real h) {
  return r / h >= Real(1) ? Real(0) : wendland_c2_minus_slope_over_r_inside(r, h);
}

/// The colour of a particle in a full lattice of spacing 1, itself included
/// (host; h in units of l0).
inline double wendland_c2_lattice_sum(int dim, double h_over_l0) {
  const int m = static_cast<int>(std::ceil(h_over_l0)) + 1;
  const int kz = dim == 3 ? m : 0;
  double s = 0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -kz; k <= kz; ++k)
        s += static_cast<double>(
            wendland_c2(static_cast<Real>(std::sqrt(double(i * i + j * j + k * k))),
                        static_cast<Real>(h_over_l0)));
  return s;
}

}  // namespace mps::kernels
