#pragma once
// The preconditioners PcgSolver::solve is instantiated with. A pointwise one
// (z_i from r_i alone) is applied inside the CG's own passes; any other is
// a pass of its own, apply(r, z), between them.
#include "mps/exec/buffer.hpp"

namespace mps::ppe {

struct NoPreconditioner {
  static constexpr bool pointwise = true;
  MPS_HD Real at(std::size_t, Real r) const { return r; }
};

/// z_i = r_i / A_ii.
struct JacobiPreconditioner {
  static constexpr bool pointwise = true;
  exec::View<const Real> inv_diag;
  MPS_HD Real at(std::size_t i, Real r) const { return inv_diag[i] * r; }
};

}  // namespace mps::ppe
