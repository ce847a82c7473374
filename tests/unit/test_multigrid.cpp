// The multigrid preconditioner of the PPE: Galerkin operators, a symmetric
// positive definite V-cycle, the same solution as Jacobi-PCG and Eigen, far
// fewer iterations than Jacobi, determinism, and the solver's use of it; on
// every backend the build has (tests/support/backends.hpp). The tanks are
// built on the host; the hierarchy is set up and applied on the backend
// under test from copies of the host matrix and cells.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "../support/backends.hpp"
#include "../support/eigen_csr.hpp"
#include "../support/on_backend.hpp"
#include "../support/tank.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/operators/operators.hpp"
#include "mps/ppe/aggregation_grid.hpp"
#include "mps/ppe/multigrid.hpp"
#include "mps/ppe/pcg.hpp"
#include "mps/ppe/pressure_system.hpp"
#include "mps/setup/particle_builder.hpp"
#include "mps/time/solver.hpp"

namespace mps {
namespace {

constexpr exec::Backend kHost = exec::Backend::host;

/// An assembled PPE of water at rest in a tank, the particles jittered so
/// that the source term is not trivial, and the aggregation cells.
template <int D>
struct Tank {
  SolverParams s;
  SchemeConstants c;
  ParticleSet<D> p{kHost};
  NeighborSearch<D> nb{kHost};
  ppe::PressureSystem<D> sys{kHost};
  exec::Buffer<ppe::CellCoord> coords{kHost};
  int dims[3] = {1, 1, 1};
  Real dt = 5e-4;

  /// search_factor > 1 searches neighbours beyond the largest radius, as
  /// surface tension does (3.2 l0 against re_laplacian = 2.1 l0 in 3D).
  Tank(const Point3& water, const Point3& tank, Real l0, Real search_factor = 1) {
    s.dimension = D;
    s.particle_spacing = l0;
    s.re_laplacian = D == 3 ? 2.1 : 3.1;  // the case schema's defaults
    p = build_particles<D>(test::water_in_tank(water, tank), s);
    c = make_scheme_constants(s);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.03, 0.03);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind.data()[i] == kind_code(Kind::fluid))
        for (int d = 0; d < D; ++d) p.pos.data()[i][d] += u(rng) * l0;
    nb.update(p, c.re_max * search_factor, true);
    ParticleView<D> v = p.view();
    ops::compute_pnd<D>(kHost, v, nb.list(), c.re_pnd, v.pnd);
    for (std::size_t i = 0; i < p.size(); ++i) {
      v.pnd_k[i] = v.pnd[i] * 0.999;
      v.pnd_km1[i] = v.pnd[i] * 0.998;
    }
    ops::detect_free_surface<D>(kHost, v, nb.list(), s, c);
    sys.assemble(v, nb.list(), s, c, dt);
    ppe::aggregation_cells<D>(kHost, nb.grid(), c.re_max * search_factor, c.re_laplacian,
                              p.pos.cview(), coords, dims);
  }

  std::size_t rows() const { return sys.matrix().rows; }
  ppe::CsrView a() const { return sys.matrix().view(); }
};

/// A tank's matrix, b, inverse diagonal and aggregation cells copied into backend b.
struct TankOn {
  test::CsrOn matrix;
  exec::Buffer<Real> rhs, inv_diag;
  exec::Buffer<ppe::CellCoord> coords;
  template <int D>
  TankOn(exec::Backend b, const Tank<D>& t) : matrix(b, t.a()), rhs(b), inv_diag(b), coords(b) {
    test::copy_view(rhs, t.sys.rhs());
    test::copy_view(inv_diag, t.sys.inv_diag());
    test::copy_view(coords, t.coords.cview());
  }
  ppe::CsrView a() const { return matrix.view(); }
};

Tank<2> small_2d() {
  return Tank<2>({0.3, 0.2, 0}, {0.3, 0.3, 0}, 0.01);
}
Tank<3> small_3d() {
  return Tank<3>({0.1, 0.08, 0.06}, {0.12, 0.12, 0.06}, 0.01);
}
/// About 12,000 unknowns: big enough for four levels.
Tank<3> mid_3d() {
  return Tank<3>({0.2, 0.15, 0.1}, {0.3, 0.2, 0.1}, 0.005);
}

std::vector<double> random_vector(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<double> v(n);
  for (double& x : v) x = g(rng);
  return v;
}

