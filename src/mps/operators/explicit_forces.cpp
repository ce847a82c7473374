#include "mps/exec/parallel.hpp"
#include "mps/kernels/surface_tension_kondo2007.hpp"
#include "mps/kernels/weight.hpp"
#include "mps/operators/operators.hpp"

namespace mps::ops {

template <int D>
void explicit_acceleration(exec::Backend b, ParticleView<D> p, NeighborList nl,
                           const SolverParams& s, const SchemeConstants& c,
                           exec::View<Vec<D>> acc) {
  Vec<D> g;
  for (int d = 0; d < D; ++d) g[d] = s.gravity[static_cast<std::size_t>(d)];
  const Real nu_lap = s.kinematic_viscosity * c.laplacian_coefficient;
  const Real re_lap = c.re_laplacian;
  const Real re_st = c.re_surface_tension;
  const Real re_lap2 = re_lap * re_lap, re_st2 = re_st * re_st;
  const Real l0 = c.l0;
  const Real cff = c.st_coefficient / c.particle_mass;
  const Real cfw = c.st_wall_coefficient / c.particle_mass;
  const bool tension = c.st_coefficient != Real(0);
  exec::parallel_for(
      b, "explicit_forces", p.n, MPS_LAMBDA(std::size_t i) {
        if (!p.is_fluid(i)) {
          acc[i] = Vec<D>::zero();
          return;
        }
        const Vec<D> xi = p.pos[i];
        const Vec<D> ui = p.vel[i];
        Vec<D> visc = Vec<D>::zero();
        Vec<D> tens = Vec<D>::zero();
        for (Offset k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
          const Index j = nl.index[k];
          const Vec<D> rij = p.pos[j] - xi;
          const Real r2 = norm2(rij);
          const bool viscous = kernels::within(r2, re_lap2);
          const bool pair_force = tension && r2 < re_st2;
          if (!viscous && !pair_force) continue;  // no square root for pairs out of range
          const Real r = std::sqrt(r2);
          if (viscous) {
            const Real w = re_lap / r - Real(1);
            if (w > Real(0)) visc += (p.vel[j] - ui) * w;
          }
          if (pair_force) {
            const std::uint8_t kj = p.kind[j];
            const Real cij = kj == kind_code(Kind::fluid)  ? cff
                             : kj == kind_code(Kind::wall) ? cfw
                                                           : Real(0);
            tens += kernels::kondo2007_pair_force(rij, r, l0, re_st) * cij;
          }
        }
        acc[i] = g + visc * nu_lap + tens;
      });
}

template void explicit_acceleration<2>(exec::Backend, ParticleView<2>, NeighborList,
                                       const SolverParams&, const SchemeConstants&,
                                       exec::View<Vec<2>>);
template void explicit_acceleration<3>(exec::Backend, ParticleView<3>, NeighborList,
                                       const SolverParams&, const SchemeConstants&,
                                       exec::View<Vec<3>>);

}  // namespace mps::ops
