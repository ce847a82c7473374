#include "mps/kernels/collision.hpp"
#include "mps/exec/parallel.hpp"
#include "mps/neighbor/neighbor_loop.hpp"
#include "mps/operators/operators.hpp"

namespace mps::ops {

template <int D>
std::size_t collide(exec::Backend b, ParticleView<D> p, NeighborList nl, const SolverParams& s,
                    const SchemeConstants& c, Real dt, exec::View<Vec<D>> du) {
  const Real dist2 = (s.collision_distance * c.l0) * (s.collision_distance * c.l0);
  const Real e = s.collision_restitution;
  // Two passes so that every particle sees its partners' pre-collision velocity.
  exec::parallel_for(
      b, "collision", p.n, MPS_LAMBDA(std::size_t i) {
        Vec<D> change = Vec<D>::zero();
        if (p.is_fluid(i)) {
          kernels::CollisionSum<D> sum{p.vel, p.vel[i], e};
          for_each_neighbor(p, nl, i, dist2, AnyNeighbor{}, sum);
          change = sum.change;
        }
        du[i] = change;
      });
  return exec::reduce_sum<std::size_t>(
      b, "collision_apply", p.n, MPS_LAMBDA(std::size_t i) {
        const Vec<D> d = du[i];
        if (norm2(d) == Real(0)) return std::size_t(0);
        p.vel[i] += d;
        p.pos[i] += d * dt;
        return std::size_t(1);
      });
}

template std::size_t collide<2>(exec::Backend, ParticleView<2>, NeighborList, const SolverParams&,
                                const SchemeConstants&, Real, exec::View<Vec<2>>);
template std::size_t collide<3>(exec::Backend, ParticleView<3>, NeighborList, const SolverParams&,
                                const SchemeConstants&, Real, exec::View<Vec<3>>);

}  // namespace mps::ops