std::vector<double> apply_cycle(exec::Backend b, ppe::MultigridPreconditioner& mg,
                                const std::vector<double>& r) {
  exec::Buffer<Real> rb(b), zb(b, r.size());
  exec::assign_from_host(rb, r);
  mg.apply(rb.cview(), zb.view());
  return exec::to_host_vector(zb);
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

class Multigrid : public test::BackendTest {};

TEST_P(Multigrid, CoarseOperatorsAreGalerkinProducts) {
  Tank<3> t = small_3d();
  const TankOn on(backend(), t);
  ppe::MultigridOptions o;
  o.coarsest_rows = 8;  // several levels even on this small tank
  ppe::MultigridPreconditioner mg(backend(), o);
  ASSERT_TRUE(mg.setup(on.a(), on.coords.cview(), t.dims));
  ASSERT_GE(mg.levels().size(), 3u);
  for (std::size_t l = 0; l + 1 < mg.levels().size(); ++l) {
    const Eigen::SparseMatrix<double> a = test::to_eigen(mg.matrix(l));
    const Eigen::SparseMatrix<double> ac = test::to_eigen(mg.matrix(l + 1));
    const std::vector<Index> agg = test::host_copy(mg.aggregates(l));
    const std::vector<Offset> row_ptr = test::host_copy(mg.matrix(l).row_ptr);
    std::vector<Eigen::Triplet<double>> pt;
    for (std::size_t i = 0; i < agg.size(); ++i)
      if (agg[i] >= 0) pt.emplace_back(static_cast<int>(i), agg[i], 1.0);
    Eigen::SparseMatrix<double> p(a.rows(), ac.rows());
    p.setFromTriplets(pt.begin(), pt.end());
    const Eigen::SparseMatrix<double> galerkin = p.transpose() * a * p;
    // Same sums in another order: round-off only.
    EXPECT_LT((galerkin - ac).norm(), 1e-13 * ac.norm()) << "level " << l;
    // Every aggregate is non-empty, and every coupled row is in one.
    Eigen::VectorXd members = Eigen::VectorXd::Ones(a.rows()).transpose() * p;
    EXPECT_GT(members.minCoeff(), 0.5) << "level " << l;
    for (std::size_t i = 0; i < agg.size(); ++i) {
      const bool coupled = row_ptr[i + 1] - row_ptr[i] > 1;
      EXPECT_EQ(agg[i] >= 0, coupled) << "level " << l << " row " << i;
    }
  }
}

// (M^-1 x, y) = (x, M^-1 y) to round-off, and M^-1 is positive definite
// (checked by a Cholesky factorisation of the dense M^-1, column by column
// from unit vectors), with 3 and more levels, V- and W-cycles and both
// coarsest solvers.
TEST_P(Multigrid, VcycleIsSymmetricPositiveDefinite) {
  const exec::Backend be = backend();
  Tank<2> t = small_2d();
  const TankOn on(be, t);
  const std::size_t n = t.rows();
  for (const std::size_t dense_limit : {std::size_t(2048), std::size_t(0)}) {
    for (const int sweeps : {1, 2}) {
      ppe::MultigridOptions o;  // the defaults but for the level count, sweeps and coarsest
      o.coarsest_rows = 16;
      o.dense_limit = dense_limit;
      o.sweeps = sweeps;
      o.coarse_cycles = sweeps;  // V-cycle once, W-cycle once
      ppe::MultigridPreconditioner mg(be, o);
      ASSERT_TRUE(mg.setup(on.a(), on.coords.cview(), t.dims));
      ASSERT_GE(mg.levels().size(), 3u);
      for (unsigned seed = 1; seed <= 3; ++seed) {
        const std::vector<double> x = random_vector(n, seed), y = random_vector(n, 100 + seed);
        const std::vector<double> mx = apply_cycle(be, mg, x), my = apply_cycle(be, mg, y);
        const double a = dot(mx, y), b = dot(x, my);
        EXPECT_LT(std::fabs(a - b), 1e-12 * std::sqrt(dot(mx, mx) * dot(y, y)))
            << "sweeps " << sweeps << " dense_limit " << dense_limit;
        EXPECT_GT(dot(x, mx), 0);
      }
      Eigen::MatrixXd m(static_cast<int>(n), static_cast<int>(n));
      std::vector<double> e(n, 0.0);
      for (std::size_t j = 0; j < n; ++j) {
        e[j] = 1;
        const std::vector<double> col = apply_cycle(be, mg, e);
        e[j] = 0;
        for (std::size_t i = 0; i < n; ++i) m(static_cast<int>(i), static_cast<int>(j)) = col[i];
      }
      EXPECT_LT((m - m.transpose()).norm(), 1e-12 * m.norm());
      const Eigen::MatrixXd sym = 0.5 * (m + m.transpose());
      EXPECT_EQ(sym.llt().info(), Eigen::Success) << "M^-1 is not positive definite";
    }
  }
}

// Multigrid-PCG, Jacobi-PCG and Eigen's CG solve to ||r|| <= 1e-12 ||b||; as
// in test_ppe, the condition number of the PPE (~1e4 on these tanks) bounds
// the difference of the solutions by ~1e-8 of their size, on either
// backend (their round-off is far below that).
template <int D>
void expect_same_solution(exec::Backend be, Tank<D>& t, ppe::MultigridOptions o = {}) {
  const std::size_t n = t.rows();
  const Eigen::SparseMatrix<double> a = test::to_eigen(t.a());
  Eigen::VectorXd b(static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i) b[static_cast<int>(i)] = t.sys.rhs()[i];
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(1e-12);
  cg.setMaxIterations(10000);
  cg.compute(a);
  const Eigen::VectorXd ref = cg.solve(b);
  ASSERT_EQ(cg.info(), Eigen::Success);

  const TankOn on(be, t);
  ppe::MultigridPreconditioner mg(be, o);
  ASSERT_TRUE(mg.setup(on.a(), on.coords.cview(), t.dims));
  ppe::PcgSolver pcg(be);
  exec::Buffer<Real> x_mg_b(be, n), x_jacobi_b(be, n);
  x_mg_b.fill_zero();
  x_jacobi_b.fill_zero();
  const auto r_mg = pcg.solve(on.a(), on.rhs.cview(), x_mg_b.view(), mg, 1e-12, 5000);
  ppe::JacobiPreconditioner jacobi{on.inv_diag.cview()};
  const auto r_j = pcg.solve(on.a(), on.rhs.cview(), x_jacobi_b.view(), jacobi, 1e-12, 5000);
  ASSERT_TRUE(r_mg.converged);
  ASSERT_TRUE(r_j.converged);
  exec::Buffer<Real> x_mg(kHost), x_jacobi(kHost);
  exec::deep_copy(x_mg, x_mg_b);
  exec::deep_copy(x_jacobi, x_jacobi_b);
  double err_ref = 0, err_jacobi = 0, scale = 0;
  Eigen::VectorXd xe(static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i) {
    err_ref = std::fmax(err_ref, std::fabs(x_mg.data()[i] - ref[static_cast<int>(i)]));
    err_jacobi = std::fmax(err_jacobi, std::fabs(x_mg.data()[i] - x_jacobi.data()[i]));
    scale = std::fmax(scale, std::fabs(ref[static_cast<int>(i)]));
    xe[static_cast<int>(i)] = x_mg.data()[i];
  }
  EXPECT_GT(scale, 0);
  EXPECT_LT(err_ref, 1e-7 * scale);
  EXPECT_LT(err_jacobi, 1e-7 * scale);
  EXPECT_LT((a * xe - b).norm(), 1e-10 * b.norm());  // the true residual, not the recurrence
}

TEST_P(Multigrid, PcgMatchesJacobiPcgAndEigen2d) {
  Tank<2> t = small_2d();
  expect_same_solution(backend(), t);
}

TEST_P(Multigrid, PcgMatchesJacobiPcgAndEigen3d) {
  Tank<3> t = small_3d();
  expect_same_solution(backend(), t);
}

ppe::MultigridOptions single_cycle() {
  ppe::MultigridOptions o;
  o.precision = ppe::CyclePrecision::single_precision;
  return o;
}

// The float cycle changes the preconditioner, not the system: CG around it
// reaches the same 1e-12 in double, so the same bounds hold.
TEST_P(Multigrid, SingleCyclePcgMatchesJacobiPcgAndEigen2d) {
  Tank<2> t = small_2d();
  expect_same_solution(backend(), t, single_cycle());
}

TEST_P(Multigrid, SingleCyclePcgMatchesJacobiPcgAndEigen3d) {
  Tank<3> t = small_3d();
  expect_same_solution(backend(), t, single_cycle());
}

// The float cycle is the double one to float round-off: each level adds
// the rounding of its matrix values and of a few passes (relative 6e-8
// each), amplified by no more than the cycle's own contraction; measured
// 4e-8 of |z| on the mid-size tank, bounded here by 1e-5 (an error in an index
// or a scale moves it by O(1)). It is symmetric and positive definite to
// the same order, which is what CG needs of it.
TEST_P(Multigrid, SingleCycleIsTheDoubleCycleToFloatRoundOff) {
  const exec::Backend be = backend();
  Tank<3> t = mid_3d();
  const TankOn on(be, t);
  const std::size_t n = t.rows();
  ppe::MultigridPreconditioner mg_double(be), mg_single(be, single_cycle());
  ASSERT_TRUE(mg_double.setup(on.a(), on.coords.cview(), t.dims));
  ASSERT_TRUE(mg_single.setup(on.a(), on.coords.cview(), t.dims));
  ASSERT_EQ(mg_double.levels().size(), mg_single.levels().size());
  ASSERT_GE(mg_single.levels().size(), 3u);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const std::vector<double> x = random_vector(n, seed), y = random_vector(n, 100 + seed);
    const std::vector<double> zd = apply_cycle(be, mg_double, x);
    const std::vector<double> zs = apply_cycle(be, mg_single, x);
    double diff = 0;
    for (std::size_t i = 0; i < n; ++i) diff += (zs[i] - zd[i]) * (zs[i] - zd[i]);
    const double rel = std::sqrt(diff / dot(zd, zd));
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", rel);
    RecordProperty("relative_difference", text);
    EXPECT_LT(rel, 1e-5) << "seed " << seed;
    EXPECT_GT(rel, 0) << "the single cycle computed in double";
    const std::vector<double> my = apply_cycle(be, mg_single, y);
    EXPECT_LT(std::fabs(dot(zs, y) - dot(x, my)), 1e-5 * std::sqrt(dot(zs, zs) * dot(y, y)));
    EXPECT_GT(dot(x, zs), 0);
  }
}

