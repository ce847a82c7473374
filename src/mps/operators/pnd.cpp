#include "mps/kernels/pnd.hpp"
#include "mps/exec/parallel.hpp"
#include "mps/kernels/pnd_rate.hpp"
#include "mps/neighbor/neighbor_loop.hpp"
#include "mps/operators/operators.hpp"

namespace mps::ops {

template <int D>
void compute_pnd(exec::Backend b, ParticleView<D> p, NeighborList nl, Real re,
                 exec::View<Real> out) {
  const Real re2 = re * re;
  exec::parallel_for(
      b, "pnd", p.n, MPS_LAMBDA(std::size_t i) {
        kernels::PndSum sum{re};
        for_each_neighbor(p, nl, i, re2, AnyNeighbor{}, sum);
        out[i] = sum.n;
      });
}

template void compute_pnd<2>(exec::Backend, ParticleView<2>, NeighborList, Real, exec::View<Real>);
template void compute_pnd<3>(exec::Backend, ParticleView<3>, NeighborList, Real, exec::View<Real>);

template <int D>
void compute_pnd_rate(exec::Backend b, ParticleView<D> p, NeighborList nl, Real re,
                      exec::View<Real> out) {
  const Real re2 = re * re;
  exec::parallel_for(
      b, "pnd_rate", p.n, MPS_LAMBDA(std::size_t i) {
        kernels::PndRateSum<D> sum{re, p.vel, p.vel[i]};
        for_each_neighbor(p, nl, i, re2, AnyNeighbor{}, sum);
        out[i] = sum.rate;
      });
}

template void compute_pnd_rate<2>(exec::Backend, ParticleView<2>, NeighborList, Real,
                                  exec::View<Real>);
template void compute_pnd_rate<3>(exec::Backend, ParticleView<3>, NeighborList, Real,
                                  exec::View<Real>);

}  // namespace mps::ops
