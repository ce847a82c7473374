#pragma once
// Compressed sparse row matrix in one memory space.
#include "mps/exec/buffer.hpp"

namespace mps::ppe {

struct CsrView {
  exec::View<const Offset> row_ptr;
  exec::View<const Index> col;
  exec::View<const Real> val;
  std::size_t rows = 0;
};

/// Row i of m times x. Four partial sums, for the reason of
/// exec::detail::reduce_range: a row of 15-30 nonzeros summed into one
/// accumulator is a chain of dependent additions, which bounded the CPU SpMV
/// by latency instead of memory bandwidth. Fixed order, so deterministic.
MPS_HD inline Real csr_row_dot(const CsrView& m, std::size_t i, const Real* x) {
  Offset k = m.row_ptr[i];
  const Offset end = m.row_ptr[i + 1];
  Real s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  for (; k + 4 <= end; k += 4) {
    s0 += m.val[k] * x[m.col[k]];
    s1 += m.val[k + 1] * x[m.col[k + 1]];
    s2 += m.val[k + 2] * x[m.col[k + 2]];
    s3 += m.val[k + 3] * x[m.col[k + 3]];
  }
  for (; k < end; ++k) s0 += m.val[k] * x[m.col[k]];
  return (s0 + s1) + (s2 + s3);
}

struct CsrMatrix {
  explicit CsrMatrix(exec::Backend b) : row_ptr(b), col(b), val(b) {}
  exec::Buffer<Offset> row_ptr;
  exec::Buffer<Index> col;
  exec::Buffer<Real> val;
  std::size_t rows = 0;

  CsrView view() const { return {row_ptr.cview(), col.cview(), val.cview(), rows}; }
  Offset nonzeros() const { return rows == 0 ? 0 : exec::read_element(row_ptr, rows); }
};

}  // namespace mps::ppe