// The float cycle costs CG no more than one extra iteration to 1e-8 (the
// default tolerance) on the mid-size tank.
TEST_P(Multigrid, SingleCycleTakesTheDoubleCyclesIterations) {
  const exec::Backend be = backend();
  Tank<3> t = mid_3d();
  const TankOn on(be, t);
  const std::size_t n = t.rows();
  std::vector<int> iterations;
  for (const ppe::MultigridOptions& o : {ppe::MultigridOptions{}, single_cycle()}) {
    ppe::MultigridPreconditioner mg(be, o);
    ASSERT_TRUE(mg.setup(on.a(), on.coords.cview(), t.dims));
    ppe::PcgSolver pcg(be);
    exec::Buffer<Real> x(be, n);
    x.fill_zero();
    const auto r = pcg.solve(on.a(), on.rhs.cview(), x.view(), mg, 1e-8, 5000);
    ASSERT_TRUE(r.converged);
    iterations.push_back(r.iterations);
  }
  EXPECT_LE(iterations[1], iterations[0] + 1)
      << "double " << iterations[0] << ", single " << iterations[1];
}

// A search radius above the Laplacian's: the aggregation cells are rescaled
// to the Laplacian radius (not left at the coarser search cells), and the
// adjacency contract still holds.
TEST_P(Multigrid, SearchGridRescaledToTheLaplacianRadius) {
  Tank<3> t({0.1, 0.08, 0.06}, {0.12, 0.12, 0.06}, 0.01, 1.6);
  const CellGrid<3> g = ppe::aggregation_grid(t.nb.grid(), t.c.re_max * 1.6, t.c.re_laplacian);
  EXPECT_GE(g.h, t.c.re_laplacian);
  EXPECT_LT(g.h, 1.01 * t.nb.grid().h / 1.6);
  expect_same_solution(backend(), t);
}

