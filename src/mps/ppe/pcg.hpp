#pragma once
// Preconditioned conjugate gradients on exec primitives (runs on host and
// device). Two fused passes per iteration: q = A p with (p, q), then the
// x/r updates with z = M^-1 r and (r, z), (r, r).
#include "mps/exec/buffer.hpp"
#include "mps/ppe/csr_matrix.hpp"
#include "mps/ppe/multigrid.hpp"

namespace mps::ppe {

struct SolveResult {
  int iterations = 0;
  Real relative_residual = 0;  ///< ||b - A x|| / ||b|| (recurrence value)
  bool converged = false;
};

class PcgSolver {
 public:
  explicit PcgSolver(exec::Backend b) : r_(b), z_(b), p_(b), q_(b), backend_(b) {}

  /// Solves A x = b from the initial guess in x. inv_diag holds the Jacobi
  /// preconditioner (1 / A_ii); an empty view means no preconditioner.
  SolveResult solve(const CsrView& a, exec::View<const Real> b, exec::View<Real> x,
                    exec::View<const Real> inv_diag, Real tolerance, int max_iterations);

  /// The same with z = M^-1 r one multigrid cycle (mg must be set up for
  /// a). The cycle is a separate pass, so an iteration has four: q = A p
  /// with (p, q); x, r with (r, r); the cycle; (r, z); then p.
  SolveResult solve(const CsrView& a, exec::View<const Real> b, exec::View<Real> x,
                    MultigridPreconditioner& mg, Real tolerance, int max_iterations);

 private:
  void resize_work(std::size_t n);

  exec::Buffer<Real> r_, z_, p_, q_;
  exec::Backend backend_;
};

/// y = A x (used by tests and benchmarks; the solver fuses its own).
void spmv(exec::Backend b, const CsrView& a, exec::View<const Real> x, exec::View<Real> y);

}  // namespace mps::ppe
