#pragma once
// DomainExchange on MPI: an ORB decomposition, particle migration, ghost
// layers and their refresh. Host memory only (the particles must live on
// the host backend).
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "mps/distributed/orb_decomposition.hpp"
#include "mps/distributed/particle_record.hpp"
#include "mps/time/domain_exchange.hpp"

namespace mps::distributed {

/// Bytes and messages this rank sent, summed since the last reset.
struct CommVolume {
  std::uint64_t migrate_bytes = 0, ghost_bytes = 0, refresh_bytes = 0;
  std::uint64_t messages = 0;
  std::uint64_t rebalances = 0;
};

template <int D>
class MpiExchange final : public DomainExchange<D> {
 public:
  /// max_imbalance: rebalance when the largest rank holds more than
  /// (1 + max_imbalance) times the mean number of owned particles.
  MpiExchange(MPI_Comm comm, double max_imbalance);
  ~MpiExchange() override;
  MpiExchange(const MpiExchange&) = delete;
  MpiExchange& operator=(const MpiExchange&) = delete;

  /// Collective: decomposes `all`, the complete set on rank 0 (what the
  /// other ranks pass is not read), and puts this rank's share into mine
  /// (host), in the order of all.
  void distribute(const ParticleSet<D>& all, ParticleSet<D>& mine);

  int rank() const override { return rank_; }
  int ranks() const override { return size_; }
  void migrate(ParticleSet<D>& p) override;
  void add_ghosts(ParticleSet<D>& p, Real width) override;
  std::size_t owned() const override { return owned_; }
  std::int64_t first_global_index() const override { return first_; }
  void refresh(exec::Buffer<Vec<D>>& f) override {
    refresh_bytes(f.data(), sizeof(Vec<D>), f.size());
  }
  void refresh(exec::Buffer<Real>& f) override { refresh_bytes(f.data(), sizeof(Real), f.size()); }
  void refresh(exec::Buffer<std::uint8_t>& f) override { refresh_bytes(f.data(), 1, f.size()); }
  void refresh(exec::Buffer<std::int64_t>& f) override {
    refresh_bytes(f.data(), sizeof(std::int64_t), f.size());
  }
  void sum(double* v, int n) override;
  void max(double* v, int n) override;
  void gather(const ParticleSet<D>& p, std::size_t n, ParticleSet<D>& out) override;
  ExchangeSummary summary() override;

  std::size_t ghosts() const { return ghost_count_; }
  /// Ranks this one exchanges ghosts with.
  std::size_t peers() const { return peers_.size(); }
  const CommVolume& volume() const { return volume_; }
  void reset_volume() { volume_ = CommVolume{}; }
  const OrbDecomposition<D>& decomposition() const { return orb_; }

 private:
  /// Sends records[send_offsets[r] .. +send_counts[r]) to each rank r and
  /// returns what arrived, in rank order (recv_counts: how many from each).
  std::vector<ParticleRecord<D>> exchange(const std::vector<ParticleRecord<D>>& records,
                                          const std::vector<int>& send_counts, std::uint64_t& bytes,
                                          std::vector<int>& recv_counts);
  void refresh_bytes(void* data, std::size_t elem, std::size_t size);
  /// Sends every particle of p outside this rank's region to its owner and
  /// appends the ones received (in rank order).
  void send_to_owners(ParticleSet<D>& p);
  void update_offsets();

  MPI_Comm comm_;
  MPI_Datatype record_type_;  ///< one ParticleRecord
  int rank_ = 0, size_ = 1;
  double max_imbalance_;
  OrbDecomposition<D> orb_;
  std::size_t owned_ = 0, ghost_count_ = 0;
  std::int64_t first_ = 0;

  /// Ghost map of the last add_ghosts(): for each peer, the owned
  /// particles it receives, and where its own particles landed here.
  struct Peer {
    int rank;
    std::vector<std::uint32_t> send;             ///< owned indices, in order
    std::size_t recv_first = 0, recv_count = 0;  ///< slots after the owned ones
  };
  std::vector<Peer> peers_;
  std::vector<unsigned char> send_buffer_;
  CommVolume volume_;
};

}  // namespace mps::distributed
