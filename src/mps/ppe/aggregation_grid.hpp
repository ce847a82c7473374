#pragma once
// The geometric part of the multigrid: every PPE row (particle) gets the
// integer coordinates of a cell whose size is at least the Laplacian radius,
// so that two coupled rows always sit in the same or in adjacent cells. The
// multigrid's first aggregates are these cells; coarser aggregates are 2^d
// blocks of them (see multigrid.hpp).
#include "mps/core/vec.hpp"
#include "mps/exec/buffer.hpp"
#include "mps/neighbor/cell_grid.hpp"

namespace mps::ppe {

/// Cell coordinates of a row; unused axes are 0 (2D: c[2] = 0).
struct CellCoord {
  int c[3];
};

/// The neighbour-search grid rescaled to cells of the matrix radius (the
/// Laplacian radius re_laplacian <= the search radius). Same origin; the
/// extent still covers the search grid's.
template <int D>
CellGrid<D> aggregation_grid(const CellGrid<D>& search, Real search_radius, Real matrix_radius);

/// out[i] = cell of pos[i] in g (clamped into the grid like CellGrid::coords).
template <int D>
void cell_coordinates(exec::Backend b, const CellGrid<D>& g, exec::View<const Vec<D>> pos,
                      exec::View<CellCoord> out);

/// What MultigridPreconditioner::setup needs from the geometry, in one call:
/// the search grid rescaled (aggregation_grid), the cell of every position in
/// it (coords, resized to pos.size()) and its dims (unused axes 1).
template <int D>
void aggregation_cells(exec::Backend b, const CellGrid<D>& search, Real search_radius,
                       Real matrix_radius, exec::View<const Vec<D>> pos,
                       exec::Buffer<CellCoord>& coords, int dims[3]);

}  // namespace mps::ppe
