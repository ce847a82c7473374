#pragma once
// Device-side evaluations for the kernel tests, as free functions in
// kernel_launches.cpp (a kernel source: nvcc compiles it in the CUDA build).
#include <cstddef>

#include "mps/core/particle_set.hpp"
#include "mps/exec/buffer.hpp"
#include "mps/kernels/collision.hpp"
#include "mps/kernels/gradient_standard.hpp"
#include "mps/kernels/laplacian.hpp"
#include "mps/kernels/source_term.hpp"
#include "mps/kernels/surface_tension_kondo2007.hpp"
#include "mps/kernels/weight.hpp"
#include "mps/neighbor/neighbor_search.hpp"

namespace mps::test {

/// How many kernel values kernel_samples writes per sample.
constexpr int kKernelValues = 10;

/// The pure kernels at sample x in (0, 1]: out[0 .. kKernelValues). The same
/// inline function runs on the host (the reference) and in a launch.
MPS_HD inline void kernel_samples(Real x, Real* out) {
  const Real l0 = Real(0.01), re = Real(3.2) * l0;
  const Real r = x * Real(3.5) * l0;  // inside and beyond the support
  out[0] = kernels::weight(r, Real(2.1) * l0);
  const Real re21 = Real(2.1) * l0;  // as the neighbour loop and a pair functor take w:
  out[1] = kernels::within(r * r, re21 * re21) ? kernels::weight_inside(std::sqrt(r * r), re21)
                                               : Real(0);
  out[2] = kernels::laplacian_coefficient(2, Real(6.54) + x, Real(2.5e-4) * x);
  out[3] = r < re ? kernels::kondo2007_potential(r, l0, re) : Real(0);
  const Vec<2> rij{{r * Real(0.6), r * Real(0.8)}};
  out[4] = r < re ? kernels::kondo2007_pair_force(rij, r, l0, re)[1] : Real(0);
  const auto kk = kernels::kondo_koshizuka2011_source(Real(0.9), Real(0.05));
  out[5] =
      kernels::source_term(kk, Real(6.5) + x, Real(6.54) - x, Real(6.52), Real(6.54), Real(1e-4));
  const Vec<2> ui{{Real(1) - x, Real(0.2)}}, uj{{Real(-0.5), x}};
  const Vec<2> du = kernels::collision_velocity_change(rij, norm2(rij), ui, uj, Real(0.2));
  out[6] = du[0];
  out[7] = du[1];
  const Vec<3> s{{x, Real(1) - x, Real(0.5) * x}};
  const Vec<3> g = kernels::gradient_standard(
      kernels::gradient_pair_term(s, norm2(s), kernels::weight(norm(s), Real(2.1)), Real(3) * x),
      Real(6.54));
  out[8] = g[0];
  out[9] = g[2];
}

/// out[k * n + i] = kernel_samples(x[i])[k] for n = x.size(), on backend b.
void evaluate_kernel_samples(exec::Backend b, exec::View<const Real> x, exec::View<Real> out);

/// What for_each_neighbor shows a pair functor, per particle: the number of
/// pairs, the sum of their j, and the sum of their r2, with the
/// NonDummyNeighbor filter and radius.
template <int D>
void visit_non_dummy_neighbors(exec::Backend b, ParticleView<D> p, NeighborList nl, Real radius,
                               exec::View<Index> count, exec::View<std::int64_t> sum_j,
                               exec::View<Real> sum_r2);

}  // namespace mps::test
