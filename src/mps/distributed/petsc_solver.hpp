#pragma once
// The PPE solved by PETSc's KSP (Balay et al., PETSc users manual), with
// the Krylov method and preconditioner chosen by PETSc options: by default
// CG with hypre's BoomerAMG (Henson & Yang, Appl. Numer. Math. 41 (2002)
// 155), symmetric smoothing so that the preconditioner suits CG.
#include <mpi.h>
#include <petscksp.h>

#include <string>
#include <vector>

#include "mps/ppe/external_solver.hpp"

namespace mps::distributed {

/// The options of ppe.petsc_options when the case gives none.
inline constexpr const char* kDefaultPetscOptions =
    "-ksp_type cg -pc_type hypre -pc_hypre_type boomeramg "
    "-pc_hypre_boomeramg_relax_type_all symmetric-SOR/Jacobi";

class PetscSolver final : public ppe::ExternalSolver {
 public:
  /// options: PETSc command-line style ("-ksp_type cg -pc_type gamg"), put
  /// into PETSc's options database under the prefix "mps_ppe_". Throws
  /// std::invalid_argument naming an option PETSc rejects.
  PetscSolver(MPI_Comm comm, const std::string& options);
  ~PetscSolver() override;
  PetscSolver(const PetscSolver&) = delete;
  PetscSolver& operator=(const PetscSolver&) = delete;

  ppe::SolveResult solve(ppe::CsrView a, exec::View<const std::int64_t> global_index,
                         std::int64_t first_row, exec::View<const Real> b, exec::View<Real> x,
                         Real tolerance, int max_iterations) override;
  const char* description() const override { return description_.c_str(); }

 private:
  MPI_Comm comm_;
  KSP ksp_ = nullptr;
  std::string description_;
  PetscInt last_local_rows_ = -1, last_rows_ = -1;
  std::vector<PetscInt> d_nnz_, o_nnz_, cols_;
  std::vector<PetscScalar> vals_;
};

/// PetscInitialize / PetscFinalize for the life of the object (and MPI
/// with it). Without arguments: PETSc options come from the case file (or
/// the PETSC_OPTIONS environment variable), never from mps's command line.
class PetscSession {
 public:
  PetscSession();
  ~PetscSession();
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;
};

}  // namespace mps::distributed
