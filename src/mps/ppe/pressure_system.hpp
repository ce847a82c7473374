#pragma once
// Assembly of the pressure Poisson equation, scaled by 1/rho:
//   A_ij = -(2d / (lambda n0)) w_ij / rho              (j an unknown neighbour)
//   A_ii =  sum_j (2d / (lambda n0)) w_ij / rho + alpha_c / dt^2
//   b_i  =  source term (see kernels/source_term.hpp)
// Unknowns are fluid and wall particles off the free surface. Surface
// particles are Dirichlet p = 0 (identity rows; their columns vanish, which
// keeps A symmetric); dummy particles take no part in the PPE.
#include "mps/core/params.hpp"
#include "mps/core/particle_set.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/operators/scheme_constants.hpp"
#include "mps/ppe/csr_matrix.hpp"

namespace mps::ppe {

template <int D>
class PressureSystem {
 public:
  explicit PressureSystem(exec::Backend b)
      : matrix_(b), rhs_(b), inv_diag_(b), counts_(b), backend_(b) {}

  void assemble(ParticleView<D> p, NeighborList nl, const SolverParams& s, const SchemeConstants& c,
                Real dt);

  const CsrMatrix& matrix() const { return matrix_; }
  exec::View<const Real> rhs() const { return rhs_.cview(); }
  exec::View<const Real> inv_diag() const { return inv_diag_.cview(); }

 private:
  CsrMatrix matrix_;
  exec::Buffer<Real> rhs_, inv_diag_;
  exec::Buffer<Index> counts_;
  exec::Backend backend_;
};

}  // namespace mps::ppe
