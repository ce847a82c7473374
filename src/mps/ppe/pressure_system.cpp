#include "mps/ppe/pressure_system.hpp"

#include <cmath>
#include <stdexcept>

#include "mps/exec/algorithms.hpp"
#include "mps/exec/parallel.hpp"
#include "mps/kernels/divergence.hpp"
#include "mps/kernels/pnd_rate.hpp"
#include "mps/kernels/ppe_coefficients.hpp"
#include "mps/kernels/source_term.hpp"
#include "mps/neighbor/neighbor_loop.hpp"

namespace mps::ppe {

template <int D>
void PressureSystem<D>::assemble(ParticleView<D> p, NeighborList nl, const SolverParams& s,
                                 const SchemeConstants& c, Real dt,
                                 exec::View<const Real> dirichlet) {
  const exec::Backend b = backend_;
  const std::size_t n = p.n;
  const kernels::LaplacianPair pair{c.re_laplacian};
  const Real re2 = pair.radius2();
  counts_.resize(n);
  exec::View<Index> count = counts_.view();
  exec::parallel_for(
      b, "ppe_count", n, MPS_LAMBDA(std::size_t i) {
        kernels::PpeRowCount row;
        if (kernels::is_ppe_unknown(p, i))
          for_each_neighbor(p, nl, i, re2, kernels::PpeUnknownNeighbor{}, row);
        count[i] = row.entries;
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
  const bool divergence_source = s.source_term == SourceTerm::tanaka_masunaga2010;
  // khayyer_gotoh2009/2011: Dn*/Dt at r*, u* on the PND's pairs; 2011 adds
  // the error-compensating terms from n^k and Dn^k/Dt (p.pnd_rate_k).
  const bool rate_source = s.source_term == SourceTerm::khayyer_gotoh2009 ||
                           s.source_term == SourceTerm::khayyer_gotoh2011;
  const bool error_compensating = s.source_term == SourceTerm::khayyer_gotoh2011;
  if (error_compensating && p.pnd_rate_k.size() < n)
    throw std::logic_error(
        "khayyer_gotoh2011: the particle set does not track Dn/Dt (ParticleSet::track_pnd_rate)");
  const Real re_rate = c.re_pnd;
  const Real re_rate2 = re_rate * re_rate;
  const Real dt_ref = s.relaxation_dt_ref();
  const Real tm_gamma =
      kernels::in_physical_time(kernels::SourceTermCoefficients{0, 0, s.tm_gamma}, dt, dt_ref)
          .c_disp;
  const Real re_div = c.re_gradient;
  const Real re_div2 = re_div * re_div;
  const Real n0_div = c.n0_gradient;
  const kernels::SourceTermCoefficients src =
      kernels::in_physical_time(s.source_term == SourceTerm::kondo_koshizuka2011
                                    ? kernels::kondo_koshizuka2011_source(s.kk_beta, s.kk_gamma)
                                    : kernels::standard_source(s.relaxation),
                                dt, dt_ref);
  exec::parallel_for(
      b, "ppe_fill", n, MPS_LAMBDA(std::size_t i) {
        const Offset start = row[i];
        col[start] = static_cast<Index>(i);
        if (!kernels::is_ppe_unknown(p, i)) {
          val[start] = 1;
          rhs[i] = dirichlet.size() != 0 ? dirichlet[i] : Real(0);
          inv_diag[i] = 1;
          return;
        }
        // The same pairs as ppe_count, dummies aside: a row holds exactly the
        // columns counted.
        kernels::PpeRowFill fill{pair, coef, p.surface, col, val, start + 1, compress, dirichlet};
        for_each_neighbor(p, nl, i, re2, NonDummyNeighbor{}, fill);
        val[start] = fill.diagonal;
        inv_diag[i] = Real(1) / fill.diagonal;
        if (divergence_source) {
          kernels::DivergenceSum<D> div{re_div, p.vel, p.vel[i]};
          for_each_neighbor(p, nl, i, re_div2, AnyNeighbor{}, div);
          rhs[i] = fill.known + kernels::tanaka_masunaga2010_source(div.divergence(n0_div),
                                                                    p.pnd_k[i], n0, dt, tm_gamma);
        } else if (rate_source) {
          kernels::PndRateSum<D> rate{re_rate, p.vel, p.vel[i]};
          for_each_neighbor(p, nl, i, re_rate2, AnyNeighbor{}, rate);
          rhs[i] = fill.known + (error_compensating
                                     ? kernels::khayyer_gotoh2011_source(rate.rate, p.pnd_rate_k[i],
                                                                         p.pnd_k[i], n0, dt)
                                     : kernels::khayyer_gotoh2009_source(rate.rate, n0, dt));
        } else {
          rhs[i] =
              fill.known + kernels::source_term(src, p.pnd[i], p.pnd_k[i], p.pnd_km1[i], n0, dt);
        }
      });
}

template <int D>
void PressureSystem<D>::fold_images(exec::View<const Index> source) {
  const std::size_t n = matrix_.rows;
  const exec::View<const Offset> row = matrix_.row_ptr.cview();
  const exec::View<Index> col = matrix_.col.view();
  const exec::View<Real> val = matrix_.val.view();
  const exec::View<Real> inv_diag = inv_diag_.view();
  exec::parallel_for(
      backend_, "ppe_fold_images", n, MPS_LAMBDA(std::size_t i) {
        const Offset start = row[i];
        bool folded = false;
        for (Offset k = start + 1; k < row[i + 1]; ++k) {
          if (static_cast<std::size_t>(col[k]) < n) continue;
          col[k] = source[static_cast<std::size_t>(col[k]) - n];
          if (static_cast<std::size_t>(col[k]) != i) continue;
          val[start] += val[k];  // p of its own image is its own p
          val[k] = 0;
          folded = true;
        }
        if (folded) inv_diag[i] = Real(1) / val[start];
      });
}

template class PressureSystem<2>;
template class PressureSystem<3>;

}  // namespace mps::ppe
