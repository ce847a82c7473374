#include "mps/distributed/orb_decomposition.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace mps::distributed {

namespace {

/// Bisection steps per cut: 2^-48 of the box is far below any particle
/// spacing, and each step is one reduction over the nodes of a level.
constexpr int kBisectionSteps = 48;

}  // namespace

template <int D>
void OrbDecomposition<D>::build(MPI_Comm comm, const Vec<D>* points, std::size_t n) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  nodes_.assign(1, Node{});
  nodes_[0].rank_hi = ranks;

  // Global bounding box: the root's box.
  std::array<double, 2 * D> box{};
  for (int d = 0; d < D; ++d) {
    box[d] = std::numeric_limits<double>::max();
    box[D + d] = std::numeric_limits<double>::max();
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) {
      box[d] = std::min(box[d], double(points[i][d]));
      box[D + d] = std::min(box[D + d], -double(points[i][d]));
    }
  MPI_Allreduce(MPI_IN_PLACE, box.data(), 2 * D, MPI_DOUBLE, MPI_MIN, comm);
  struct Box {
    std::array<double, D> lo, hi;
  };
  std::vector<Box> boxes(1);
  for (int d = 0; d < D; ++d) {
    boxes[0].lo[d] = box[d];
    boxes[0].hi[d] = -box[D + d];
    if (!(boxes[0].lo[d] <= boxes[0].hi[d])) boxes[0].lo[d] = boxes[0].hi[d] = 0;  // no points
  }

  std::vector<int> node_of(n, 0);
  std::vector<int> level{0};
  while (true) {
    std::vector<int> split;
    for (int k : level)
      if (nodes_[k].rank_hi - nodes_[k].rank_lo > 1) split.push_back(k);
    if (split.empty()) break;
    const std::size_t m = split.size();
    std::vector<int> slot(nodes_.size(), -1);
    for (std::size_t s = 0; s < m; ++s) slot[split[s]] = int(s);

    // Totals per node, then the count each lower half should get.
    std::vector<double> count(m, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      if (slot[node_of[i]] >= 0) count[slot[node_of[i]]] += 1;
    MPI_Allreduce(MPI_IN_PLACE, count.data(), int(m), MPI_DOUBLE, MPI_SUM, comm);
    std::vector<double> target(m), a(m), b(m);
    for (std::size_t s = 0; s < m; ++s) {
      Node& nd = nodes_[split[s]];
      const Box& bx = boxes[split[s]];
      int axis = 0;
      for (int d = 1; d < D; ++d)
        if (bx.hi[d] - bx.lo[d] > bx.hi[axis] - bx.lo[axis]) axis = d;
      nd.axis = axis;
      const int lower_ranks = (nd.rank_hi - nd.rank_lo) / 2;
      target[s] = count[s] * lower_ranks / double(nd.rank_hi - nd.rank_lo);
      a[s] = bx.lo[axis];
      b[s] = bx.hi[axis];
    }
    // Bisection on the cut: the smallest position with at least target
    // points below it, for all nodes of the level at once.
    std::vector<double> below(m);
    for (int it = 0; it < kBisectionSteps; ++it) {
      std::fill(below.begin(), below.end(), 0.0);
      for (std::size_t i = 0; i < n; ++i) {
        const int s = slot[node_of[i]];
        if (s < 0) continue;
        const double mid = 0.5 * (a[s] + b[s]);
        if (double(points[i][nodes_[split[s]].axis]) < mid) below[s] += 1;
      }
      MPI_Allreduce(MPI_IN_PLACE, below.data(), int(m), MPI_DOUBLE, MPI_SUM, comm);
      for (std::size_t s = 0; s < m; ++s) {
        const double mid = 0.5 * (a[s] + b[s]);
        if (below[s] < target[s])
          a[s] = mid;
        else
          b[s] = mid;
      }
    }
    std::vector<int> next;
    for (std::size_t s = 0; s < m; ++s) {
      const int k = split[s];
      const double cut = b[s];
      const int axis = nodes_[k].axis;
      const int lo_ranks = (nodes_[k].rank_hi - nodes_[k].rank_lo) / 2;
      Node lower, upper;
      lower.rank_lo = nodes_[k].rank_lo;
      lower.rank_hi = nodes_[k].rank_lo + lo_ranks;
      upper.rank_lo = lower.rank_hi;
      upper.rank_hi = nodes_[k].rank_hi;
      Box lb = boxes[k], ub = boxes[k];
      lb.hi[axis] = cut;
      ub.lo[axis] = cut;
      nodes_[k].cut = cut;
      nodes_[k].lower = int(nodes_.size());
      nodes_.push_back(lower);
      boxes.push_back(lb);
      nodes_[k].upper = int(nodes_.size());
      nodes_.push_back(upper);
      boxes.push_back(ub);
      next.push_back(nodes_[k].lower);
      next.push_back(nodes_[k].upper);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Node& nd = nodes_[node_of[i]];
      if (nd.axis < 0) continue;
      node_of[i] = double(points[i][nd.axis]) < nd.cut ? nd.lower : nd.upper;
    }
    level = std::move(next);
  }
}

template <int D>
int OrbDecomposition<D>::owner(const Vec<D>& x) const {
  int k = 0;
  while (nodes_[k].axis >= 0) {
    const Node& nd = nodes_[k];
    k = double(x[nd.axis]) < nd.cut ? nd.lower : nd.upper;
  }
  return nodes_[k].rank_lo;
}

template <int D>
void OrbDecomposition<D>::near(int k, const Vec<D>& x, double width, int self,
                               std::vector<int>& out) const {
  const Node& nd = nodes_[k];
  if (nd.axis < 0) {
    if (nd.rank_lo != self) out.push_back(nd.rank_lo);
    return;
  }
  const double c = double(x[nd.axis]);
  if (c < nd.cut + width) near(nd.lower, x, width, self, out);
  if (c >= nd.cut - width) near(nd.upper, x, width, self, out);
}

template <int D>
void OrbDecomposition<D>::ranks_near(const Vec<D>& x, double width, int self,
                                     std::vector<int>& out) const {
  near(0, x, width, self, out);
}

template <int D>
std::size_t OrbDecomposition<D>::cuts() const {
  return (nodes_.size() - 1) / 2;
}

template class OrbDecomposition<2>;
template class OrbDecomposition<3>;

}  // namespace mps::distributed
