#pragma once
// MPS Laplacian model (Koshizuka & Oka 1996):
//   <lap phi>_i = 2d / (lambda n0) * sum_j (phi_j - phi_i) w_ij
#include "mps/exec/config.hpp"

namespace mps::kernels {

/// The factor 2d / (lambda n0); lambda in absolute units (m^2).
MPS_HD inline Real laplacian_coefficient(int dim, Real n0, Real lambda) {
  return Real(2 * dim) / (lambda * n0);
}

}  // namespace mps::kernels
