#pragma once
// The MPS weight function of Koshizuka & Oka (1996): w(r) = re/r - 1 for 0 < r < re.
#include <cmath>

#include "mps/exec/config.hpp"

namespace mps::kernels {

MPS_HD inline Real weight(Real r, Real re) {
  return (r > Real(0) && r < re) ? re / r - Real(1) : Real(0);
}

/// Whether a pair at squared distance r2 is inside the radius (re2 = re^2).
/// Tested before the square root: the shared neighbour list is built for
/// the largest radius, so most of its pairs lie outside the smaller ones.
MPS_HD inline bool within(Real r2, Real re2) {
  return r2 > Real(0) && r2 < re2;
}

/// w from the squared distance: the square root and the division only for
/// pairs within re.
MPS_HD inline Real weight_of_r2(Real r2, Real re) {
  return within(r2, re * re) ? re / std::sqrt(r2) - Real(1) : Real(0);
}

}  // namespace mps::kernels
