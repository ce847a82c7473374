#include "mps/kernels/curvature.hpp"
#include "mps/exec/parallel.hpp"
#include "mps/neighbor/neighbor_loop.hpp"
#include "mps/operators/operators.hpp"

namespace mps::ops {

template <int D>
void surface_colour(exec::Backend b, ParticleView<D> p, NeighborList nl, const SchemeConstants& c,
                    exec::View<Real> colour, exec::View<Vec<D>> normal, exec::View<Real> depth) {
  const Real h = c.re_surface_tension;
  const Real h2 = h * h;
  const Real c0 = c.colour_c0;
  exec::parallel_for(
      b, "curvature_colour", p.n, MPS_LAMBDA(std::size_t i) {
        normal[i] = Vec<D>::zero();
        depth[i] = colour[i] = 0;
        if (!p.is_fluid(i)) return;
        kernels::ColourSum<D> sum{h, p.kind};
        for_each_neighbor(p, nl, i, h2, AnyNeighbor{}, sum);
        colour[i] = kernels::sampled_colour(sum.colour);
        const kernels::BandNormal<D> band = kernels::band_normal(sum, c0);
        normal[i] = band.normal;
        depth[i] = band.depth;
        // A particle the PND test put on the surface whose colour is flat
        // and above the half level is inside the fluid (a gap in a disordered
        // lattice): an unknown of the PPE, not a boundary value of 0 in the
        // middle of sigma kappa. A flat colour below it is a particle or a
        // few of them on their own (spray): they stay on the surface, or
        // they would be a block of unknowns with no boundary value.
        if (p.surface[i] != 0 && norm2(band.normal) == Real(0) &&
            kernels::inside_half_level(sum, c0))
          p.surface[i] = 0;
      });
}

template <int D>
void surface_normals(exec::Backend b, ParticleView<D> p, NeighborList nl, const SchemeConstants& c,
                     exec::View<const Real> colour, exec::View<Vec<D>> normal) {
  const Real h = c.re_surface_tension;
  const Real h2 = h * h;
  const Real cos_theta = c.contact_cos, sin_theta = c.contact_sin;
  exec::parallel_for(
      b, "curvature_normal", p.n, MPS_LAMBDA(std::size_t i) {
        if (!p.is_fluid(i) || norm2(normal[i]) == Real(0)) return;
        kernels::ColourFitSum<D> fit{h, colour, p.kind, colour[i]};
        for_each_neighbor(p, nl, i, h2, AnyNeighbor{}, fit);
        normal[i] = kernels::fitted_normal(fit, normal[i], cos_theta, sin_theta, c.l0);
      });
}

template <int D>
void surface_curvature(exec::Backend b, ParticleView<D> p, NeighborList nl,
                       const SchemeConstants& c, exec::View<const Vec<D>> normal,
                       exec::View<const Real> depth, exec::View<Real> kappa) {
  const Real h = c.re_surface_tension;
  const Real h2 = h * h;
  exec::parallel_for(
      b, "curvature", p.n, MPS_LAMBDA(std::size_t i) {
        Real k = 0;
        if (p.is_fluid(i) && p.surface[i] != 0 && norm2(normal[i]) > Real(0)) {
          kernels::NormalFitSum<D> sum(h, normal, normal[i]);
          for_each_neighbor(p, nl, i, h2, FluidNeighbor{}, sum);
          k = kernels::surface_curvature(sum, depth[i]);
        }
        kappa[i] = k;
      });
}

template <int D>
void smooth_on_surface(exec::Backend b, ParticleView<D> p, NeighborList nl,
                       const SchemeConstants& c, exec::View<const Real> value,
                       exec::View<Real> out) {
  const Real h = c.re_surface_tension;
  const Real h2 = h * h;
  const exec::View<const std::uint8_t> surface = p.surface;
  exec::parallel_for(
      b, "curvature_smoothing", p.n, MPS_LAMBDA(std::size_t i) {
        if (!p.is_fluid(i) || surface[i] == 0) {
          out[i] = 0;
          return;
        }
        kernels::SurfaceAverageSum sum{h, value, surface};
        for_each_neighbor(p, nl, i, h2, FluidNeighbor{}, sum);
        out[i] = (value[i] + sum.sum) / (Real(1) + sum.weight);
      });
}

template <int D>
void young_laplace_pressure(exec::Backend b, ParticleView<D> p, NeighborList nl,
                            const SchemeConstants& c, Real sigma, exec::View<const Real> kappa,
                            exec::View<Real> out) {
  const Real h = c.re_surface_tension;
  const Real h2 = h * h;
  const exec::View<const std::uint8_t> surface = p.surface;
  exec::parallel_for(
      b, "young_laplace", p.n, MPS_LAMBDA(std::size_t i) {
        Real value = 0;
        if (surface[i] != 0 && p.is_fluid(i)) {
          value = sigma * kappa[i];
        } else if (surface[i] != 0 && !p.is_dummy(i)) {
          // A wall at the contact line bounds the liquid, whose pressure
          // there is sigma kappa. With 0 instead, 211 particles of the 3D
          // sessile drop at 120 degrees had left its base by 1.6 s, against
          // 60 with this (both with the curvature fitted in d coordinates;
          // docs/validation.md, contact angle).
          kernels::SurfaceAverageSum sum{h, kappa, surface};
          for_each_neighbor(p, nl, i, h2, FluidNeighbor{}, sum);
          if (sum.weight > Real(0)) value = sigma * sum.sum / sum.weight;
        }
        out[i] = value;
      });
}

#define MPS_CURVATURE_INSTANTIATE(D)                                                            \
  template void surface_colour<D>(exec::Backend, ParticleView<D>, NeighborList,                 \
                                  const SchemeConstants&, exec::View<Real>, exec::View<Vec<D>>, \
                                  exec::View<Real>);                                            \
  template void surface_normals<D>(exec::Backend, ParticleView<D>, NeighborList,                \
                                   const SchemeConstants&, exec::View<const Real>,              \
                                   exec::View<Vec<D>>);                                         \
  template void surface_curvature<D>(exec::Backend, ParticleView<D>, NeighborList,              \
                                     const SchemeConstants&, exec::View<const Vec<D>>,          \
                                     exec::View<const Real>, exec::View<Real>);                 \
  template void smooth_on_surface<D>(exec::Backend, ParticleView<D>, NeighborList,              \
                                     const SchemeConstants&, exec::View<const Real>,            \
                                     exec::View<Real>);                                         \
  template void young_laplace_pressure<D>(exec::Backend, ParticleView<D>, NeighborList,         \
                                          const SchemeConstants&, Real, exec::View<const Real>, \
                                          exec::View<Real>);
MPS_CURVATURE_INSTANTIATE(2)
MPS_CURVATURE_INSTANTIATE(3)
#undef MPS_CURVATURE_INSTANTIATE

}  // namespace mps::ops
