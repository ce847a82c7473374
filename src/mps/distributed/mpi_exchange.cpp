#include "mps/distributed/mpi_exchange.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "mps/exec/timers.hpp"

namespace mps::distributed {

template <int D>
MpiExchange<D>::MpiExchange(MPI_Comm comm, double max_imbalance)
    : comm_(comm), max_imbalance_(max_imbalance) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  MPI_Type_contiguous(int(sizeof(ParticleRecord<D>)), MPI_BYTE, &record_type_);
  MPI_Type_commit(&record_type_);
}

template <int D>
MpiExchange<D>::~MpiExchange() {
  MPI_Type_free(&record_type_);
}

template <int D>
void MpiExchange<D>::update_offsets() {
  long long mine = static_cast<long long>(owned_), before = 0;
  MPI_Exscan(&mine, &before, 1, MPI_LONG_LONG, MPI_SUM, comm_);
  first_ = rank_ == 0 ? 0 : before;  // MPI_Exscan leaves rank 0's result undefined
}

template <int D>
void MpiExchange<D>::distribute(const ParticleSet<D>& all, ParticleSet<D>& mine) {
  // Rank 0's set is the whole one (the others' is ignored): it alone holds
  // every particle, for the cuts and until each has gone to its owner.
  mine.resize(0);
  if (rank_ == 0) mine.copy_from(all);
  orb_.build(comm_, mine.pos.data(), mine.size());
  send_to_owners(mine);
}

template <int D>
std::vector<ParticleRecord<D>> MpiExchange<D>::exchange(
    const std::vector<ParticleRecord<D>>& records, const std::vector<int>& send_counts,
    std::uint64_t& bytes, std::vector<int>& recv_counts) {
  recv_counts.assign(static_cast<std::size_t>(size_), 0);
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm_);
  // Counts and displacements in records (one MPI datatype each), so that a
  // rank may send or receive up to 2^31 particles at once.
  std::vector<int> sd(static_cast<std::size_t>(size_)), rd(static_cast<std::size_t>(size_));
  long long stotal = 0, rtotal = 0;
  for (int r = 0; r < size_; ++r) {
    sd[r] = int(stotal);
    rd[r] = int(rtotal);
    stotal += send_counts[r];
    rtotal += recv_counts[r];
    if (send_counts[r] > 0) ++volume_.messages;
  }
  if (stotal > 2147483647LL || rtotal > 2147483647LL)
    throw std::runtime_error("MpiExchange: more than 2^31 particles in one exchange");
  std::vector<ParticleRecord<D>> out(static_cast<std::size_t>(rtotal));
  MPI_Alltoallv(records.data(), send_counts.data(), sd.data(), record_type_, out.data(),
                recv_counts.data(), rd.data(), record_type_, comm_);
  bytes += std::uint64_t(stotal) * sizeof(ParticleRecord<D>);
  return out;
}

template <int D>
void MpiExchange<D>::migrate(ParticleSet<D>& p) {
  const std::size_t n = p.size();
  const exec::ScopedTimer timer(exec::Backend::host, "mpi_migrate", n);
  double load[2] = {double(n), double(n)};
  MPI_Allreduce(MPI_IN_PLACE, &load[0], 1, MPI_DOUBLE, MPI_MAX, comm_);
  MPI_Allreduce(MPI_IN_PLACE, &load[1], 1, MPI_DOUBLE, MPI_SUM, comm_);
  const double mean = load[1] / size_;
  if (load[0] > (1 + max_imbalance_) * mean && load[0] > mean + 1) {
    orb_.build(comm_, p.pos.data(), n);
    ++volume_.rebalances;
  }
  send_to_owners(p);
}

template <int D>
void MpiExchange<D>::send_to_owners(ParticleSet<D>& p) {
  const std::size_t n = p.size();
  // Who goes where, grouped by destination rank (stable, so deterministic).
  std::vector<int> dest(n);
  std::vector<int> counts(std::size_t(size_), 0);
  std::size_t leaving = 0;
  for (std::size_t i = 0; i < n; ++i) {
    dest[i] = orb_.owner(p.pos.data()[i]);
    if (dest[i] != rank_) {
      ++counts[dest[i]];
      ++leaving;
    }
  }
  // Counting sort by destination, stable within each.
  std::vector<std::size_t> at(std::size_t(size_) + 1, 0);
  for (int r = 0; r < size_; ++r) at[r + 1] = at[r] + std::size_t(counts[r]);
  std::vector<std::uint32_t> idx(leaving);
  for (std::size_t i = 0; i < n; ++i)
    if (dest[i] != rank_) idx[at[dest[i]]++] = std::uint32_t(i);
  std::vector<ParticleRecord<D>> out;
  pack(p, idx.data(), idx.size(), out);
  std::vector<int> recv_counts;
  const std::vector<ParticleRecord<D>> in =
      exchange(out, counts, volume_.migrate_bytes, recv_counts);
  if (leaving > 0) {
    exec::Buffer<std::uint8_t> keep(exec::Backend::host, n);
    for (std::size_t i = 0; i < n; ++i) keep.data()[i] = dest[i] == rank_ ? 1 : 0;
    p.compact(keep.cview());
  }
  append(p, in.data(), in.size());
  owned_ = p.size();
  ghost_count_ = 0;
  peers_.clear();
  update_offsets();
}