// Jacobi-PCG needs at least this many times the multigrid-PCG iterations on
// the mid-size tank. Measured 140 against 15 (9.3x) with the default W-cycle;
// the plain V-cycle without scaling gives 26 (5.4x) and fails.
constexpr int kIterationFactor = 6;

TEST_P(Multigrid, FarFewerIterationsThanJacobiOnMidSize3dTank) {
  const exec::Backend be = backend();
  Tank<3> t = mid_3d();
  const TankOn on(be, t);
  const std::size_t n = t.rows();
  ppe::MultigridPreconditioner mg(be);
  ASSERT_TRUE(mg.setup(on.a(), on.coords.cview(), t.dims));
  EXPECT_GE(mg.levels().size(), 3u);
  ppe::PcgSolver pcg(be);
  exec::Buffer<Real> x(be, n);
  x.fill_zero();
  const auto r_mg = pcg.solve(on.a(), on.rhs.cview(), x.view(), mg, 1e-8, 5000);
  x.fill_zero();
  ppe::JacobiPreconditioner jacobi{on.inv_diag.cview()};
  const auto r_j = pcg.solve(on.a(), on.rhs.cview(), x.view(), jacobi, 1e-8, 5000);
  ASSERT_TRUE(r_mg.converged);
  ASSERT_TRUE(r_j.converged);
  RecordProperty("jacobi_iterations", r_j.iterations);
  RecordProperty("multigrid_iterations", r_mg.iterations);
  EXPECT_LE(kIterationFactor * r_mg.iterations, r_j.iterations)
      << "multigrid " << r_mg.iterations << ", Jacobi " << r_j.iterations;
}

