#pragma once
// Uniform cell grid over a bounding box, usable on host and device.
#include <cstdint>

#include "mps/core/vec.hpp"
#include "mps/exec/config.hpp"

namespace mps {

/// Cells of size h covering [origin, origin + dims * h). Positions outside
/// (or NaN) are clamped into the boundary cells, so every position has a cell.
/// Linear ids run with x fastest: id = cx + dims[0] * (cy + dims[1] * cz).
template <int D>
struct CellGrid {
  Vec<D> origin = Vec<D>::zero();
  Real h = 1;      ///< cell size (>= the search radius)
  Real inv_h = 1;  ///< 1 / h
  int dims[D] = {};

  MPS_HD std::uint32_t num_cells() const {
    std::uint32_t c = 1;
    for (int d = 0; d < D; ++d) c *= static_cast<std::uint32_t>(dims[d]);
    return c;
  }

  /// Cell coordinate along axis d, clamped to [0, dims[d] - 1].
  MPS_HD int coord(Real x, int d) const {
    const Real t = (x - origin[d]) * inv_h;
    if (!(t >= Real(0))) return 0;  // also catches NaN
    if (t >= static_cast<Real>(dims[d])) return dims[d] - 1;
    const int c = static_cast<int>(t);
    return c < dims[d] ? c : dims[d] - 1;
  }

  MPS_HD void coords(const Vec<D>& p, int c[D]) const {
    for (int d = 0; d < D; ++d) c[d] = coord(p[d], d);
  }

  MPS_HD std::uint32_t linear(const int c[D]) const {
    std::uint32_t id = static_cast<std::uint32_t>(c[D - 1]);
    for (int d = D - 2; d >= 0; --d)
      id = id * static_cast<std::uint32_t>(dims[d]) + static_cast<std::uint32_t>(c[d]);
    return id;
  }

  MPS_HD std::uint32_t cell_id(const Vec<D>& p) const {
    int c[D];
    coords(p, c);
    return linear(c);
  }
};

}  // namespace mps
