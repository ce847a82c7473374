#include "mps/kernels/wall_penetration.hpp"

#include <cmath>

#include "mps/exec/parallel.hpp"
#include "mps/kernels/free_surface.hpp"
#include "mps/neighbor/neighbor_loop.hpp"
#include "mps/operators/operators.hpp"

namespace mps::ops {

template <int D>
std::size_t keep_out_of_walls(exec::Backend b, ParticleView<D> p, NeighborList nl,
                              const SolverParams& s, const SchemeConstants& c) {
  if (s.wall_penetration == WallPenetration::none) return 0;
  const Real re = c.re_gradient, re2 = re * re;
  const Real layer2 = c.l0 * c.l0;
  const Real gap = s.collision_distance * c.l0;
  const Real e = s.collision_restitution;
  // One pass: it moves fluid particles and reads only wall and dummy ones,
  // which do not move.
  return exec::reduce_sum<std::size_t>(
      b, "keep_out_of_walls", p.n, MPS_LAMBDA(std::size_t i) {
        if (!p.is_fluid(i)) return std::size_t(0);
        kernels::AnyPair<D> near;
        for_each_neighbor(p, nl, i, layer2, WallNeighbor{}, near);
        if (!near.any) return std::size_t(0);
        kernels::WeightedOffsetSum<D> solid{re};
        for_each_neighbor(p, nl, i, re2, SolidNeighbor{}, solid);
        const Real len = norm(solid.sum);
        if (!(len > Real(0))) return std::size_t(0);
        kernels::NearestWallLayer<D> layer{solid.sum * (Real(1) / len), c.l0};
        for_each_neighbor(p, nl, i, layer2, WallNeighbor{}, layer);
        const kernels::WallPushBack<D> push =
            kernels::wall_push_back(layer.m, layer.s, p.vel[i], gap, e);
        if (!push.applies) return std::size_t(0);
        p.pos[i] += push.dx;
        p.vel[i] = push.u;
        return std::size_t(1);
      });
}

template std::size_t keep_out_of_walls<2>(exec::Backend, ParticleView<2>, NeighborList,
                                          const SolverParams&, const SchemeConstants&);
template std::size_t keep_out_of_walls<3>(exec::Backend, ParticleView<3>, NeighborList,
                                          const SolverParams&, const SchemeConstants&);

}  // namespace mps::ops
