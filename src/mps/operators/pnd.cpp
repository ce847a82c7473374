#include "mps/exec/parallel.hpp"
#include "mps/kernels/weight.hpp"
#include "mps/operators/operators.hpp"

namespace mps::ops {

template <int D>
void compute_pnd(exec::Backend b, ParticleView<D> p, NeighborList nl, Real re,
                 exec::View<Real> out) {
  exec::parallel_for(
      b, "pnd", p.n, MPS_LAMBDA(std::size_t i) {
        const Vec<D> xi = p.pos[i];
        Real n = 0;
        for (Offset k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
          n += kernels::weight_of_r2(norm2(p.pos[nl.index[k]] - xi), re);
        out[i] = n;
      });
}

template void compute_pnd<2>(exec::Backend, ParticleView<2>, NeighborList, Real, exec::View<Real>);
template void compute_pnd<3>(exec::Backend, ParticleView<3>, NeighborList, Real, exec::View<Real>);

}  // namespace mps::ops
