#pragma once
// Dense Cholesky factorisation of a small SPD matrix, on the host. The
// multigrid uses it for its coarsest level only (a few hundred rows), where
// a GPU kernel would be all launch latency; see docs/performance.md.
#include <cstddef>
#include <vector>

namespace mps::ppe {

class DenseCholesky {
 public:
  /// Factors the n x n row-major matrix a = L L^T. Returns false (and keeps
  /// no factor) if a pivot is not positive, i.e. a is not numerically SPD.
  bool factor(std::vector<double> a, std::size_t n);

  /// Solves L L^T x = b in place.
  void solve(std::vector<double>& x) const;

  std::size_t size() const { return n_; }

 private:
  std::vector<double> l_;  ///< lower triangle, row-major
  std::size_t n_ = 0;
};

}  // namespace mps::ppe
