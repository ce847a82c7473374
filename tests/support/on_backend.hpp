#pragma once
// Moving test data between the host, where the fixtures build it and the
// assertions read it, and the backend under test (backends.hpp).
#include <cstddef>
#include <vector>

#include "mps/exec/buffer.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/ppe/csr_matrix.hpp"

namespace mps::test {

/// dst (in its own space) = the n = src.size() entries src points at (any space).
template <class T>
void copy_view(exec::Buffer<T>& dst, exec::View<const T> src) {
  dst.resize(src.size());
  if (src.size() > 0) exec::copy_bytes(dst.data(), src.data(), src.size() * sizeof(T));
}

/// The entries of a view of any space, on the host.
template <class T>
std::vector<T> host_copy(exec::View<const T> src) {
  std::vector<T> out(src.size());
  if (!out.empty()) exec::copy_bytes(out.data(), src.data(), out.size() * sizeof(T));
  return out;
}

template <class T>
exec::View<const T> view_of(const std::vector<T>& v) {
  return exec::View<const T>{v.data(), v.size()};
}

/// A CSR matrix of any space, copied to the host.
struct HostCsr {
  std::vector<Offset> row_ptr;
  std::vector<Index> col;
  std::vector<Real> val;
  std::size_t rows = 0;
  explicit HostCsr(const ppe::CsrView& m)
      : row_ptr(host_copy(m.row_ptr)), col(host_copy(m.col)), val(host_copy(m.val)), rows(m.rows) {}
  ppe::CsrView view() const { return {view_of(row_ptr), view_of(col), view_of(val), rows}; }
};

/// A CSR matrix copied into backend b.
struct CsrOn {
  ppe::CsrMatrix m;
  CsrOn(exec::Backend b, const ppe::CsrView& a) : m(b) {
    copy_view(m.row_ptr, a.row_ptr);
    copy_view(m.col, a.col);
    copy_view(m.val, a.val);
    m.rows = a.rows;
  }
  ppe::CsrView view() const { return m.view(); }
};

/// A neighbour list copied into backend b.
struct NeighborListOn {
  exec::Buffer<Offset> offsets;
  exec::Buffer<Index> index;
  NeighborListOn(exec::Backend b, const NeighborList& l) : offsets(b), index(b) {
    copy_view(offsets, l.offsets);
    copy_view(index, l.index);
  }
  NeighborList list() const { return NeighborList{offsets.cview(), index.cview()}; }
};

}  // namespace mps::test