template <int D>
void MpiExchange<D>::add_ghosts(ParticleSet<D>& p, Real width) {
  owned_ = p.size();
  const exec::ScopedTimer timer(exec::Backend::host, "mpi_ghosts", owned_);
  std::vector<std::vector<std::uint32_t>> send(static_cast<std::size_t>(size_));
  std::vector<int> near;
  for (std::size_t i = 0; i < owned_; ++i) {
    near.clear();
    orb_.ranks_near(p.pos.data()[i], double(width), rank_, near);
    for (int r : near) send[r].push_back(std::uint32_t(i));
  }
  std::vector<int> counts(std::size_t(size_), 0);
  std::vector<ParticleRecord<D>> out;
  for (int r = 0; r < size_; ++r) {
    counts[r] = int(send[r].size());
    pack(p, send[r].data(), send[r].size(), out);
  }
  std::vector<int> recv_counts;
  const std::vector<ParticleRecord<D>> in = exchange(out, counts, volume_.ghost_bytes, recv_counts);
  append(p, in.data(), in.size());
  ghost_count_ = in.size();

  peers_.clear();
  std::size_t first = 0;
  for (int r = 0; r < size_; ++r) {
    if (counts[r] == 0 && recv_counts[r] == 0) continue;
    Peer peer;
    peer.rank = r;
    peer.send = std::move(send[r]);
    peer.recv_first = first;
    peer.recv_count = std::size_t(recv_counts[r]);
    first += peer.recv_count;
    peers_.push_back(std::move(peer));
  }
}

template <int D>
void MpiExchange<D>::refresh_bytes(void* data, std::size_t elem, std::size_t size) {
  if (size != owned_ + ghost_count_)
    throw std::logic_error("MpiExchange::refresh: a field of " + std::to_string(size) +
                           " entries, but " + std::to_string(owned_ + ghost_count_) + " particles");
  const exec::ScopedTimer timer(exec::Backend::host, "mpi_refresh", ghost_count_);
  std::size_t total = 0;
  for (const Peer& q : peers_) total += q.send.size();
  send_buffer_.resize(total * elem);
  auto* base = static_cast<unsigned char*>(data);
  std::vector<MPI_Request> req;
  req.reserve(2 * peers_.size());
  for (const Peer& q : peers_) {
    if (q.recv_count == 0) continue;
    req.emplace_back();
    MPI_Irecv(base + (owned_ + q.recv_first) * elem, int(q.recv_count * elem), MPI_BYTE, q.rank, 17,
              comm_, &req.back());
  }
  std::size_t at = 0;
  for (const Peer& q : peers_) {
    if (q.send.empty()) continue;
    unsigned char* out = send_buffer_.data() + at * elem;
    for (std::size_t k = 0; k < q.send.size(); ++k)
      std::copy_n(base + std::size_t(q.send[k]) * elem, elem, out + k * elem);
    req.emplace_back();
    MPI_Isend(out, int(q.send.size() * elem), MPI_BYTE, q.rank, 17, comm_, &req.back());
    at += q.send.size();
    volume_.refresh_bytes += q.send.size() * elem;
    ++volume_.messages;
  }
  MPI_Waitall(int(req.size()), req.data(), MPI_STATUSES_IGNORE);
}

template <int D>
void MpiExchange<D>::sum(double* v, int n) {
  MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, comm_);
}

template <int D>
void MpiExchange<D>::max(double* v, int n) {
  MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, comm_);
}

template <int D>
void MpiExchange<D>::gather(const ParticleSet<D>& p, std::size_t n, ParticleSet<D>& out) {
  std::vector<std::uint32_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0u);
  std::vector<ParticleRecord<D>> mine;
  pack(p, idx.data(), n, mine);
  int count = int(n);
  std::vector<int> counts(static_cast<std::size_t>(size_)), displs(static_cast<std::size_t>(size_));
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
  std::vector<ParticleRecord<D>> all;
  if (rank_ == 0) {
    long long total = 0;
    for (int r = 0; r < size_; ++r) {
      displs[r] = int(total);
      total += counts[r];
    }
    if (total > 2147483647LL)
      throw std::runtime_error("MpiExchange::gather: more than 2^31 particles on rank 0");
    all.resize(std::size_t(total));
  }
  MPI_Gatherv(mine.data(), count, record_type_, all.data(), counts.data(), displs.data(),
              record_type_, 0, comm_);
  out.resize(0);
  if (rank_ != 0) return;
  // By id: the order of a one-process run's setup, independent of the ranks.
  std::stable_sort(
      all.begin(), all.end(),
      [](const ParticleRecord<D>& a, const ParticleRecord<D>& b) { return a.id < b.id; });
  append(out, all.data(), all.size());
}

template <int D>
ExchangeSummary MpiExchange<D>::summary() {
  const double mine[] = {double(owned_),
                         double(ghost_count_),
                         double(peers_.size()),
                         double(volume_.migrate_bytes),
                         double(volume_.ghost_bytes),
                         double(volume_.refresh_bytes),
                         double(volume_.messages)};
  constexpr int k = int(sizeof mine / sizeof mine[0]);
  double sum[k], max[k], min[k];
  MPI_Allreduce(mine, sum, k, MPI_DOUBLE, MPI_SUM, comm_);
  MPI_Allreduce(mine, max, k, MPI_DOUBLE, MPI_MAX, comm_);
  MPI_Allreduce(mine, min, k, MPI_DOUBLE, MPI_MIN, comm_);
  ExchangeSummary s;
  s.ranks = size_;
  ExchangeSummary::Spread* out[k] = {&s.owned,       &s.ghosts,        &s.peers,   &s.migrate_bytes,
                                     &s.ghost_bytes, &s.refresh_bytes, &s.messages};
  for (int q = 0; q < k; ++q) *out[q] = {min[q], sum[q] / size_, max[q]};
  s.rebalances = double(volume_.rebalances);  // the same on every rank
  return s;
}

template class MpiExchange<2>;
template class MpiExchange<3>;

}  // namespace mps::distributed
