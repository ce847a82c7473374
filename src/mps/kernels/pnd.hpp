#pragma once
// Particle number density (Koshizuka & Oka 1996): n_i = sum_j w(|r_ij|, re).
#include <cmath>

#include "mps/core/vec.hpp"
#include "mps/kernels/pair_lanes.hpp"
#include "mps/kernels/weight.hpp"

namespace mps::kernels {

/// Pair functor: adds w(r_ij) for each pair within re (the neighbour loop
/// takes w = weight_inside(|r_ij|, re), see neighbor_loop.hpp).
struct PndSum {
  Real re;
  Real n = 0;
  MPS_HD Real weight_radius() const { return re; }
  template <int D>
  MPS_HD void operator()(Index, const Vec<D>&, Real, Real w) {
    n += w;
  }
#if !defined(__CUDA_ARCH__)
  struct Lanes {  ///< the host's lane loop (neighbor_loop.hpp, SumsInLanes)
    RealLanes n;
  };
  template <int D>
  void add_block(Lanes& s, const PairLanes<D>& b) const {
    s.n += b.w;
  }
  void merge(const Lanes& s) {
    n += lane_sum(s.n);
  }
#endif
};

}  // namespace mps::kernels
