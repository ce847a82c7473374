#pragma once
// The MPS weight function of Koshizuka & Oka (1996): w(r) = re/r - 1 for 0 < r < re.
#include "mps/exec/config.hpp"

namespace mps::kernels {

MPS_HD inline Real weight(Real r, Real re) {
  return (r > Real(0) && r < re) ? re / r - Real(1) : Real(0);
}

}  // namespace mps::kernels
