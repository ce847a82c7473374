// The PPE: assembled matrix properties and PCG against Eigen's ConjugateGradient.
#include <gtest/gtest.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <cmath>
#include <map>
#include <random>

#include "../support/ppe_tank.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/operators/operators.hpp"
#include "mps/ppe/pcg.hpp"
#include "mps/ppe/pressure_system.hpp"
#include "mps/setup/particle_builder.hpp"

namespace mps {
namespace {

struct Fixture : test::PpeTank {
  explicit Fixture(SourceTerm st) : PpeTank(st) {}

  Eigen::SparseMatrix<double> eigen_matrix() const {
    const auto& m = sys.matrix();
    std::vector<Eigen::Triplet<double>> t;
    for (std::size_t i = 0; i < m.rows; ++i)
      for (Offset k = m.row_ptr.data()[i]; k < m.row_ptr.data()[i + 1]; ++k)
        t.emplace_back(static_cast<int>(i), m.col.data()[k], m.val.data()[k]);
    Eigen::SparseMatrix<double> a(static_cast<int>(m.rows), static_cast<int>(m.rows));
    a.setFromTriplets(t.begin(), t.end());
    return a;
  }
};

TEST(Ppe, MatrixIsSymmetricWithIdentityDirichletRows) {
  Fixture f(SourceTerm::kondo_koshizuka2011);
  const auto a = f.eigen_matrix();
  const Eigen::SparseMatrix<double> diff = a - Eigen::SparseMatrix<double>(a.transpose());
  EXPECT_LT(diff.norm(), 1e-12 * a.norm());
  int dirichlet = 0, unknown = 0;
  for (std::size_t i = 0; i < f.p.size(); ++i) {
    const bool fixed = f.p.kind.data()[i] == kind_code(Kind::dummy) || f.p.surface.data()[i];
    if (fixed) {
      EXPECT_EQ(a.col(static_cast<int>(i)).nonZeros(), 1);
      EXPECT_EQ(a.coeff(static_cast<int>(i), static_cast<int>(i)), 1.0);
      EXPECT_EQ(f.sys.rhs()[i], 0.0);
      ++dirichlet;
    } else {
      // weakly diagonally dominant, strictly by the compressibility term
      const double diag = a.coeff(static_cast<int>(i), static_cast<int>(i));
      double off = 0;
      for (Eigen::SparseMatrix<double>::InnerIterator it(a, static_cast<int>(i)); it; ++it)
        if (it.row() != static_cast<int>(i)) off += std::fabs(it.value());
      EXPECT_GT(diag, off);
      ++unknown;
    }
  }
  EXPECT_GT(dirichlet, 0);
  EXPECT_GT(unknown, 300);
}

TEST(Ppe, PcgMatchesEigenConjugateGradient) {
  for (SourceTerm st : {SourceTerm::standard, SourceTerm::kondo_koshizuka2011}) {
    Fixture f(st);
    const auto a = f.eigen_matrix();
    const std::size_t n = f.p.size();
    Eigen::VectorXd b(static_cast<int>(n));
    for (std::size_t i = 0; i < n; ++i) b[static_cast<int>(i)] = f.sys.rhs()[i];
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(1e-12);
    cg.setMaxIterations(5000);
    cg.compute(a);
    const Eigen::VectorXd ref = cg.solve(b);
    ASSERT_EQ(cg.info(), Eigen::Success);

    exec::Buffer<Real> x(exec::Backend::host, n);
    x.fill_zero();
    ppe::PcgSolver pcg(exec::Backend::host);
    ppe::JacobiPreconditioner jacobi{f.sys.inv_diag()};
    ppe::NoPreconditioner none;
    for (const bool with_jacobi : {true, false}) {
      x.fill_zero();
      const auto r =
          with_jacobi ? pcg.solve(f.sys.matrix().view(), f.sys.rhs(), x.view(), jacobi, 1e-12, 5000)
                      : pcg.solve(f.sys.matrix().view(), f.sys.rhs(), x.view(), none, 1e-12, 5000);
      EXPECT_TRUE(r.converged);
      EXPECT_LE(r.relative_residual, 1e-12);
      double err = 0, scale = 0;
      for (std::size_t i = 0; i < n; ++i) {
        err = std::fmax(err, std::fabs(x.data()[i] - ref[static_cast<int>(i)]));
        scale = std::fmax(scale, std::fabs(ref[static_cast<int>(i)]));
      }
      // Both solve to ||r|| <= 1e-12 ||b||; the condition number of this
      // matrix (~1e4) bounds the difference of the solutions by ~1e-8.
      EXPECT_LT(err, 1e-7 * scale);
      // true residual of our solution
      Eigen::VectorXd xe(static_cast<int>(n));
      for (std::size_t i = 0; i < n; ++i) xe[static_cast<int>(i)] = x.data()[i];
      EXPECT_LT((a * xe - b).norm(), 1e-10 * b.norm());
    }
  }
}

TEST(Ppe, WarmStartFromTheSolutionNeedsNoIteration) {
  Fixture f(SourceTerm::standard);
  const std::size_t n = f.p.size();
  exec::Buffer<Real> x(exec::Backend::host, n);
  x.fill_zero();
  ppe::PcgSolver pcg(exec::Backend::host);
  ppe::JacobiPreconditioner jacobi{f.sys.inv_diag()};
  const auto first = pcg.solve(f.sys.matrix().view(), f.sys.rhs(), x.view(), jacobi, 1e-9, 5000);
  ASSERT_TRUE(first.converged);
  EXPECT_GT(first.iterations, 10);
  const auto again = pcg.solve(f.sys.matrix().view(), f.sys.rhs(), x.view(), jacobi, 1e-9, 5000);
  EXPECT_TRUE(again.converged);
  EXPECT_LE(again.iterations, 1);
}

TEST(Ppe, ReportsFailureWhenIterationsRunOut) {
  Fixture f(SourceTerm::standard);
  exec::Buffer<Real> x(exec::Backend::host, f.p.size());
  x.fill_zero();
  ppe::PcgSolver pcg(exec::Backend::host);
  ppe::JacobiPreconditioner jacobi{f.sys.inv_diag()};
  const auto r = pcg.solve(f.sys.matrix().view(), f.sys.rhs(), x.view(), jacobi, 1e-12, 3);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_GT(r.relative_residual, 1e-12);
}

}  // namespace
}  // namespace mps
