#pragma once
// One particle as a flat record, for the messages of the decomposition:
// every field of a ParticleSet, so that a particle that changes rank (or a
// ghost) arrives whole, PND history included.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mps/core/particle_set.hpp"

namespace mps::distributed {

template <int D>
struct ParticleRecord {
  Vec<D> pos, vel;
  Real pressure, pnd, pnd_k, pnd_km1;
  Real pnd_rate_k;  ///< 0 where the set does not track it
  std::int64_t id;
  std::uint8_t kind, surface;
};

/// Appends the records of particles idx[0..n) of the host set p to out.
template <int D>
void pack(const ParticleSet<D>& p, const std::uint32_t* idx, std::size_t n,
          std::vector<ParticleRecord<D>>& out) {
  const std::size_t base = out.size();
  out.resize(base + n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = idx[k];
    ParticleRecord<D>& r = out[base + k];
    r.pos = p.pos.data()[i];
    r.vel = p.vel.data()[i];
    r.pressure = p.pressure.data()[i];
    r.pnd = p.pnd.data()[i];
    r.pnd_k = p.pnd_k.data()[i];
    r.pnd_km1 = p.pnd_km1.data()[i];
    r.pnd_rate_k = p.tracks_pnd_rate() ? p.pnd_rate_k.data()[i] : Real(0);
    r.id = p.id.data()[i];
    r.kind = p.kind.data()[i];
    r.surface = p.surface.data()[i];
  }
}

/// Appends n records to the host set p.
template <int D>
void append(ParticleSet<D>& p, const ParticleRecord<D>* rec, std::size_t n) {
  const std::size_t base = p.size();
  p.resize(base + n);
  for (std::size_t k = 0; k < n; ++k) {
    const ParticleRecord<D>& r = rec[k];
    const std::size_t i = base + k;
    p.pos.data()[i] = r.pos;
    p.vel.data()[i] = r.vel;
    p.pressure.data()[i] = r.pressure;
    p.pnd.data()[i] = r.pnd;
    p.pnd_k.data()[i] = r.pnd_k;
    p.pnd_km1.data()[i] = r.pnd_km1;
    if (p.tracks_pnd_rate()) p.pnd_rate_k.data()[i] = r.pnd_rate_k;
    p.id.data()[i] = r.id;
    p.kind.data()[i] = r.kind;
    p.surface.data()[i] = r.surface;
  }
}

}  // namespace mps::distributed
