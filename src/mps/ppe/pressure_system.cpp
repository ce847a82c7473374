#include "mps/ppe/pressure_system.hpp"

#include <cmath>

#include "mps/exec/algorithms.hpp"
#include "mps/exec/parallel.hpp"
#include "mps/kernels/source_term.hpp"
#include "mps/kernels/weight.hpp"

namespace mps::ppe {

namespace detail {

template <int D>
MPS_HD inline bool is_unknown(const ParticleView<D>& p, std::size_t i) {
  return !p.is_dummy(i) && p.surface[i] == 0;
}

}  // namespace detail

template <int D>
void PressureSystem<D>::assemble(ParticleView<D> p, NeighborList nl, const SolverParams& s,
                                 const SchemeConstants& c, Real dt) {
  const exec::Backend b = backend_;
  const std::size_t n = p.n;
  const Real re = c.re_laplacian;
  const Real re2 = re * re;
  counts_.resize(n);
  exec::View<Index> count = counts_.view();
  exec::parallel_for(
      b, "ppe_count", n, MPS_LAMBDA(std::size_t i) {
        Index k = 1;
        if (detail::is_unknown(p, i)) {
          const Vec<D> xi = p.pos[i];
          for (Offset q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q) {
            const Index j = nl.index[q];
            if (detail::is_unknown(p, static_cast<std::size_t>(j)) &&
                kernels::within(norm2(p.pos[j] - xi), re2))
              ++k;
          }
        }
        count[i] = k;
      });
  matrix_.rows = n;
  matrix_.row_ptr.resize(n + 1);
  const Offset nnz =
      exec::exclusive_scan_counts(b, "ppe_scan", counts_.cview(), matrix_.row_ptr.view());
  matrix_.col.resize(static_cast<std::size_t>(nnz));
  matrix_.val.resize(static_cast<std::size_t>(nnz));
  rhs_.resize(n);
  inv_diag_.resize(n);

  const exec::View<const Offset> row = matrix_.row_ptr.cview();
  const exec::View<Index> col = matrix_.col.view();
  const exec::View<Real> val = matrix_.val.view();
  const exec::View<Real> rhs = rhs_.view();
  const exec::View<Real> inv_diag = inv_diag_.view();
  const Real coef = c.laplacian_coefficient / s.density;
  const Real compress = s.compressibility / (dt * dt);
  const Real n0 = c.n0_pnd;
  const kernels::SourceTermCoefficients src =
      s.source_term == SourceTerm::kondo_koshizuka2011
          ? kernels::kondo_koshizuka2011_source(s.kk_beta, s.kk_gamma)
          : kernels::standard_source(s.relaxation);
  exec::parallel_for(
      b, "ppe_fill", n, MPS_LAMBDA(std::size_t i) {
        const Offset start = row[i];
        col[start] = static_cast<Index>(i);
        if (!detail::is_unknown(p, i)) {
          val[start] = 1;
          rhs[i] = 0;
          inv_diag[i] = 1;
          return;
        }
        const Vec<D> xi = p.pos[i];
        Real diag = compress;
        Offset k = start + 1;
        for (Offset q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q) {
          const Index j = nl.index[q];
          if (p.is_dummy(static_cast<std::size_t>(j))) continue;
          // The same test as ppe_count: a row holds exactly the columns counted.
          const Real r2 = norm2(p.pos[j] - xi);
          if (!kernels::within(r2, re2)) continue;
          const Real w = re / std::sqrt(r2) - Real(1);
          const Real a = coef * w;
          diag += a;
          if (p.surface[j] == 0) {
            col[k] = j;
            val[k] = -a;
            ++k;
          }
        }
        val[start] = diag;
        inv_diag[i] = Real(1) / diag;
        rhs[i] = kernels::source_term(src, p.pnd[i], p.pnd_k[i], p.pnd_km1[i], n0, dt);
      });
}

template class PressureSystem<2>;
template class PressureSystem<3>;

}  // namespace mps::ppe
