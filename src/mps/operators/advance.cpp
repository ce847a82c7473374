// The two position/velocity updates of the fractional step.
#include "mps/exec/parallel.hpp"
#include "mps/operators/operators.hpp"

namespace mps::ops {

template <int D>
void predict(exec::Backend b, ParticleView<D> p, exec::View<const Vec<D>> acc, Real dt) {
  exec::parallel_for(
      b, "predict", p.n, MPS_LAMBDA(std::size_t i) {
        if (!p.is_fluid(i)) return;
        const Vec<D> u = p.vel[i] + acc[i] * dt;
        p.vel[i] = u;
        p.pos[i] += u * dt;
      });
}

template <int D>
void correct(exec::Backend b, ParticleView<D> p, exec::View<const Vec<D>> grad, Real density,
             Real dt) {
  const Real inv_rho = Real(1) / density;
  exec::parallel_for(
      b, "correct", p.n, MPS_LAMBDA(std::size_t i) {
        if (!p.is_fluid(i)) return;
        const Vec<D> a = grad[i] * (-inv_rho);
        p.vel[i] += a * dt;
        p.pos[i] += a * (dt * dt);
      });
}

template void predict<2>(exec::Backend, ParticleView<2>, exec::View<const Vec<2>>, Real);
template void predict<3>(exec::Backend, ParticleView<3>, exec::View<const Vec<3>>, Real);
template void correct<2>(exec::Backend, ParticleView<2>, exec::View<const Vec<2>>, Real, Real);
template void correct<3>(exec::Backend, ParticleView<3>, exec::View<const Vec<3>>, Real, Real);

}  // namespace mps::ops
