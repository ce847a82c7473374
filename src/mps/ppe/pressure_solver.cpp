#include "mps/ppe/pressure_solver.hpp"

#include "mps/exec/parallel.hpp"

namespace mps::ppe {

namespace detail {

/// nvcc: no extended lambda in a private member function.
template <int D>
void zero_pressure(exec::Backend b, ParticleView<D> p) {
  exec::parallel_for(
      b, "pressure_zero", p.n, MPS_LAMBDA(std::size_t i) { p.pressure[i] = 0; });
}

MultigridOptions multigrid_options(const SolverParams& params) {
  MultigridOptions o;
  o.precision = params.multigrid_precision == MultigridPrecision::single_precision
                    ? CyclePrecision::single_precision
                    : CyclePrecision::double_precision;
  return o;
}

}  // namespace detail

template <int D>
PressureSolver<D>::PressureSolver(exec::Backend b, const SolverParams& params)
    : params_(params),
      backend_(b),
      system_(b),
      pcg_(b),
      multigrid_(b, detail::multigrid_options(params)),
      cell_coords_(b) {}

template <int D>
void PressureSolver<D>::assemble(ParticleView<D> p, NeighborList nl, const SchemeConstants& c,
                                 Real dt, exec::View<const Real> dirichlet) {
  system_.assemble(p, nl, params_, c, dt, dirichlet);
}

template <int D>
bool PressureSolver<D>::setup_multigrid(exec::View<const Vec<D>> pos, const CellGrid<D>& grid,
                                        const SchemeConstants& c) {
  if (params_.preconditioner != Preconditioner::multigrid) return false;
  int dims[3];
  aggregation_cells<D>(backend_, grid, c.re_max, c.re_laplacian, pos, cell_coords_, dims);
  return multigrid_.setup(system_.matrix().view(), cell_coords_.cview(), dims);
}

template <int D>
SolveResult PressureSolver<D>::solve(ParticleView<D> p, const CellGrid<D>& grid,
                                     const SchemeConstants& c, GlobalRows rows) {
  if (!params_.ppe_warm_start) detail::zero_pressure(backend_, p);
  const bool multigrid_ready = !external_ && setup_multigrid(p.pos, grid, c);
  return solve_assembled(p.pressure, multigrid_ready, rows);
}

template <int D>
SolveResult PressureSolver<D>::solve_assembled(exec::View<Real> x, bool multigrid_ready,
                                               GlobalRows rows) {
  const CsrView a = system_.matrix().view();
  const Real tol = params_.ppe_tolerance;
  const int max_it = params_.ppe_max_iterations;
  if (external_) return external_->solve(a, rows.index, rows.first, system_.rhs(), x, tol, max_it);
  if (multigrid_ready) return pcg_.solve(a, system_.rhs(), x, multigrid_, tol, max_it);
  if (params_.preconditioner == Preconditioner::none) {
    NoPreconditioner none;
    return pcg_.solve(a, system_.rhs(), x, none, tol, max_it);
  }
  JacobiPreconditioner jacobi{system_.inv_diag()};
  return pcg_.solve(a, system_.rhs(), x, jacobi, tol, max_it);
}

template class PressureSolver<2>;
template class PressureSolver<3>;

}  // namespace mps::ppe
