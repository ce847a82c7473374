#pragma once
// The rate of change of the particle number density along the particle
// motion, the main term of Khayyer & Gotoh's higher-order source (HS;
// Coastal Eng. 56 (2009) 419):
//   Dn_i/Dt = sum_j dw/dr d|r_ij|/dt = -sum_j re/|r_ij|^3 (r_ij . u_ij),
// r_ij = r_j - r_i, u_ij = u_j - u_i, dw/dr = -re/r^2 for w = re/r - 1. It is
// the exact time derivative of the PND sum for the pairs inside re, so that
// a compression (u_ij . r_ij < 0) gives Dn/Dt > 0.
#include "mps/core/vec.hpp"
#include "mps/exec/buffer.hpp"
#include "mps/kernels/weight.hpp"

namespace mps::kernels {

/// Pair functor over the PND's pairs (every neighbour kind, radius re).
template <int D>
struct PndRateSum {
  Real re;
  exec::View<const Vec<D>> vel;
  Vec<D> ui;
  Real rate = 0;
  MPS_HD Real weight_radius() const { return re; }
  /// w = weight_inside(|r_ij|, re) = re/r - 1, so re/r^3 = (w + 1)/r^2 and
  /// no square root is needed.
  MPS_HD void operator()(Index j, const Vec<D>& rij, Real r2, Real w) {
    rate -= dot(vel[static_cast<std::size_t>(j)] - ui, rij) * ((w + Real(1)) / r2);
  }
};

}  // namespace mps::kernels