// On CUDA too: exec's reductions use a fixed grid and no atomics.
TEST_P(Multigrid, RepeatedSolvesAreBitIdentical) {
  const exec::Backend be = backend();
  Tank<3> t = small_3d();
  const TankOn on(be, t);
  const std::size_t n = t.rows();
  std::vector<Real> first;
  for (int run = 0; run < 2; ++run) {
    ppe::MultigridPreconditioner mg(be);
    ASSERT_TRUE(mg.setup(on.a(), on.coords.cview(), t.dims));
    ppe::PcgSolver pcg(be);
    exec::Buffer<Real> x(be, n);
    x.fill_zero();
    ASSERT_TRUE(pcg.solve(on.a(), on.rhs.cview(), x.view(), mg, 1e-10, 5000).converged);
    const std::vector<Real> v = exec::to_host_vector(x);
    if (run == 0)
      first = v;
    else
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(first[i], v[i]) << "row " << i;
  }
}

TEST_P(Multigrid, RefusesCellsThatBreakTheAdjacencyContract) {
  const exec::Backend be = backend();
  Tank<2> t = small_2d();
  const TankOn on(be, t);
  // Every row in its own cell along x, far apart: coupled rows are no
  // longer in adjacent cells.
  std::vector<ppe::CellCoord> far(t.rows());
  for (std::size_t i = 0; i < far.size(); ++i)
    far[i] = ppe::CellCoord{{3 * static_cast<int>(i), 0, 0}};
  exec::Buffer<ppe::CellCoord> coords(be);
  exec::assign_from_host(coords, far);
  const int dims[3] = {3 * static_cast<int>(far.size()), 1, 1};
  ppe::MultigridPreconditioner mg(be);
  EXPECT_FALSE(mg.setup(on.a(), coords.cview(), dims));
  EXPECT_FALSE(mg.ready());
}

