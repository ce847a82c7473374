#pragma once
// Compressed sparse row matrix in one memory space.
#include "mps/exec/buffer.hpp"

namespace mps::ppe {

/// A matrix whose values are of type V: Real for the PPE, float for a
/// single-precision multigrid hierarchy (its rows and columns may be the
/// PPE's own).
template <class V>
struct BasicCsrView {
  exec::View<const Offset> row_ptr;
  exec::View<const Index> col;
  exec::View<const V> val;
  std::size_t rows = 0;
};
using CsrView = BasicCsrView<Real>;

/// Row i of m times the vector whose entry j is value(j). Four partial sums,
/// for the reason of exec::detail::reduce_range: a row of 15-30 nonzeros
/// summed into one accumulator is a chain of dependent additions, which
/// bounded the CPU SpMV (and the multigrid smoothers, which form their
/// vector entry by entry) by latency instead of memory bandwidth. Fixed
/// order, so deterministic.
template <class V, class Value>
MPS_HD inline V csr_row_sum(const BasicCsrView<V>& m, std::size_t i, const Value& value) {
  Offset k = m.row_ptr[i];
  const Offset end = m.row_ptr[i + 1];
  V s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  for (; k + 4 <= end; k += 4) {
    s0 += m.val[k] * value(m.col[k]);
    s1 += m.val[k + 1] * value(m.col[k + 1]);
    s2 += m.val[k + 2] * value(m.col[k + 2]);
    s3 += m.val[k + 3] * value(m.col[k + 3]);
  }
  for (; k < end; ++k) s0 += m.val[k] * value(m.col[k]);
  return (s0 + s1) + (s2 + s3);
}

/// Row i of m times x.
MPS_HD inline Real csr_row_dot(const CsrView& m, std::size_t i, const Real* x) {
  return csr_row_sum(m, i, [x](Index j) { return x[j]; });
}

template <class V>
struct BasicCsrMatrix {
  explicit BasicCsrMatrix(exec::Backend b) : row_ptr(b), col(b), val(b) {}
  exec::Buffer<Offset> row_ptr;
  exec::Buffer<Index> col;
  exec::Buffer<V> val;
  std::size_t rows = 0;

  BasicCsrView<V> view() const { return {row_ptr.cview(), col.cview(), val.cview(), rows}; }
  Offset nonzeros() const { return rows == 0 ? 0 : exec::read_element(row_ptr, rows); }
};

using CsrMatrix = BasicCsrMatrix<Real>;

}  // namespace mps::ppe
