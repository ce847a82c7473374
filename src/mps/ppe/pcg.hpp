#pragma once
// Preconditioned conjugate gradients on exec primitives (runs on host and
// device), one algorithm for every preconditioner.
#include "mps/exec/buffer.hpp"
#include "mps/ppe/csr_matrix.hpp"
#include "mps/ppe/multigrid.hpp"
#include "mps/ppe/preconditioners.hpp"

namespace mps::ppe {

struct SolveResult {
  int iterations = 0;
  Real relative_residual = 0;  ///< ||b - A x|| / ||b|| (recurrence value)
  bool converged = false;
};

class PcgSolver {
 public:
  explicit PcgSolver(exec::Backend b) : r_(b), z_(b), p_(b), q_(b), backend_(b) {}

  /// Solves A x = b from the initial guess in x, to ||b - A x|| <= tolerance
  /// ||b||, with z = M^-1 r by m: NoPreconditioner, JacobiPreconditioner
  /// (preconditioners.hpp) or MultigridPreconditioner (set up for a). A
  /// pointwise m is fused into the CG's passes (two per iteration: q = A p
  /// with (p, q), then the x/r updates with z, (r, z) and (r, r)); any other
  /// is a pass of its own, and (r, z) then a fourth.
  template <class Preconditioner>
  SolveResult solve(const CsrView& a, exec::View<const Real> b, exec::View<Real> x,
                    Preconditioner& m, Real tolerance, int max_iterations);

 private:
  void resize_work(std::size_t n);

  exec::Buffer<Real> r_, z_, p_, q_;
  exec::Backend backend_;
};

/// y = A x (used by tests and benchmarks; the solver fuses its own).
void spmv(exec::Backend b, const CsrView& a, exec::View<const Real> x, exec::View<Real> y);

}  // namespace mps::ppe
