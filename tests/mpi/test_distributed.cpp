// The pieces of an MPI run, on however many ranks mpirun starts (the CTest
// entries run 1, 2 and 4): the ORB decomposition, migration, ghost layers
// and their refresh, the gather for output, and PETSc against our PCG on
// the same matrix.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "../support/ppe_tank.hpp"
#include "../support/tank.hpp"
#include "mps/distributed/mpi_exchange.hpp"
#include "mps/distributed/petsc_solver.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/operators/operators.hpp"
#include "mps/ppe/pcg.hpp"
#include "mps/ppe/pressure_system.hpp"
#include "mps/setup/particle_builder.hpp"

namespace mps {
namespace {

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

template <int D>
std::vector<Vec<D>> random_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<D>> pts(n);
  const double extent[3] = {3.0, 1.0, 0.5};
  for (auto& p : pts)
    for (int d = 0; d < D; ++d) p[d] = Real(extent[d] * u(rng));
  return pts;
}

template <int D>
void check_orb_balance() {
  const int P = world_size(), me = world_rank();
  const std::size_t n = 20000;
  const std::vector<Vec<D>> all = random_points<D>(n, 7);
  std::vector<Vec<D>> share;
  for (std::size_t i = std::size_t(me); i < n; i += std::size_t(P)) share.push_back(all[i]);
  distributed::OrbDecomposition<D> orb;
  orb.build(MPI_COMM_WORLD, share.data(), share.size());
  EXPECT_EQ(orb.cuts(), std::size_t(P - 1));
  std::vector<int> count(std::size_t(P), 0);
  for (const auto& x : all) ++count[std::size_t(orb.owner(x))];
  // Each cut puts ceil(target) below it: off by less than one point per
  // level of the tree (points are distinct, so there are no ties).
  const double levels = std::ceil(std::log2(double(P))) + 1;
  for (int r = 0; r < P; ++r)
    EXPECT_LE(std::fabs(count[std::size_t(r)] - double(n) / P), levels) << "rank " << r;
}

TEST(Orb, EveryRankGetsItsShare2D) {
  check_orb_balance<2>();
}
TEST(Orb, EveryRankGetsItsShare3D) {
  check_orb_balance<3>();
}

/// A 2D tank: 30 x 20 water particles plus walls and dummies.
ParticleSet<2> tank_particles(SolverParams& s) {
  s.dimension = 2;
  s.particle_spacing = 0.01;
  return build_particles<2>(test::water_in_tank({0.3, 0.2, 0}, {0.3, 0.3, 0}), s);
}

std::vector<std::int64_t> ids_on_root(distributed::MpiExchange<2>& ex, const ParticleSet<2>& p,
                                      std::size_t n) {
  ParticleSet<2> out(exec::Backend::host);
  ex.gather(p, n, out);
  return std::vector<std::int64_t>(out.id.data(), out.id.data() + out.size());
}

/// The tank spread over the ranks: all particles, and this rank's.
struct Spread {
  SolverParams s;
  ParticleSet<2> all = tank_particles(s);
  distributed::MpiExchange<2> ex;
  ParticleSet<2> mine{exec::Backend::host};
  explicit Spread(double max_imbalance = 0.1) : ex(MPI_COMM_WORLD, max_imbalance) {
    ex.distribute(all, mine);
  }
};

TEST(Exchange, GhostsHoldEveryNeighbourOfEveryOwnedParticle) {
  Spread t;
  const SolverParams& s = t.s;
  const ParticleSet<2>& all = t.all;
  distributed::MpiExchange<2>& ex = t.ex;
  ParticleSet<2>& mine = t.mine;
  double owned = double(ex.owned());
  MPI_Allreduce(MPI_IN_PLACE, &owned, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(owned, double(all.size()));

  const Real width = Real(3.1 * s.particle_spacing);
  ex.add_ghosts(mine, width);
  std::set<std::int64_t> here(mine.id.data(), mine.id.data() + mine.size());
  EXPECT_EQ(here.size(), mine.size()) << "a particle is both owned and a ghost, or twice a ghost";
  std::size_t missing = 0;
  for (std::size_t i = 0; i < ex.owned(); ++i)
    for (std::size_t j = 0; j < all.size(); ++j)
      if (norm(all.pos.data()[j] - mine.pos.data()[i]) < width && here.count(all.id.data()[j]) == 0)
        ++missing;
  EXPECT_EQ(missing, 0u);
  if (world_size() > 1) {
    EXPECT_GT(ex.ghosts(), 0u);
    EXPECT_GE(ex.peers(), 1u);
  }
}

TEST(Exchange, RefreshCopiesTheOwnersValuesIntoTheGhosts) {
  Spread t;
  distributed::MpiExchange<2>& ex = t.ex;
  ParticleSet<2>& mine = t.mine;
  ex.add_ghosts(mine, Real(3.1 * t.s.particle_spacing));
  const std::size_t n = mine.size(), own = ex.owned();
  for (std::size_t i = 0; i < n; ++i) {
    const bool o = i < own;
    const double id = double(mine.id.data()[i]);
    mine.pressure.data()[i] = o ? Real(1.5 * id) : Real(-1);
    mine.vel.data()[i] = o ? Vec<2>{Real(id), Real(-id)} : Vec<2>{};
    mine.surface.data()[i] = o ? std::uint8_t(mine.id.data()[i] % 7) : std::uint8_t(255);
  }
  exec::Buffer<std::int64_t> g(exec::Backend::host, n);
  for (std::size_t i = 0; i < n; ++i) g.data()[i] = i < own ? 3 * mine.id.data()[i] : -1;
  ex.refresh(mine.pressure);
  ex.refresh(mine.vel);
  ex.refresh(mine.surface);
  ex.refresh(g);
  for (std::size_t i = own; i < n; ++i) {
    const std::int64_t id = mine.id.data()[i];
    EXPECT_EQ(mine.pressure.data()[i], Real(1.5 * double(id)));
    EXPECT_EQ(mine.vel.data()[i][1], Real(-double(id)));
    EXPECT_EQ(mine.surface.data()[i], std::uint8_t(id % 7));
    EXPECT_EQ(g.data()[i], 3 * id);
  }
}

TEST(Exchange, MigrationNeverLosesOrDuplicatesAParticle) {
  Spread t(1e-3);  // a tiny imbalance limit, so that the second move also rebalances
  const ParticleSet<2>& all = t.all;
  distributed::MpiExchange<2>& ex = t.ex;
  ParticleSet<2>& mine = t.mine;
  for (int round = 0; round < 3; ++round) {
    // Deterministic moves of up to 5 l0 (round 1: everything piles up on the left).
    for (std::size_t i = 0; i < mine.size(); ++i) {
      std::mt19937 rng(unsigned(mine.id.data()[i] * 31 + round));
      std::uniform_real_distribution<double> u(-0.05, 0.05);
      Vec<2>& x = mine.pos.data()[i];
      if (round == 1)
        x[0] = Real(0.3 * x[0]);
      else
        x += Vec<2>{Real(u(rng)), Real(u(rng))};
    }
    ex.migrate(mine);
    for (std::size_t i = 0; i < mine.size(); ++i)
      ASSERT_EQ(ex.decomposition().owner(mine.pos.data()[i]), world_rank());
    const std::vector<std::int64_t> ids = ids_on_root(ex, mine, mine.size());
    if (world_rank() == 0) {
      ASSERT_EQ(ids.size(), all.size()) << "round " << round;
      for (std::size_t k = 0; k < ids.size(); ++k) ASSERT_EQ(ids[k], std::int64_t(k));
    }
  }
  if (world_size() > 1) {
    EXPECT_GE(ex.volume().rebalances, 1u);
  }
}

TEST(Exchange, GatherPutsEveryParticleOnRankZeroInIdOrder) {
  Spread t;
  const ParticleSet<2>& all = t.all;
  distributed::MpiExchange<2>& ex = t.ex;
  ParticleSet<2>& mine = t.mine;
  ex.add_ghosts(mine, Real(0.031));
  ParticleSet<2> out(exec::Backend::host);
  ex.gather(mine, ex.owned(), out);  // the ghosts stay out
  if (world_rank() != 0) {
    EXPECT_EQ(out.size(), 0u);
    return;
  }
  ASSERT_EQ(out.size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(out.id.data()[i], all.id.data()[i]);
    EXPECT_EQ(out.pos.data()[i][0], all.pos.data()[i][0]);
    EXPECT_EQ(out.kind.data()[i], all.kind.data()[i]);
  }
}

TEST(Petsc, SolvesTheSameSystemAsOurPcgOnAnyNumberOfRanks) {
  const test::PpeTank t;  // assembled alike on every rank
  const ppe::CsrMatrix& m = t.sys.matrix();
  const std::size_t n = m.rows;
  exec::Buffer<Real> ref(exec::Backend::host, n);
  ref.fill_zero();
  ppe::PcgSolver pcg(exec::Backend::host);
  ppe::JacobiPreconditioner jacobi{t.sys.inv_diag()};
  ASSERT_TRUE(pcg.solve(m.view(), t.sys.rhs(), ref.view(), jacobi, 1e-12, 5000).converged);
  double scale = 0;
  for (std::size_t i = 0; i < n; ++i) scale = std::fmax(scale, std::fabs(ref.data()[i]));

  // This rank's block of rows; its columns keep their global numbers
  // (global_index is then the identity).
  const int P = world_size(), me = world_rank();
  const std::size_t lo = n * std::size_t(me) / std::size_t(P);
  const std::size_t hi = n * std::size_t(me + 1) / std::size_t(P);
  exec::Buffer<Offset> rp(exec::Backend::host, hi - lo + 1);
  for (std::size_t i = lo; i <= hi; ++i)
    rp.data()[i - lo] = m.row_ptr.data()[i] - m.row_ptr.data()[lo];
  ppe::CsrView block{
      rp.cview(),
      exec::View<const Index>{m.col.data() + m.row_ptr.data()[lo],
                              std::size_t(m.row_ptr.data()[hi] - m.row_ptr.data()[lo])},
      exec::View<const Real>{m.val.data() + m.row_ptr.data()[lo],
                             std::size_t(m.row_ptr.data()[hi] - m.row_ptr.data()[lo])},
      hi - lo};
  exec::Buffer<std::int64_t> identity(exec::Backend::host, n);
  for (std::size_t i = 0; i < n; ++i) identity.data()[i] = std::int64_t(i);
  const exec::View<const Real> b{t.sys.rhs().data() + lo, hi - lo};

  int iterations[3] = {};
  const char* options[3] = {distributed::kDefaultPetscOptions, "-ksp_type cg -pc_type jacobi",
                            "-ksp_type cg -pc_type gamg"};
  for (int k = 0; k < 3; ++k) {
    distributed::PetscSolver petsc(MPI_COMM_WORLD, options[k]);
    exec::Buffer<Real> x(exec::Backend::host, hi - lo);
    x.fill_zero();
    const ppe::SolveResult r =
        petsc.solve(block, identity.cview(), std::int64_t(lo), b, x.view(), 1e-12, 5000);
    EXPECT_TRUE(r.converged) << options[k];
    EXPECT_LE(r.relative_residual, 1e-12) << options[k];
    double err = 0;
    for (std::size_t i = lo; i < hi; ++i)
      err = std::fmax(err, std::fabs(x.data()[i - lo] - ref.data()[i]));
    MPI_Allreduce(MPI_IN_PLACE, &err, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    // Both residuals <= 1e-12 ||b||, condition ~1e4 (as Ppe.PcgMatchesEigen...).
    EXPECT_LT(err, 1e-7 * scale) << options[k];
    iterations[k] = r.iterations;
  }
  // BoomerAMG is a multigrid: far fewer CG iterations than Jacobi.
  EXPECT_LT(iterations[0] * 3, iterations[1]);
  if (me == 0)
    std::printf("CG iterations to 1e-12 on %d rank(s): hypre %d, jacobi %d, gamg %d\n", P,
                iterations[0], iterations[1], iterations[2]);
}

}  // namespace
}  // namespace mps

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const mps::distributed::PetscSession session;
  if (mps::world_rank() != 0) {
    // One report: the other ranks print only their failures.
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int rc = RUN_ALL_TESTS();
  MPI_Allreduce(MPI_IN_PLACE, &rc, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return rc;
}
