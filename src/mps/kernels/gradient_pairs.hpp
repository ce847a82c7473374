#pragma once
// The pair sums of the gradient models, standard (gradient_standard.hpp),
// iribe_nakaza2011 (gradient_iribe_nakaza2011.hpp) and khayyer_gotoh2008
// (gradient_khayyer_gotoh2008.hpp), over the non-dummy neighbours within
// re_gradient.
#include <cmath>

#include "mps/exec/buffer.hpp"
#include "mps/kernels/gradient_iribe_nakaza2011.hpp"
#include "mps/kernels/gradient_khayyer_gotoh2008.hpp"
#include "mps/kernels/gradient_standard.hpp"
#include "mps/kernels/weight.hpp"

namespace mps::kernels {

/// Pair functor: the minimum-pressure shift p_hat_i = min(p_i, p_j) of
/// Koshizuka, Nobe & Oka (1998), which keeps every pairwise pressure force
/// repulsive. Start it at p_i.
struct MinimumPressure {
  exec::View<const Real> pressure;
  Real min;
  template <int D>
  MPS_HD void operator()(Index j, const Vec<D>&, Real) {
    const Real pj = pressure[static_cast<std::size_t>(j)];
    if (pj < min) min = pj;
  }
};

/// Pair functor: sum_j (p_j - p_hat_i) r_ij w / r^2 and, for the corrected
/// model, the moment matrix sum_j w e_ij (x) e_ij.
template <int D, bool Corrected>
struct GradientPairSum {
  Real re;
  exec::View<const Real> pressure;
  Real p_hat;
  Vec<D> sum = Vec<D>::zero();
  Mat<D> moment = Mat<D>::zero();
  MPS_HD Real weight_radius() const { return re; }
  static constexpr bool kBlockWeights = true;  ///< blocked host loop (neighbor_loop.hpp)

  /// The pairs' two quotients, of gradient_pair_term and of
  /// iribe_nakaza_add_moment, prepared by the neighbour loop for a block of
  /// pairs at once (neighbor_loop.hpp, PreparesPairs): the gather of p_j
  /// first, then the divisions in a loop that vectorises.
  struct Prepared {
    Real term[kPairBlock], moment[kPairBlock];
  };
  template <int L>
  MPS_HD void prepare(const Index* j, const Real* r2, const Real* w, Prepared& q) const {
    Real dp[L];
    for (int t = 0; t < L; ++t) dp[t] = pressure[static_cast<std::size_t>(j[t])] - p_hat;
    for (int t = 0; t < L; ++t) {
      q.term[t] = gradient_pair_scale(r2[t], w[t], dp[t]);
      q.moment[t] = iribe_nakaza_moment_scale(r2[t], w[t]);
    }
  }

  /// w = weight_inside(|r_ij|, re) and lane t of q = prepare(...), from the
  /// loop: the same operations as gradient_pair_term and
  /// iribe_nakaza_add_moment.
  MPS_HD void operator()(Index, const Vec<D>& rij, Real, Real w, const Prepared& q, int t) {
    if (w <= Real(0)) return;
    sum += rij * q.term[t];
    if (Corrected) add_outer(moment, rij, q.moment[t]);
  }

  /// The gradient of the model; fell_back as in gradient_iribe_nakaza2011.
  MPS_HD Vec<D> gradient(Real n0, Real det_min, bool& fell_back) const {
    fell_back = false;
    if (!Corrected) return gradient_standard(sum, n0);
    return gradient_iribe_nakaza2011(moment, sum, n0, det_min, fell_back);
  }
};

/// The shift of khayyer_gotoh2008_global_min: one value P for every
/// particle, the step's lowest pressure, read like the p_hat view.
struct UniformShift {
  Real value;
  MPS_HD Real operator[](std::size_t) const { return value; }
};

/// Pair functor of khayyer_gotoh2008: sum_j [(p_i + p_j) - (phat_i +
/// phat_j)] r_ij w / r^2, with phat of every particle from a pass of
/// MinimumPressure before (the neighbour's own shift, not i's, enters).
/// With Shift = UniformShift it is khayyer_gotoh2008_global_min, the
/// bracket (p_i + p_j) - (P + P): still symmetric, so the pair forces
/// cancel, and on a perfect lattice the 2 (p_i - P) sum_j r_ij w / r^2 part
/// vanishes, so a linear field's gradient is exact, where khayyer_gotoh2008's
/// p - phat, the same at every particle, hides it.
template <int D, class Shift = exec::View<const Real>>
struct KhayyerGotohPairSum {
  Real re;
  exec::View<const Real> pressure;
  Shift p_hat;
  Real p_i, p_hat_i;
  Vec<D> sum = Vec<D>::zero();
  MPS_HD Real weight_radius() const { return re; }
  static constexpr bool kBlockWeights = true;  ///< blocked host loop (neighbor_loop.hpp)

  /// The gathers of p_j and phat_j, then the quotients (as GradientPairSum).
  struct Prepared {
    Real term[kPairBlock];
  };
  template <int L>
  MPS_HD void prepare(const Index* j, const Real* r2, const Real* w, Prepared& q) const {
    Real dp[L];
    for (int t = 0; t < L; ++t) {
      const std::size_t k = static_cast<std::size_t>(j[t]);
      dp[t] = khayyer_gotoh_pair_difference(p_i, pressure[k], p_hat_i, p_hat[k]);
    }
    for (int t = 0; t < L; ++t) q.term[t] = gradient_pair_scale(r2[t], w[t], dp[t]);
  }

  MPS_HD void operator()(Index, const Vec<D>& rij, Real, Real w, const Prepared& q, int t) {
    if (w <= Real(0)) return;
    sum += rij * q.term[t];
  }

  /// d/n0 times the sum: the normalisation of the standard gradient.
  MPS_HD Vec<D> gradient(Real n0) const { return gradient_standard(sum, n0); }
};

}  // namespace mps::kernels
