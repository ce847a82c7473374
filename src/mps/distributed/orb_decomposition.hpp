#pragma once
// Orthogonal recursive bisection of space over MPI ranks (Berger & Bokhari,
// IEEE Trans. Comput. 36 (1987) 570): each node of a binary tree cuts its
// box across its longest side so that the two halves hold particle counts
// in proportion to their rank counts. Every rank holds the same tree, so
// every rank can say who owns a point, and who must see it as a ghost.
#include <mpi.h>

#include <cstddef>
#include <vector>

#include "mps/core/vec.hpp"

namespace mps::distributed {

template <int D>
class OrbDecomposition {
 public:
  /// One region for all of space, owned by rank 0.
  OrbDecomposition() = default;

  /// Collective over comm: rebuilds the tree for the points every rank
  /// passes (its own share; together they are the whole set).
  void build(MPI_Comm comm, const Vec<D>* points, std::size_t n);

  /// The rank whose region contains x (every point has exactly one; a
  /// point on a cut belongs to the upper side).
  int owner(const Vec<D>& x) const;

  /// Appends to out every rank other than self whose region is closer than
  /// width to x along each axis (a superset of those within width in
  /// Euclidean distance, so no neighbour is missed).
  void ranks_near(const Vec<D>& x, double width, int self, std::vector<int>& out) const;

  /// The cuts as (axis, position) of every inner node, for logs and tests.
  std::size_t cuts() const;

 private:
  struct Node {
    int axis = -1;  ///< -1: a leaf
    double cut = 0;
    int lower = -1, upper = -1;  ///< children
    int rank_lo = 0, rank_hi = 1;
  };
  void near(int node, const Vec<D>& x, double width, int self, std::vector<int>& out) const;

  std::vector<Node> nodes_{Node{}};
};

}  // namespace mps::distributed
