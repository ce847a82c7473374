#include "mps/time/mirror_exchange.hpp"

#include <cmath>

namespace mps {

template <int D>
MirrorExchange<D>::MirrorExchange(SymmetryPlanes planes, Real l0)
    : planes_(planes), on_plane_(Real(1e-3) * l0), source_dev_(exec::Backend::host) {}

template <int D>
std::size_t MirrorExchange<D>::keep_upper_side(ParticleSet<D>& p) const {
  exec::Buffer<std::uint8_t> keep(exec::Backend::host, p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool upper = true;
    for (int k = 0; k < planes_.count; ++k)
      upper = upper && p.pos.data()[i][planes_.axis[k]] >= planes_.at[k] - on_plane_;
    keep.data()[i] = upper ? 1 : 0;
  }
  const std::size_t before = p.size();
  return before - p.compact(keep.cview());  // compact returns how many stay
}

template <int D>
Vec<D> MirrorExchange<D>::reflect(Vec<D> x, std::uint8_t mask, bool position) const {
  for (int k = 0; k < planes_.count; ++k) {
    if (!(mask & (1u << k))) continue;
    const int a = planes_.axis[k];
    x[a] = position ? Real(2) * planes_.at[k] - x[a] : -x[a];
  }
  return x;
}

template <int D>
void MirrorExchange<D>::migrate(ParticleSet<D>& p) {
  Vec<D>* pos = p.pos.data();
  Vec<D>* vel = p.vel.data();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind.data()[i] != kind_code(Kind::fluid)) continue;
    for (int k = 0; k < planes_.count; ++k) {
      const int a = planes_.axis[k];
      const Real d = pos[i][a] - planes_.at[k];
      if (std::fabs(d) <= on_plane_) {
        pos[i][a] = planes_.at[k];
        vel[i][a] = 0;
      } else if (d < 0) {
        // Crossed: in the full run its image comes in from the other side.
        pos[i][a] = planes_.at[k] - d;
        vel[i][a] = -vel[i][a];
      }
    }
  }
  owned_ = p.size();
}

template <int D>
void MirrorExchange<D>::add_ghosts(ParticleSet<D>& p, Real width) {
  owned_ = p.size();
  particles_ = &p;
  source_.clear();
  mask_.clear();
  for (std::size_t i = 0; i < owned_; ++i) {
    unsigned near = 0;
    for (int k = 0; k < planes_.count; ++k) {
      const Real d = p.pos.data()[i][planes_.axis[k]] - planes_.at[k];
      if (d > on_plane_ && d < width) near |= 1u << k;
    }
    // Every non-empty subset of the planes it is near: one image per subset
    // (near two planes: two mirror images and the image in the corner).
    for (unsigned m = near; m != 0; m = (m - 1) & near) {
      source_.push_back(static_cast<Index>(i));
      mask_.push_back(static_cast<std::uint8_t>(m));
    }
  }
  const std::size_t g = source_.size();
  p.resize(owned_ + g);
  for (std::size_t k = 0; k < g; ++k) {
    const std::size_t i = std::size_t(source_[k]), j = owned_ + k;
    p.pos.data()[j] = reflect(p.pos.data()[i], mask_[k], true);
    p.vel.data()[j] = reflect(p.vel.data()[i], mask_[k], false);
    p.pressure.data()[j] = p.pressure.data()[i];
    p.pnd.data()[j] = p.pnd.data()[i];
    p.pnd_k.data()[j] = p.pnd_k.data()[i];
    p.pnd_km1.data()[j] = p.pnd_km1.data()[i];
    if (p.tracks_pnd_rate()) p.pnd_rate_k.data()[j] = p.pnd_rate_k.data()[i];
    p.kind.data()[j] = p.kind.data()[i];
    p.surface.data()[j] = p.surface.data()[i];
    p.id.data()[j] = p.id.data()[i];
  }
  exec::assign_from_host(source_dev_, source_);
}

template <int D>
void MirrorExchange<D>::refresh(exec::Buffer<Vec<D>>& f) {
  const bool position = particles_ && &f == &particles_->pos;
  Vec<D>* x = f.data();
  for (std::size_t k = 0; k < source_.size(); ++k)
    x[owned_ + k] = reflect(x[std::size_t(source_[k])], mask_[k], position);
}

template <int D>
template <class T>
void MirrorExchange<D>::copy_from_sources(exec::Buffer<T>& f) {
  T* x = f.data();
  for (std::size_t k = 0; k < source_.size(); ++k) x[owned_ + k] = x[std::size_t(source_[k])];
}

template <int D>
void MirrorExchange<D>::refresh(exec::Buffer<Real>& f) {
  copy_from_sources(f);
}
template <int D>
void MirrorExchange<D>::refresh(exec::Buffer<std::uint8_t>& f) {
  copy_from_sources(f);
}
template <int D>
void MirrorExchange<D>::refresh(exec::Buffer<std::int64_t>& f) {
  copy_from_sources(f);
}

template <int D>
ExchangeSummary MirrorExchange<D>::summary() {
  ExchangeSummary s;
  s.ranks = 1;
  s.owned = {double(owned_), double(owned_), double(owned_)};
  const double g = double(source_.size());
  s.ghosts = {g, g, g};
  return s;
}

template <int D>
void MirrorExchange<D>::gather(const ParticleSet<D>& p, std::size_t n, ParticleSet<D>& out) {
  out.copy_from(p);
  out.resize(n);  // the owned particles: the images are not written
}

template class MirrorExchange<2>;
template class MirrorExchange<3>;

}  // namespace mps
