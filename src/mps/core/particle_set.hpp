#pragma once
// Particle storage: structure of arrays in one memory space, and the
// trivially copyable view that kernels capture by value.
#include <cstddef>
#include <cstdint>

#include "mps/core/particle_kind.hpp"
#include "mps/core/vec.hpp"
#include "mps/exec/buffer.hpp"

namespace mps {

template <int D>
struct ParticleView {
  exec::View<Vec<D>> pos;
  exec::View<Vec<D>> vel;
  exec::View<Real> pressure;
  exec::View<Real> pnd;      ///< particle number density at the latest positions
  exec::View<Real> pnd_k;    ///< n^k: PND at the start of the current step
  exec::View<Real> pnd_km1;  ///< n^{k-1}: PND at the start of the previous step
  /// Dn/Dt at the start of the current step (khayyer_gotoh2011's ECS);
  /// empty unless the set tracks it (ParticleSet::track_pnd_rate).
  exec::View<Real> pnd_rate_k;
  exec::View<std::uint8_t> kind;
  exec::View<std::uint8_t> surface;  ///< 1 where the particle is on the free surface
  exec::View<std::int64_t> id;       ///< global id, stable across reordering
  std::size_t n = 0;

  MPS_HD bool is_fluid(std::size_t i) const { return kind[i] == kind_code(Kind::fluid); }
  MPS_HD bool is_dummy(std::size_t i) const { return kind[i] == kind_code(Kind::dummy); }
};

template <int D>
class ParticleSet {
 public:
  explicit ParticleSet(exec::Backend b = exec::Backend::host, std::size_t n = 0);

  void resize(std::size_t n);
  std::size_t size() const { return n_; }
  exec::Backend backend() const { return backend_; }
  ParticleView<D> view();

  /// Makes this set an exact copy of other (any memory space).
  void copy_from(const ParticleSet& other);

  /// Reorders so that new particle i is old particle order[i]. Every
  /// per-particle field moves, the PND history included. Each field is
  /// gathered into a spare buffer of its own, which then swaps with it: the
  /// spares are grow-only, so a permutation of as many particles as before
  /// allocates nothing (the neighbour search permutes every step).
  void permute(exec::View<const Index> order);

  /// Keeps the particles whose keep[i] != 0, in order; returns how many left.
  std::size_t compact(exec::View<const std::uint8_t> keep);

  /// Whether pnd_rate_k is a per-particle field (sized, permuted and copied
  /// with the others) or stays empty: only khayyer_gotoh2011 reads it, and
  /// it is recomputed at the start of every step, so it is not checkpointed
  /// and the other schemes do not move it.
  void track_pnd_rate(bool on);
  bool tracks_pnd_rate() const { return track_pnd_rate_; }

  exec::Buffer<Vec<D>> pos, vel;
  exec::Buffer<Real> pressure, pnd, pnd_k, pnd_km1;
  exec::Buffer<Real> pnd_rate_k;
  exec::Buffer<std::uint8_t> kind, surface;
  exec::Buffer<std::int64_t> id;

 private:
  struct Spares {
    explicit Spares(exec::Backend b)
        : pos(b),
          vel(b),
          pressure(b),
          pnd(b),
          pnd_k(b),
          pnd_km1(b),
          pnd_rate_k(b),
          kind(b),
          surface(b),
          id(b) {}
    exec::Buffer<Vec<D>> pos, vel;
    exec::Buffer<Real> pressure, pnd, pnd_k, pnd_km1, pnd_rate_k;
    exec::Buffer<std::uint8_t> kind, surface;
    exec::Buffer<std::int64_t> id;
  };
  exec::Backend backend_;
  std::size_t n_ = 0;
  bool track_pnd_rate_ = false;
  Spares spare_;  ///< permute's targets; their contents mean nothing
};

}  // namespace mps