// The solver with ppe.preconditioner = multigrid: the same steps as with
// Jacobi, to the PPE tolerance; the whole step on the backend under test.
TEST_P(Multigrid, SolverStepsMatchJacobi) {
  SolverParams s;
  s.dimension = 2;
  s.particle_spacing = 0.01;
  const Geometry g = test::water_in_tank({0.2, 0.2, 0}, {0.4, 0.3, 0});
  std::vector<std::vector<Real>> pressure;
  for (const Preconditioner pc : {Preconditioner::jacobi, Preconditioner::multigrid}) {
    s.preconditioner = pc;
    const ParticleSet<2> built = build_particles<2>(g, s);
    ParticleSet<2> on(backend());
    on.copy_from(built);
    Solver<2> solver(s, on, 0.0, 0);
    solver.initialize(true);
    for (int k = 0; k < 5; ++k) {
      const StepReport r = solver.step();
      ASSERT_TRUE(r.ppe_converged);
      ASSERT_GT(r.ppe_iterations, 0);
    }
    // Back to the original particle order, by id.
    ParticleSet<2> p(kHost);
    p.copy_from(on);
    std::vector<Real> by_id(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      by_id[static_cast<std::size_t>(p.id.data()[i])] = p.pressure.data()[i];
    pressure.push_back(by_id);
  }
  ASSERT_EQ(pressure[0].size(), pressure[1].size());
  double err = 0, scale = 0;
  for (std::size_t i = 0; i < pressure[0].size(); ++i) {
    err = std::fmax(err, std::fabs(pressure[0][i] - pressure[1][i]));
    scale = std::fmax(scale, std::fabs(pressure[0][i]));
  }
  EXPECT_GT(scale, 0);
  // Five steps, each solved to 1e-8 (the default tolerance), the positions
  // feeding back into the next matrix: differences of order 1e-6 at most.
  EXPECT_LT(err, 1e-5 * scale);
}

// The coarsest level applied as one dense product with the inverse (what
// CUDA does, CoarsestSolve::device_inverse) is the triangular solves' cycle
// to round-off: the inverse is formed from the same factor, and the two
// differ by rounding of order n eps cond(A_c) in the coarse correction (3e-17
// of the largest entry measured on the host; 1e-12 leaves room for the
// device's FMAs, and a wrong index in the product moves it by O(1)). PCG then
// takes the same iterations, give or take one.
TEST_P(Multigrid, CoarsestInverseMatchesTheTriangularSolves) {
  const exec::Backend be = backend();
  Tank<3> t = small_3d();
  const TankOn on(be, t);
  const std::size_t n = t.rows();
  std::vector<std::vector<double>> z;
  std::vector<int> iterations;
  for (const ppe::CoarsestSolve cs :
       {ppe::CoarsestSolve::triangular_host, ppe::CoarsestSolve::device_inverse}) {
    ppe::MultigridOptions o;
    o.coarsest_rows = 64;
    o.coarsest_solve = cs;
    ppe::MultigridPreconditioner mg(be, o);
    ASSERT_TRUE(mg.setup(on.a(), on.coords.cview(), t.dims));
    ASSERT_GE(mg.levels().size(), 2u);
    z.push_back(apply_cycle(be, mg, random_vector(n, 5)));
    ppe::PcgSolver pcg(be);
    exec::Buffer<Real> x(be, n);
    x.fill_zero();
    const auto r = pcg.solve(on.a(), on.rhs.cview(), x.view(), mg, 1e-10, 5000);
    ASSERT_TRUE(r.converged);
    iterations.push_back(r.iterations);
  }
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    diff = std::fmax(diff, std::fabs(z[0][i] - z[1][i]));
    scale = std::fmax(scale, std::fabs(z[0][i]));
  }
  EXPECT_GT(scale, 0);
  EXPECT_LT(diff, 1e-12 * scale);
  EXPECT_LE(std::abs(iterations[0] - iterations[1]), 1);
}

// The buffers of a step are grow-only: once warm, steps of a tank at rest
// allocate nothing on the backend (before, each reordering allocated and
// freed nine particle fields; on CUDA each free waits for the device).
TEST_P(Multigrid, WarmSolverStepsAllocateNoBuffers) {
  SolverParams s;
  s.dimension = 2;
  s.particle_spacing = 0.01;
  s.preconditioner = Preconditioner::multigrid;
  const ParticleSet<2> built =
      build_particles<2>(test::water_in_tank({0.2, 0.2, 0}, {0.4, 0.3, 0}), s);
  ParticleSet<2> on(backend());
  on.copy_from(built);
  Solver<2> solver(s, on, 0.0, 0);
  solver.initialize(true);
  for (int k = 0; k < 3; ++k) solver.step();
  const std::size_t before = exec::allocation_count(backend());
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(solver.step().ppe_converged);
  EXPECT_EQ(exec::allocation_count(backend()), before);
}

INSTANTIATE_TEST_SUITE_P(Backends, Multigrid, test::all_backends(), test::backend_name);

// A^-1 from the factor: A A^-1 = I to n eps cond(A) (cond < 3 here), and
// exactly symmetric.
TEST(DenseCholesky, InverseTimesTheMatrixIsTheIdentity) {
  const std::size_t n = 60;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> b(n * n), a(n * n, 0.0);
  for (double& x : b) x = u(rng);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t k = 0; k < n; ++k) a[i * n + j] += b[i * n + k] * b[j * n + k] / n;
      if (i == j) a[i * n + j] += 1.0;
    }
  ppe::DenseCholesky chol;
  ASSERT_TRUE(chol.factor(a, n));
  const std::vector<double> inv = chol.inverse();
  ASSERT_EQ(inv.size(), n * n);
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      ASSERT_EQ(inv[i * n + j], inv[j * n + i]);
      double s = 0;
      for (std::size_t k = 0; k < n; ++k) s += a[i * n + k] * inv[k * n + j];
      worst = std::fmax(worst, std::fabs(s - (i == j ? 1.0 : 0.0)));
    }
  EXPECT_LT(worst, 1e-13);
}

}  // namespace
}  // namespace mps
