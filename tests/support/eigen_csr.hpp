#pragma once
// A PPE matrix of any memory space as an Eigen sparse matrix: the host
// reference the PPE and multigrid tests compare against.
#include <Eigen/SparseCore>
#include <vector>

#include "on_backend.hpp"

namespace mps::test {

inline Eigen::SparseMatrix<double> to_eigen(const ppe::CsrView& view) {
  const HostCsr m(view);
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t i = 0; i < m.rows; ++i)
    for (Offset k = m.row_ptr[i]; k < m.row_ptr[i + 1]; ++k)
      t.emplace_back(static_cast<int>(i), m.col[k], m.val[k]);
  Eigen::SparseMatrix<double> a(static_cast<int>(m.rows), static_cast<int>(m.rows));
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

}  // namespace mps::test
