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
