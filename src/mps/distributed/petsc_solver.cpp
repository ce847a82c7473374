#include "mps/distributed/petsc_solver.hpp"

#include <algorithm>

#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>
#include "mps/exec/timers.hpp"

namespace mps::distributed {

namespace {

void check(PetscErrorCode e, const char* what) {
  if (e != 0)
    throw std::runtime_error(std::string("PETSc: ") + what + " failed (error " +
                             std::to_string(int(e)) + ")");
}

constexpr const char* kPrefix = "mps_ppe_";

/// "-ksp_type cg" -> "-mps_ppe_ksp_type cg": the case's options apply to
/// the pressure solve only, not to any other PETSc object.
std::string prefixed(const std::string& options) {
  std::string out;
  std::size_t i = 0;
  while (i < options.size()) {
    const bool word_start = (i == 0 || options[i - 1] == ' ');
    if (word_start && options[i] == '-' && i + 1 < options.size() &&
        std::isalpha(static_cast<unsigned char>(options[i + 1]))) {
      out += '-';
      out += kPrefix;
      ++i;
      continue;
    }
    out += options[i++];
  }
  return out;
}

}  // namespace

PetscSession::PetscSession() {
  check(PetscInitializeNoArguments(), "PetscInitialize");
}
PetscSession::~PetscSession() {
  PetscFinalize();
}

PetscSolver::PetscSolver(MPI_Comm comm, const std::string& options) : comm_(comm) {
  check(PetscOptionsInsertString(nullptr, prefixed(options).c_str()), "reading ppe.petsc_options");
  check(KSPCreate(comm_, &ksp_), "KSPCreate");
  check(KSPSetOptionsPrefix(ksp_, kPrefix), "KSPSetOptionsPrefix");
  // The contract of PcgSolver: ||b - A x|| <= tol ||b|| from the guess in x.
  check(KSPSetType(ksp_, KSPCG), "KSPSetType");
  check(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
  check(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE), "KSPSetInitialGuessNonzero");
  check(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
  PC pc;
  check(KSPGetPC(ksp_, &pc), "KSPGetPC");
  KSPType kt;
  PCType pt;
  check(KSPGetType(ksp_, &kt), "KSPGetType");
  check(PCGetType(pc, &pt), "PCGetType");
  description_ = std::string("PETSc ") + (kt ? kt : "?") + " + " + (pt ? pt : "default");
}

PetscSolver::~PetscSolver() {
  if (ksp_) KSPDestroy(&ksp_);
}

ppe::SolveResult PetscSolver::solve(ppe::CsrView a, exec::View<const std::int64_t> global_index,
                                    std::int64_t first_row, exec::View<const Real> b,
                                    exec::View<Real> x, Real tolerance, int max_iterations) {
  const PetscInt m = static_cast<PetscInt>(a.rows);
  const exec::ScopedTimer timer(exec::Backend::host, "ppe_petsc", a.rows);
  long long rows = m;
  MPI_Allreduce(MPI_IN_PLACE, &rows, 1, MPI_LONG_LONG, MPI_SUM, comm_);
  if (rows > static_cast<long long>(PETSC_MAX_INT))
    throw std::runtime_error("PETSc: the PPE has more rows than this PETSc's 32-bit indices hold");
  const PetscInt lo = static_cast<PetscInt>(first_row), hi = lo + m;

  // Preallocation: columns in this rank's row range, and the others.
  d_nnz_.assign(std::size_t(m), 0);
  o_nnz_.assign(std::size_t(m), 0);
  for (PetscInt i = 0; i < m; ++i)
    for (Offset k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k) {
      const std::int64_t g = global_index[a.col[k]];
      (g >= lo && g < hi ? d_nnz_ : o_nnz_)[std::size_t(i)]++;
    }
  Mat A;
  check(MatCreate(comm_, &A), "MatCreate");
  check(MatSetSizes(A, m, m, PetscInt(rows), PetscInt(rows)), "MatSetSizes");
  check(MatSetType(A, MATAIJ), "MatSetType");
  check(MatXAIJSetPreallocation(A, 1, d_nnz_.data(), o_nnz_.data(), nullptr, nullptr),
        "MatXAIJSetPreallocation");
  for (PetscInt i = 0; i < m; ++i) {
    const Offset k0 = a.row_ptr[i], k1 = a.row_ptr[i + 1];
    cols_.resize(std::size_t(k1 - k0));
    vals_.resize(std::size_t(k1 - k0));
    for (Offset k = k0; k < k1; ++k) {
      cols_[std::size_t(k - k0)] = static_cast<PetscInt>(global_index[a.col[k]]);
      vals_[std::size_t(k - k0)] = static_cast<PetscScalar>(a.val[k]);
    }
    const PetscInt row = lo + i;
    check(
        MatSetValues(A, 1, &row, PetscInt(cols_.size()), cols_.data(), vals_.data(), INSERT_VALUES),
        "MatSetValues");
  }
  check(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");

  ::Vec vb, vx;
  check(MatCreateVecs(A, &vx, &vb), "MatCreateVecs");
  {
    PetscScalar *pb, *px;
    check(VecGetArray(vb, &pb), "VecGetArray");
    check(VecGetArray(vx, &px), "VecGetArray");
    for (PetscInt i = 0; i < m; ++i) {
      pb[i] = static_cast<PetscScalar>(b[std::size_t(i)]);
      px[i] = static_cast<PetscScalar>(x[std::size_t(i)]);
    }
    check(VecRestoreArray(vb, &pb), "VecRestoreArray");
    check(VecRestoreArray(vx, &px), "VecRestoreArray");
  }
  PetscReal bnorm = 0;
  check(VecNorm(vb, NORM_2, &bnorm), "VecNorm");
  ppe::SolveResult result;
  if (bnorm == 0) {
    // A x = 0 has x = 0; PETSc would report a breakdown of CG instead.
    for (PetscInt i = 0; i < m; ++i) x[std::size_t(i)] = 0;
    result.converged = true;
  } else {
    // A rank's row count changes as particles migrate; PETSc refuses new
    // local sizes for a set-up KSP, so it forgets the old operator first,
    // on every rank alike (KSPReset and the setup after it are collective).
    int resized = (m != last_local_rows_ || PetscInt(rows) != last_rows_) ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &resized, 1, MPI_INT, MPI_MAX, comm_);
    if (resized) {
      check(KSPReset(ksp_), "KSPReset");
      last_local_rows_ = m;
      last_rows_ = PetscInt(rows);
    }
    check(KSPSetOperators(ksp_, A, A), "KSPSetOperators");
    check(KSPSetTolerances(ksp_, PetscReal(tolerance), PETSC_DEFAULT, PETSC_DEFAULT,
                           PetscInt(max_iterations)),
          "KSPSetTolerances");
    check(KSPSolve(ksp_, vb, vx), "KSPSolve");
    PetscInt its = 0;
    KSPConvergedReason reason;
    check(KSPGetIterationNumber(ksp_, &its), "KSPGetIterationNumber");
    check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
    // The true residual, whatever norm the chosen KSP monitors.
    ::Vec r;
    check(VecDuplicate(vb, &r), "VecDuplicate");
    check(MatMult(A, vx, r), "MatMult");
    check(VecAYPX(r, -1.0, vb), "VecAYPX");
    PetscReal rnorm = 0;
    check(VecNorm(r, NORM_2, &rnorm), "VecNorm");
    check(VecDestroy(&r), "VecDestroy");
    const PetscScalar* px;
    check(VecGetArrayRead(vx, &px), "VecGetArrayRead");
    for (PetscInt i = 0; i < m; ++i) x[std::size_t(i)] = static_cast<Real>(px[i]);
    check(VecRestoreArrayRead(vx, &px), "VecRestoreArrayRead");
    result.iterations = int(its);
    result.relative_residual = Real(rnorm / bnorm);
    result.converged = reason > 0;
  }
  check(VecDestroy(&vb), "VecDestroy");
  check(VecDestroy(&vx), "VecDestroy");
  check(MatDestroy(&A), "MatDestroy");
  return result;
}

}  // namespace mps::distributed
