#include <limits>
#include <type_traits>

#include "mps/exec/parallel.hpp"
#include "mps/kernels/gradient_pairs.hpp"
#include "mps/neighbor/neighbor_loop.hpp"
#include "mps/operators/operators.hpp"

namespace mps::ops {

namespace detail {

/// Kind filter of fuerstenau2020's gradient: no dummies, and no wall
/// particle on the free surface (a dry wall, at p = 0): next to a contact
/// line its 0 beside the fluid's sigma kappa would be a pull onto the dry
/// wall and, as the minimum, a push off the wetted one. Such a wall is not
/// at the free surface's pressure; it is outside the fluid.
struct WetNeighbor {
  template <int D>
  MPS_HD bool operator()(const ParticleView<D>& p, Index j) const {
    const std::size_t k = static_cast<std::size_t>(j);
    return !p.is_dummy(k) && (p.is_fluid(k) || p.surface[k] == 0);
  }
};

/// One template per model, chosen outside the loop. The minimum pressure is
/// a first visit of i's neighbours (from cache, the second one follows at
/// once) rather than a kernel of its own. With surface_own_pressure a free-
/// surface particle takes differences to its own pressure instead: its
/// value is a boundary condition (fuerstenau2020's sigma kappa), and the
/// minimum would turn an interior below it into an outward push, where the
/// flow is inward.
template <int D, bool Corrected, class Filter>
std::size_t gradient_loop(exec::Backend b, ParticleView<D> p, NeighborList nl,
                          const SchemeConstants& c, Real det_min, bool surface_own_pressure,
                          Filter filter, exec::View<Vec<D>> grad,
                          exec::View<std::uint8_t> fallback) {
  const Real re = c.re_gradient;
  const Real re2 = re * re;
  const Real n0 = c.n0_gradient;
  return exec::reduce_sum<std::size_t>(
      b, Corrected ? "gradient_iribe_nakaza2011" : "gradient_standard", p.n,
      MPS_LAMBDA(std::size_t i) {
        fallback[i] = 0;
        if (!p.is_fluid(i)) {
          grad[i] = Vec<D>::zero();
          return std::size_t(0);
        }
        kernels::MinimumPressure shift{p.pressure, p.pressure[i]};
        if (!(surface_own_pressure && p.surface[i] != 0))
          for_each_neighbor(p, nl, i, re2, filter, shift);
        kernels::GradientPairSum<D, Corrected> sum{re, p.pressure, shift.min};
        for_each_neighbor(p, nl, i, re2, filter, sum);
        bool fell_back = false;
        grad[i] = sum.gradient(n0, det_min, fell_back);
        fallback[i] = fell_back ? 1 : 0;
        return std::size_t(fell_back ? 1 : 0);
      });
}

/// phat_i of every particle (walls included: they are neighbours), by the
/// rule gradient_loop applies in its first visit, for khayyer_gotoh2008,
/// whose pair term reads the neighbour's phat_j as well as i's own.
template <int D, class Filter>
void minimum_pressure_loop(exec::Backend b, ParticleView<D> p, NeighborList nl,
                           const SchemeConstants& c, bool surface_own_pressure, Filter filter,
                           exec::View<Real> p_hat) {
  const Real re2 = c.re_gradient * c.re_gradient;
  exec::parallel_for(
      b, "minimum_pressure", p.n, MPS_LAMBDA(std::size_t i) {
        kernels::MinimumPressure shift{p.pressure, p.pressure[i]};
        if (!p.is_dummy(i) && !(surface_own_pressure && p.surface[i] != 0))
          for_each_neighbor(p, nl, i, re2, filter, shift);
        p_hat[i] = shift.min;
      });
}

/// khayyer_gotoh2008: the pair sum with the symmetric bracket. Every pair
/// the filter admits is seen from both ends with the same bracket, so the
/// fluid-fluid forces cancel; no fall-back. Shift: the p_hat view, or
/// kernels::UniformShift for khayyer_gotoh2008_global_min.
template <int D, class Filter, class Shift>
std::size_t khayyer_gotoh_loop(exec::Backend b, ParticleView<D> p, NeighborList nl,
                               const SchemeConstants& c, Filter filter, Shift p_hat,
                               exec::View<Vec<D>> grad, exec::View<std::uint8_t> fallback) {
  const Real re = c.re_gradient;
  const Real re2 = re * re;
  const Real n0 = c.n0_gradient;
  constexpr bool uniform = std::is_same_v<Shift, kernels::UniformShift>;
  exec::parallel_for(
      b, uniform ? "gradient_khayyer_gotoh2008_global_min" : "gradient_khayyer_gotoh2008", p.n,
      MPS_LAMBDA(std::size_t i) {
        fallback[i] = 0;
        if (!p.is_fluid(i)) {
          grad[i] = Vec<D>::zero();
          return;
        }
        kernels::KhayyerGotohPairSum<D, Shift> sum{re, p.pressure, p_hat, p.pressure[i], p_hat[i]};
        for_each_neighbor(p, nl, i, re2, filter, sum);
        grad[i] = sum.gradient(n0);
      });
  return 0;
}

}  // namespace detail

template <int D>
void minimum_pressure(exec::Backend b, ParticleView<D> p, NeighborList nl, const SolverParams& s,
                      const SchemeConstants& c, exec::View<Real> p_hat) {
  if (s.surface_tension_model == SurfaceTensionModel::fuerstenau2020)
    detail::minimum_pressure_loop<D>(b, p, nl, c, true, detail::WetNeighbor{}, p_hat);
  else
    detail::minimum_pressure_loop<D>(b, p, nl, c, false, NonDummyNeighbor{}, p_hat);
}

template <int D>
Real lowest_pressure(exec::Backend b, ParticleView<D> p, const SolverParams& s) {
  const bool wet_only = s.surface_tension_model == SurfaceTensionModel::fuerstenau2020;
  return exec::reduce_min<Real>(
      b, "lowest_pressure", p.n, MPS_LAMBDA(std::size_t i) {
        const bool admitted =
            wet_only ? detail::WetNeighbor{}(p, static_cast<Index>(i)) : !p.is_dummy(i);
        return admitted ? p.pressure[i] : std::numeric_limits<Real>::max();
      });
}

template <int D>
std::size_t pressure_gradient(exec::Backend b, ParticleView<D> p, NeighborList nl,
                              const SolverParams& s, const SchemeConstants& c,
                              exec::View<Vec<D>> grad, exec::View<std::uint8_t> fallback,
                              exec::View<const Real> p_hat, Real p_min) {
  const Real dm = s.gradient_det_min;
  if (s.gradient == Gradient::khayyer_gotoh2008_global_min) {
    const kernels::UniformShift shift{p_min};
    if (s.surface_tension_model == SurfaceTensionModel::fuerstenau2020)
      return detail::khayyer_gotoh_loop<D>(b, p, nl, c, detail::WetNeighbor{}, shift, grad,
                                           fallback);
    return detail::khayyer_gotoh_loop<D>(b, p, nl, c, NonDummyNeighbor{}, shift, grad, fallback);
  }
  if (s.gradient == Gradient::khayyer_gotoh2008) {
    if (s.surface_tension_model == SurfaceTensionModel::fuerstenau2020)
      return detail::khayyer_gotoh_loop<D>(b, p, nl, c, detail::WetNeighbor{}, p_hat, grad,
                                           fallback);
    return detail::khayyer_gotoh_loop<D>(b, p, nl, c, NonDummyNeighbor{}, p_hat, grad, fallback);
  }
  if (s.surface_tension_model == SurfaceTensionModel::fuerstenau2020) {
    const detail::WetNeighbor wet{};
    if (s.gradient == Gradient::iribe_nakaza2011)
      return detail::gradient_loop<D, true>(b, p, nl, c, dm, true, wet, grad, fallback);
    return detail::gradient_loop<D, false>(b, p, nl, c, dm, true, wet, grad, fallback);
  }
  const NonDummyNeighbor any{};
  if (s.gradient == Gradient::iribe_nakaza2011)
    return detail::gradient_loop<D, true>(b, p, nl, c, dm, false, any, grad, fallback);
  return detail::gradient_loop<D, false>(b, p, nl, c, dm, false, any, grad, fallback);
}

template void minimum_pressure<2>(exec::Backend, ParticleView<2>, NeighborList, const SolverParams&,
                                  const SchemeConstants&, exec::View<Real>);
template void minimum_pressure<3>(exec::Backend, ParticleView<3>, NeighborList, const SolverParams&,
                                  const SchemeConstants&, exec::View<Real>);
template Real lowest_pressure<2>(exec::Backend, ParticleView<2>, const SolverParams&);
template Real lowest_pressure<3>(exec::Backend, ParticleView<3>, const SolverParams&);
template std::size_t pressure_gradient<2>(exec::Backend, ParticleView<2>, NeighborList,
                                          const SolverParams&, const SchemeConstants&,
                                          exec::View<Vec<2>>, exec::View<std::uint8_t>,
                                          exec::View<const Real>, Real);
template std::size_t pressure_gradient<3>(exec::Backend, ParticleView<3>, NeighborList,
                                          const SolverParams&, const SchemeConstants&,
                                          exec::View<Vec<3>>, exec::View<std::uint8_t>,
                                          exec::View<const Real>, Real);

}  // namespace mps::ops
