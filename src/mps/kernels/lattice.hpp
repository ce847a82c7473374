#pragma once
// Reference values from a perfect square (2D) or cubic (3D) lattice around
// one particle, as in the Koshizuka-lab code (MPS-Basic refvalues.cpp).
#include <cmath>

#include "mps/exec/config.hpp"
#include "mps/kernels/weight.hpp"

namespace mps::kernels {

struct LatticeConstants {
  double n0 = 0;      ///< reference particle number density (dimensionless)
  double lambda = 0;  ///< Laplacian coefficient, in units of l0^2
  int neighbours = 0;
};

/// n0 = sum_j w(r_ij), lambda = sum_j r_ij^2 w / sum_j w, for re in units of l0.
inline LatticeConstants lattice_constants(int dim, double re_over_l0) {
  const int m = static_cast<int>(std::ceil(re_over_l0)) + 1;
  double sw = 0, sr2w = 0;
  int count = 0;
  const int kz = dim == 3 ? m : 0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -kz; k <= kz; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const double r = std::sqrt(double(i * i + j * j + k * k));
        const double w = weight(r, re_over_l0);
        if (w > 0) {
          sw += w;
          sr2w += r * r * w;
          ++count;
        }
      }
  return {sw, sw > 0 ? sr2w / sw : 0.0, count};
}

}  // namespace mps::kernels
