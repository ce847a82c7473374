#pragma once
// Particle number density (Koshizuka & Oka 1996): n_i = sum_j w(|r_ij|, re).
#include <cmath>

#include "mps/core/vec.hpp"
#include "mps/kernels/weight.hpp"

namespace mps::kernels {

/// Pair functor: adds w(r_ij) for each pair within re.
struct PndSum {
  Real re;
  Real n = 0;
  template <int D>
  MPS_HD void operator()(Index, const Vec<D>&, Real r2) {
    n += weight_inside(std::sqrt(r2), re);
  }
};

}  // namespace mps::kernels
