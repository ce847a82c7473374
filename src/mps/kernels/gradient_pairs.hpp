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
#include "mps/kernels/pair_lanes.hpp"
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
#if !defined(__CUDA_ARCH__)
  /// In lanes (neighbor_loop.hpp, SumsInLanes): the same minimum in any order.
  struct Lanes {
    RealLanes min;
  };
  void start_lanes(Lanes& s) const {
    s.min = lanes_of(min);
  }
  template <int D>
  void add_block(Lanes& s, const PairLanes<D>& b) const {
    const RealLanes pj = b.gather(pressure);
    s.min = b.visit & (pj < s.min) ? pj : s.min;
  }
  void merge(const Lanes& s) {
    for (int t = 0; t < kPairBlock; ++t)
      if (s.min[t] < min) min = s.min[t];
  }
#endif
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

  MPS_HD void operator()(Index j, const Vec<D>& rij, Real r2, Real w) {
    if (w <= Real(0)) return;
    sum += rij * gradient_pair_scale(r2, w, pressure[static_cast<std::size_t>(j)] - p_hat);
    if (Corrected) add_outer(moment, rij, iribe_nakaza_moment_scale(r2, w));
  }

#if !defined(__CUDA_ARCH__)
  /// In lanes (neighbor_loop.hpp, SumsInLanes): the products of
  /// gradient_pair_term and add_outer, lane by lane; a lane not visited adds
  /// zeros (w = 0). The moment matrix is symmetric, so its upper triangle
  /// is summed and mirrored.
  struct Lanes {
    RealLanes sum[D];
    RealLanes moment[D][D];
  };
  void add_block(Lanes& s, const PairLanes<D>& b) const {
    const RealLanes term = gradient_pair_scale(b.r2, b.w, b.gather(pressure) - p_hat);
    for (int d = 0; d < D; ++d) s.sum[d] += b.d[d] * term;
    if constexpr (Corrected) {
      const RealLanes scale = iribe_nakaza_moment_scale(b.r2, b.w);
      for (int r = 0; r < D; ++r)
        for (int c = r; c < D; ++c) s.moment[r][c] += scale * b.d[r] * b.d[c];
    }
  }
  void merge(const Lanes& s) {
    for (int d = 0; d < D; ++d) sum[d] += lane_sum(s.sum[d]);
    if constexpr (Corrected)
      for (int r = 0; r < D; ++r)
        for (int c = r; c < D; ++c) {
          moment.a[r][c] += lane_sum(s.moment[r][c]);
          if (c != r) moment.a[c][r] = moment.a[r][c];
        }
  }
#endif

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

  MPS_HD void operator()(Index j, const Vec<D>& rij, Real r2, Real w) {
    if (w <= Real(0)) return;
    const std::size_t k = static_cast<std::size_t>(j);
    const Real dp = khayyer_gotoh_pair_difference(p_i, pressure[k], p_hat_i, p_hat[k]);
    sum += rij * gradient_pair_scale(r2, w, dp);
  }

#if !defined(__CUDA_ARCH__)
  /// In lanes (neighbor_loop.hpp, SumsInLanes), as GradientPairSum.
  struct Lanes {
    RealLanes sum[D];
  };
  void add_block(Lanes& s, const PairLanes<D>& b) const {
    const RealLanes dp = khayyer_gotoh_pair_difference(lanes_of(p_i), b.gather(pressure),
                                                       lanes_of(p_hat_i), b.gather(p_hat));
    const RealLanes term = gradient_pair_scale(b.r2, b.w, dp);
    for (int d = 0; d < D; ++d) s.sum[d] += b.d[d] * term;
  }
  void merge(const Lanes& s) {
    for (int d = 0; d < D; ++d) sum[d] += lane_sum(s.sum[d]);
  }
#endif

  /// d/n0 times the sum: the normalisation of the standard gradient.
  MPS_HD Vec<D> gradient(Real n0) const {
    return gradient_standard(sum, n0);
  }
};

}  // namespace mps::kernels
