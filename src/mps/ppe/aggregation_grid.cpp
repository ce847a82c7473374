// Kernel source: compiled by nvcc in the CUDA build.
#include "mps/ppe/aggregation_grid.hpp"

#include <cmath>

#include "mps/exec/parallel.hpp"

namespace mps::ppe {

template <int D>
CellGrid<D> aggregation_grid(const CellGrid<D>& search, Real search_radius, Real matrix_radius) {
  CellGrid<D> g = search;
  // A grid of one infinite cell (infinite coordinates) stays as it is.
  if (search.inv_h == Real(0) || !(matrix_radius > Real(0)) || !(search_radius > matrix_radius))
    return g;
  // search.h >= search_radius, so h >= matrix_radius: coupled rows are at
  // most one cell apart along each axis.
  const double h = static_cast<double>(search.h) * matrix_radius / search_radius;
  double total = 1;
  for (int d = 0; d < D; ++d) {
    const double extent = static_cast<double>(search.dims[d]) * static_cast<double>(search.h);
    g.dims[d] = static_cast<int>(std::floor(extent / h)) + 1;
    total *= g.dims[d];
  }
  if (total > 4.0e9) return search;  // linear ids must fit 32 bits: keep the coarser cells
  g.h = static_cast<Real>(h);
  g.inv_h = static_cast<Real>(1.0 / h);
  return g;
}

template <int D>
void cell_coordinates(exec::Backend b, const CellGrid<D>& g, exec::View<const Vec<D>> pos,
                      exec::View<CellCoord> out) {
  const CellGrid<D> grid = g;
  exec::parallel_for(
      b, "mg_setup_cells", pos.size(), MPS_LAMBDA(std::size_t i) {
        int c[D];
        grid.coords(pos[i], c);
        CellCoord cc{{0, 0, 0}};
        for (int d = 0; d < D; ++d) cc.c[d] = c[d];
        out[i] = cc;
      });
}

template <int D>
void aggregation_cells(exec::Backend b, const CellGrid<D>& search, Real search_radius,
                       Real matrix_radius, exec::View<const Vec<D>> pos,
                       exec::Buffer<CellCoord>& coords, int dims[3]) {
  const CellGrid<D> g = aggregation_grid(search, search_radius, matrix_radius);
  coords.resize(pos.size());
  cell_coordinates<D>(b, g, pos, coords.view());
  for (int d = 0; d < 3; ++d) dims[d] = d < D ? g.dims[d] : 1;
}

template CellGrid<2> aggregation_grid<2>(const CellGrid<2>&, Real, Real);
template CellGrid<3> aggregation_grid<3>(const CellGrid<3>&, Real, Real);
template void cell_coordinates<2>(exec::Backend, const CellGrid<2>&, exec::View<const Vec<2>>,
                                  exec::View<CellCoord>);
template void cell_coordinates<3>(exec::Backend, const CellGrid<3>&, exec::View<const Vec<3>>,
                                  exec::View<CellCoord>);

template void aggregation_cells<2>(exec::Backend, const CellGrid<2>&, Real, Real,
                                   exec::View<const Vec<2>>, exec::Buffer<CellCoord>&, int[3]);
template void aggregation_cells<3>(exec::Backend, const CellGrid<3>&, Real, Real,
                                   exec::View<const Vec<3>>, exec::Buffer<CellCoord>&, int[3]);

}  // namespace mps::ppe
