#pragma once
// The pair part of the explicit step: viscosity (the Laplacian of the
// velocity on re_laplacian) and, where it is on, the kondo2007 surface
// tension (on re_surface_tension), in one visit of each pair: they share
// |r_ij|, and its square root is taken only for pairs inside one of the radii.
#include <cmath>
#include <type_traits>

#include "mps/kernels/laplacian.hpp"
#include "mps/kernels/pair_lanes.hpp"
#include "mps/kernels/surface_tension_kondo2007.hpp"

namespace mps::kernels {

/// Without tension the neighbour loop's radius is the viscous one, and
/// every pair it visits is a viscous pair: no second test.
template <int D, bool WithTension>
struct ExplicitPairForces {
  LaplacianSum<Vec<D>> viscous;  ///< sum_j (u_j - u_i) w_ij
  Kondo2007ForceSum<D> tension;  ///< sum of the kondo2007 pair accelerations

  /// The radius the neighbour loop must cover.
  MPS_HD Real radius2() const {
    const Real re = WithTension && tension.re > viscous.pair.re ? tension.re : viscous.pair.re;
    return re * re;
  }

  /// Without tension the pairs are weighed on the viscous radius, and the
  /// neighbour loop takes the weights (neighbor_loop.hpp, WeighsPairs).
  MPS_HD Real weight_radius() const requires(!WithTension) { return viscous.pair.re; }
  MPS_HD void operator()(Index j, const Vec<D>&, Real, Real w) requires(!WithTension) {
    viscous.add_weighted(j, w);
  }

#if !defined(__CUDA_ARCH__)
  /// Without tension, the viscous sum in lanes on the host (neighbor_loop.hpp,
  /// SumsInLanes): (u_j - u_i) w by component, zero where w = 0.
  struct ViscousLanes {
    RealLanes sum[D];
  };
  using Lanes = std::conditional_t<WithTension, void, ViscousLanes>;
  void add_block(ViscousLanes& s, const PairLanes<D>& b) const requires(!WithTension) {
    for (int d = 0; d < D; ++d) s.sum[d] += (b.gather(viscous.phi, d) - viscous.phi_i[d]) * b.w;
  }
  void merge(const ViscousLanes& s) requires(!WithTension) {
    for (int d = 0; d < D; ++d) viscous.sum[d] += lane_sum(s.sum[d]);
  }
#endif

  MPS_HD void operator()(Index j, const Vec<D>& rij, Real r2) requires WithTension {
    const bool viscous_pair = within(r2, viscous.pair.radius2());
    const bool tension_pair = r2 < tension.re * tension.re;
    if (!viscous_pair && !tension_pair) return;
    const Real r = std::sqrt(r2);
    if (viscous_pair) viscous.add(j, r);
    if (tension_pair) tension.add(j, rij, r);
  }
};

}  // namespace mps::kernels
