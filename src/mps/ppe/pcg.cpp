#include "mps/ppe/pcg.hpp"

#include <cmath>

#include "mps/exec/parallel.hpp"

namespace mps::ppe {

namespace detail {

struct Sum2 {
  Real a = 0, b = 0;
  MPS_HD Sum2 operator+(const Sum2& o) const { return Sum2{a + o.a, b + o.b}; }
};

MPS_HD inline Real row_times(const CsrView& m, std::size_t i, const Real* x) {
  return csr_row_dot(m, i, x);
}

/// ||b||; for b = 0 also x = 0 and the result marked converged (both solves
/// begin so). A free function: nvcc allows no extended lambda in a private
/// member.
Real start_solve(exec::Backend b, std::size_t n, exec::View<const Real> rhs, exec::View<Real> x,
                 SolveResult& result) {
  const Real bnorm = std::sqrt(exec::reduce_sum<Real>(
      b, "pcg_norm_b", n, MPS_LAMBDA(std::size_t i) { return rhs[i] * rhs[i]; }));
  if (bnorm == Real(0)) {
    exec::parallel_for(
        b, "pcg_zero", n, MPS_LAMBDA(std::size_t i) { x[i] = 0; });
    result.converged = true;
  }
  return bnorm;
}

/// What of a preconditioner the fused passes capture: itself if pointwise.
template <class P>
auto pointwise_part(const P& m) {
  if constexpr (P::pointwise)
    return m;
  else
    return NoPreconditioner{};
}

}  // namespace detail

void spmv(exec::Backend b, const CsrView& a, exec::View<const Real> x, exec::View<Real> y) {
  const CsrView m = a;
  exec::parallel_for(
      b, "ppe_spmv", m.rows,
      MPS_LAMBDA(std::size_t i) { y[i] = detail::row_times(m, i, x.data()); });
}

void PcgSolver::resize_work(std::size_t n) {
  r_.resize(n);
  z_.resize(n);
  p_.resize(n);
  q_.resize(n);
}

template <class Preconditioner>
SolveResult PcgSolver::solve(const CsrView& a, exec::View<const Real> rhs, exec::View<Real> x,
                             Preconditioner& precond, Real tolerance, int max_iterations) {
  constexpr bool pointwise = Preconditioner::pointwise;
  const std::size_t n = a.rows;
  SolveResult result;
  resize_work(n);
  const Real bnorm = detail::start_solve(backend_, n, rhs, x, result);
  if (result.converged) return result;
  exec::View<Real> r = r_.view(), z = z_.view(), p = p_.view(), q = q_.view();
  const CsrView m = a;
  const exec::Backend b = backend_;
  // A pointwise preconditioner travels into the passes by value.
  const auto mp = detail::pointwise_part(precond);
  using detail::Sum2;
  Real rz = 0, rr = 0;
  if constexpr (pointwise) {
    const Sum2 s = exec::reduce_sum<Sum2>(
        b, "pcg_init", n, MPS_LAMBDA(std::size_t i) {
          const Real ri = rhs[i] - detail::row_times(m, i, x.data());
          const Real zi = mp.at(i, ri);
          r[i] = ri;
          z[i] = zi;
          p[i] = zi;
          return Sum2{ri * zi, ri * ri};
        });
    rz = s.a;
    rr = s.b;
  } else {
    rr = exec::reduce_sum<Real>(
        b, "pcg_init", n, MPS_LAMBDA(std::size_t i) {
          const Real ri = rhs[i] - detail::row_times(m, i, x.data());
          r[i] = ri;
          return ri * ri;
        });
  }
  result.relative_residual = std::sqrt(rr) / bnorm;
  if (result.relative_residual <= tolerance) {
    result.converged = true;
    return result;
  }
  if constexpr (!pointwise) {
    precond.apply(r, z);
    rz = exec::reduce_sum<Real>(
        b, "pcg_rz", n, MPS_LAMBDA(std::size_t i) {
          p[i] = z[i];
          return r[i] * z[i];
        });
  }
  for (int it = 1; it <= max_iterations; ++it) {
    const Real pq = exec::reduce_sum<Real>(
        b, "pcg_spmv_dot", n, MPS_LAMBDA(std::size_t i) {
          const Real qi = detail::row_times(m, i, p.data());
          q[i] = qi;
          return p[i] * qi;
        });
    if (!(pq > Real(0)) || !(rz > Real(0))) break;  // not SPD or breakdown: unconverged
    const Real alpha = rz / pq;
    Real rz_next = 0;
    if constexpr (pointwise) {
      const Sum2 s = exec::reduce_sum<Sum2>(
          b, "pcg_update", n, MPS_LAMBDA(std::size_t i) {
            x[i] += alpha * p[i];
            const Real ri = r[i] - alpha * q[i];
            const Real zi = mp.at(i, ri);
            r[i] = ri;
            z[i] = zi;
            return Sum2{ri * zi, ri * ri};
          });
      rz_next = s.a;
      rr = s.b;
    } else {
      rr = exec::reduce_sum<Real>(
          b, "pcg_update", n, MPS_LAMBDA(std::size_t i) {
            x[i] += alpha * p[i];
            const Real ri = r[i] - alpha * q[i];
            r[i] = ri;
            return ri * ri;
          });
    }
    result.iterations = it;
    result.relative_residual = std::sqrt(rr) / bnorm;
    if (!std::isfinite(result.relative_residual)) break;
    if (result.relative_residual <= tolerance) {
      result.converged = true;
      break;
    }
    if constexpr (!pointwise) {
      precond.apply(r, z);
      rz_next = exec::reduce_sum<Real>(
          b, "pcg_rz", n, MPS_LAMBDA(std::size_t i) { return r[i] * z[i]; });
    }
    const Real beta = rz_next / rz;
    rz = rz_next;
    exec::parallel_for(
        b, "pcg_direction", n, MPS_LAMBDA(std::size_t i) { p[i] = z[i] + beta * p[i]; });
  }
  return result;
}

template SolveResult PcgSolver::solve(const CsrView&, exec::View<const Real>, exec::View<Real>,
                                      NoPreconditioner&, Real, int);
template SolveResult PcgSolver::solve(const CsrView&, exec::View<const Real>, exec::View<Real>,
                                      JacobiPreconditioner&, Real, int);
template SolveResult PcgSolver::solve(const CsrView&, exec::View<const Real>, exec::View<Real>,
                                      MultigridPreconditioner&, Real, int);

}  // namespace mps::ppe
