#pragma once
// Aggregation multigrid preconditioner for the PPE's CG, on exec primitives
// (the same code runs on the host and on the GPU).
//
// Hierarchy (rebuilt every step, because the particles move):
//   level 0     the assembled PPE matrix A, one row per particle;
//   aggregates  the rows of one cell of an aggregation grid (cell size >= the
//               Laplacian radius, aggregation_grid.hpp), then 2^d blocks of
//               those cells on every further level;
//   P           piecewise constant: P_iI = 1 if row i belongs to aggregate I;
//   A_c         Galerkin, P^T A P: (A_c)_IJ = sum of a_ij, agg(i) = I, agg(j) = J.
// Rows with no off-diagonal entry (the identity rows of Dirichlet and dummy
// particles, isolated particles) join no aggregate: the smoother alone
// treats them, and they cannot pollute the coarse diagonals.
//
// Because coupled rows lie in the same or adjacent cells, a coarse row has at
// most 3^d entries, one per neighbouring cell: the Galerkin product is a
// gather over each aggregate's members into 3^d slots, with no sort of the
// nonzeros and no atomics (deterministic for a fixed thread count).
//
// The cycle is symmetric: s weighted-Jacobi sweeps from zero, the coarse
// correction scaled by a constant factor (unsmoothed aggregation
// underestimates the coarse-grid energy), and s sweeps of the same Jacobi
// afterwards; on coarse levels the cycle is applied twice (W-cycle) by
// default. Jacobi is symmetric, the scaling constant and the repeated cycle
// a polynomial in the single one, so the preconditioner is a fixed
// symmetric positive definite linear operator and plain CG stays valid. The coarsest
// level (<= coarsest_rows rows) is solved exactly by a dense Cholesky
// factorisation, made on the host at setup. On the host each visit solves
// with the two triangular factors; on CUDA the W-cycle visits the coarsest
// level 2^(levels - 2) times per CG iteration, and two copies between host
// and device per visit would each wait for the device, so there the setup
// forms the inverse from the factor and puts it on the device, and a visit
// is one launch of a dense product (CoarsestSolve).
#include <cstddef>
#include <memory>
#include <vector>

#include "mps/exec/buffer.hpp"
#include "mps/ppe/aggregation_grid.hpp"
#include "mps/ppe/csr_matrix.hpp"
#include "mps/ppe/dense_cholesky.hpp"

namespace mps::ppe {

/// The type of the hierarchy's matrices and of the cycle's arithmetic. The
/// cycle reads every level's matrix twice per CG iteration (the smoothing
/// before and after the coarse correction): single precision cuts those
/// reads from 12 to 8 B per nonzero (with the 4-byte column) and halves the
/// vectors', which made the solve 14-20 % faster at 1 M particles. The CG
/// around it stays in Real, so the solution's accuracy is the tolerance's;
/// the single cycle is a fixed linear operator symmetric to float
/// round-off, which CG tolerates (docs/performance.md, "The pressure solve
/// and the multigrid setup").
enum class CyclePrecision {
  single_precision,
  double_precision,
};

/// How a visit of the coarsest level applies its dense Cholesky factor.
enum class CoarsestSolve {
  automatic,        ///< triangular_host on the host backend, device_inverse on CUDA
  triangular_host,  ///< forward and back substitution on the host (copies on CUDA)
  device_inverse,   ///< x = A^-1 b, A^-1 formed at setup and kept on the backend
};

struct MultigridOptions {
  /// Jacobi sweeps before and (as many) after the coarse correction.
  int sweeps = 1;
  /// omega of the Jacobi smoother; D^-1 A has its spectrum in (0, 2), so
  /// omega < 1 keeps the smoother convergent (0.9 measured best, 0.67 .. 1).
  Real jacobi_weight = 0.9;
  /// Factor on the coarse correction: piecewise-constant P underestimates
  /// the coarse energy; 1.4 saves 20-35 % of the iterations against 1.0.
  /// Any alpha > 0 keeps the V-cycle positive definite, alpha < 2 the
  /// W-cycle (see docs/performance.md).
  Real coarse_scaling = 1.4;
  /// Cycles on each coarse level: 1 V-cycle, 2 W-cycle. The W-cycle keeps
  /// the CG iterations flat in N (the V-cycle's grow with the level count)
  /// and costs about one more fine-level SpMV in 3D (coarsening by 8).
  int coarse_cycles = 2;
  std::size_t coarsest_rows = 256;  ///< stop coarsening at or below this many rows
  std::size_t dense_limit = 2048;   ///< largest coarsest level solved by dense Cholesky
  CoarsestSolve coarsest_solve = CoarsestSolve::automatic;
  /// The CG's own precision unless asked otherwise (the solver asks single).
  CyclePrecision precision = sizeof(Real) == sizeof(float) ? CyclePrecision::single_precision
                                                           : CyclePrecision::double_precision;
  int max_levels = 20;
};

struct MultigridLevelInfo {
  std::size_t rows = 0;
  Offset nonzeros = 0;
};

class MultigridPreconditioner {
 public:
  static constexpr bool pointwise = false;  ///< a cycle of its own in PcgSolver
  explicit MultigridPreconditioner(exec::Backend b, MultigridOptions o = {});
  ~MultigridPreconditioner();

  /// Builds the hierarchy for a. coords[i] is row i's cell on a grid of
  /// dims[0] x dims[1] x dims[2] cells with the contract of aggregation_grid:
  /// coupled rows are at most one cell apart along each axis. Returns false
  /// (and keeps no hierarchy) if a coupling breaks the contract.
  bool setup(const CsrView& a, exec::View<const CellCoord> coords, const int dims[3]);

  /// z = M^-1 r: one V-cycle from z = 0. r and z have a.rows entries.
  void apply(exec::View<const Real> r, exec::View<Real> z);

  bool ready() const { return ready_; }
  const std::vector<MultigridLevelInfo>& levels() const { return info_; }
  const MultigridOptions& options() const { return options_; }
  /// Level l's matrix (l = 0: the one given to setup) and, for every level
  /// but the coarsest, its row -> aggregate map (-1: no aggregate). For
  /// tests; matrix() needs the double_precision hierarchy.
  CsrView matrix(std::size_t l) const;
  exec::View<const Index> aggregates(std::size_t l) const;

  template <class T>
  struct Hierarchy;

 private:
  exec::Backend backend_;
  MultigridOptions options_;
  // One of the two is used, after options_.precision; each keeps its
  // levels' buffers between setups.
  std::unique_ptr<Hierarchy<float>> single_;
  std::unique_ptr<Hierarchy<double>> double_;
  std::vector<MultigridLevelInfo> info_;
  bool ready_ = false;
};

}  // namespace mps::ppe
