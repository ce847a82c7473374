#pragma once
// A pressure solve by an outside library (PETSc, src/mps/distributed), with the
// same contract as PcgSolver: A x = b to ||b - A x|| <= tol ||b||, x holding
// the initial guess on entry.
#include <cstdint>

#include "mps/exec/buffer.hpp"
#include "mps/ppe/csr_matrix.hpp"
#include "mps/ppe/pcg.hpp"

namespace mps::ppe {

class ExternalSolver {
 public:
  virtual ~ExternalSolver() = default;

  /// a: this rank's rows, which are the global rows first_row, first_row
  /// + 1, ... (ranks in order); its column indices are local (owned or
  /// ghost particles) and global_index maps them to global rows. b and x
  /// hold a.rows entries.
  virtual SolveResult solve(CsrView a, exec::View<const std::int64_t> global_index,
                            std::int64_t first_row, exec::View<const Real> b, exec::View<Real> x,
                            Real tolerance, int max_iterations) = 0;

  /// What the solve is, for the log: "PETSc cg + hypre".
  virtual const char* description() const = 0;
};

}  // namespace mps::ppe
