// Kernel source (mps_kernel_sources in CMakeLists.txt): see kernel_launches.hpp.
#include "kernel_launches.hpp"

#include "mps/exec/parallel.hpp"
#include "mps/neighbor/neighbor_loop.hpp"

namespace mps::test {

void evaluate_kernel_samples(exec::Backend b, exec::View<const Real> x, exec::View<Real> out) {
  const std::size_t n = x.size();
  exec::parallel_for(
      b, "t_kernel_samples", n, MPS_LAMBDA(std::size_t i) {
        Real v[kKernelValues];
        kernel_samples(x[i], v);
        for (int k = 0; k < kKernelValues; ++k) out[static_cast<std::size_t>(k) * n + i] = v[k];
      });
}

namespace {
struct PairRecorder {
  Index count = 0;
  std::int64_t sum_j = 0;
  Real sum_r2 = 0;
  template <int D>
  MPS_HD void operator()(Index j, const Vec<D>&, Real r2) {
    ++count;
    sum_j += j;
    sum_r2 += r2;
  }
};
}  // namespace

template <int D>
void visit_non_dummy_neighbors(exec::Backend b, ParticleView<D> p, NeighborList nl, Real radius,
                               exec::View<Index> count, exec::View<std::int64_t> sum_j,
                               exec::View<Real> sum_r2) {
  const Real radius2 = radius * radius;
  exec::parallel_for(
      b, "t_visit", p.n, MPS_LAMBDA(std::size_t i) {
        PairRecorder rec;
        for_each_neighbor(p, nl, i, radius2, NonDummyNeighbor{}, rec);
        count[i] = rec.count;
        sum_j[i] = rec.sum_j;
        sum_r2[i] = rec.sum_r2;
      });
}

template void visit_non_dummy_neighbors<2>(exec::Backend, ParticleView<2>, NeighborList, Real,
                                           exec::View<Index>, exec::View<std::int64_t>,
                                           exec::View<Real>);
template void visit_non_dummy_neighbors<3>(exec::Backend, ParticleView<3>, NeighborList, Real,
                                           exec::View<Index>, exec::View<std::int64_t>,
                                           exec::View<Real>);

}  // namespace mps::test
