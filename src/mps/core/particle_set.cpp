#include "mps/core/particle_set.hpp"

#include "mps/exec/algorithms.hpp"
#include "mps/exec/parallel.hpp"

namespace mps {

template <int D>
ParticleSet<D>::ParticleSet(exec::Backend b, std::size_t n)
    : pos(b),
      vel(b),
      pressure(b),
      pnd(b),
      pnd_k(b),
      pnd_km1(b),
      pnd_rate_k(b),
      kind(b),
      surface(b),
      id(b),
      backend_(b),
      spare_(b) {
  resize(n);
}

template <int D>
void ParticleSet<D>::resize(std::size_t n) {
  pos.resize_preserve(n);
  vel.resize_preserve(n);
  pressure.resize_preserve(n);
  pnd.resize_preserve(n);
  pnd_k.resize_preserve(n);
  pnd_km1.resize_preserve(n);
  if (track_pnd_rate_) pnd_rate_k.resize_preserve(n);
  kind.resize_preserve(n);
  surface.resize_preserve(n);
  id.resize_preserve(n);
  n_ = n;
}

template <int D>
void ParticleSet<D>::track_pnd_rate(bool on) {
  track_pnd_rate_ = on;
  if (on) {
    pnd_rate_k.resize_preserve(n_);
  } else {
    pnd_rate_k.resize(0);
  }
}

template <int D>
ParticleView<D> ParticleSet<D>::view() {
  return ParticleView<D>{pos.view(),
                         vel.view(),
                         pressure.view(),
                         pnd.view(),
                         pnd_k.view(),
                         pnd_km1.view(),
                         pnd_rate_k.view(),
                         kind.view(),
                         surface.view(),
                         id.view(),
                         n_};
}

template <int D>
void ParticleSet<D>::copy_from(const ParticleSet& o) {
  exec::deep_copy(pos, o.pos);
  exec::deep_copy(vel, o.vel);
  exec::deep_copy(pressure, o.pressure);
  exec::deep_copy(pnd, o.pnd);
  exec::deep_copy(pnd_k, o.pnd_k);
  exec::deep_copy(pnd_km1, o.pnd_km1);
  track_pnd_rate_ = o.track_pnd_rate_;
  exec::deep_copy(pnd_rate_k, o.pnd_rate_k);
  exec::deep_copy(kind, o.kind);
  exec::deep_copy(surface, o.surface);
  exec::deep_copy(id, o.id);
  n_ = o.n_;
}

namespace detail {

/// field <- field[order], through spare: the gather writes into spare and
/// the two swap, so spare then holds the old field's memory for the next
/// field of its type. A fresh buffer per field and step put a page fault
/// on every 4 KiB of the gather (97 ms of a 1 M particle step, 9 fields).
template <class T>
void gather_field(exec::Backend b, exec::Buffer<T>& field, exec::Buffer<T>& spare,
                  exec::View<const Index> order) {
  spare.resize(order.size());
  exec::View<T> dst = spare.view();
  exec::View<const T> src = field.cview();
  exec::parallel_for(
      b, "particles_permute", order.size(), MPS_LAMBDA(std::size_t i) { dst[i] = src[order[i]]; });
  field.swap(spare);
}

}  // namespace detail

template <int D>
void ParticleSet<D>::permute(exec::View<const Index> order) {
  detail::gather_field(backend_, pos, spare_.pos, order);
  detail::gather_field(backend_, vel, spare_.vel, order);
  detail::gather_field(backend_, pressure, spare_.pressure, order);
  detail::gather_field(backend_, pnd, spare_.pnd, order);
  detail::gather_field(backend_, pnd_k, spare_.pnd_k, order);
  detail::gather_field(backend_, pnd_km1, spare_.pnd_km1, order);
  if (track_pnd_rate_) detail::gather_field(backend_, pnd_rate_k, spare_.pnd_rate_k, order);
  detail::gather_field(backend_, kind, spare_.kind, order);
  detail::gather_field(backend_, surface, spare_.surface, order);
  detail::gather_field(backend_, id, spare_.id, order);
  n_ = order.size();
}

template <int D>
std::size_t ParticleSet<D>::compact(exec::View<const std::uint8_t> keep) {
  const std::size_t n = n_;
  exec::Buffer<Index> flag(backend_, n);
  exec::Buffer<Offset> offset(backend_, n + 1);
  exec::View<Index> f = flag.view();
  exec::parallel_for(
      backend_, "compact_flag", n, MPS_LAMBDA(std::size_t i) { f[i] = keep[i] != 0 ? 1 : 0; });
  const Offset kept =
      exec::exclusive_scan_counts(backend_, "compact_scan", flag.cview(), offset.view());
  exec::Buffer<Index> order(backend_, static_cast<std::size_t>(kept));
  exec::View<Index> o = order.view();
  exec::View<const Offset> off = offset.cview();
  exec::parallel_for(
      backend_, "compact_order", n, MPS_LAMBDA(std::size_t i) {
        if (keep[i] != 0) o[static_cast<std::size_t>(off[i])] = static_cast<Index>(i);
      });
  permute(order.cview());
  return n_;
}

template class ParticleSet<2>;
template class ParticleSet<3>;

}  // namespace mps
