// Fluid through a wall of particles (kernels/wall_penetration.hpp): a
// particle aimed at a gap of the wall's lattice meets no wall particle
// closer than the collision distance and threads the wall; push_back puts it
// in front of the wall and reflects its velocity, and leaves a tank whose
// particles are in front of the walls alone.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../support/tank.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/operators/operators.hpp"
#include "mps/setup/particle_builder.hpp"
#include "mps/time/solver.hpp"

namespace mps {
namespace {

constexpr Real kL0 = 0.01;
// The right wall's first layer: the tank's inner face at 0.1 m plus l0/2.
constexpr Real kWallLayerX = 0.1 + 0.5 * kL0;

template <int D>
SolverParams params() {
  SolverParams s;
  s.dimension = D;
  s.particle_spacing = kL0;
  if (D == 3) s.re_pnd = 2.1;
  return s;
}

/// 0.1 m of water (x, and z in 3D) 0.1 m high in a tank 0.2 m high.
template <int D>
ParticleSet<D> tank(const SolverParams& s) {
  return build_particles<D>(test::water_in_tank({0.1, 0.1, 0.1}, {0.1, 0.2, 0.1}), s);
}

template <int D>
std::size_t highest_fluid(const ParticleSet<D>& p) {
  std::size_t top = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind.data()[i] == kind_code(Kind::fluid) && p.pos.data()[i][1] > p.pos.data()[top][1])
      top = i;
  return top;
}

template <int D>
std::size_t keep_out(ParticleSet<D>& p, const SolverParams& s) {
  const SchemeConstants c = make_scheme_constants(s);
  NeighborSearch<D> nb(exec::Backend::host);
  nb.update(p, c.re_max, false);
  return ops::keep_out_of_walls<D>(exec::Backend::host, p.view(), nb.list(), s, c);
}

/// A particle above the water moving at 4 m/s into the right wall, at depth
/// `behind` (in l0) past the plane of its first layer, at a gap of the
/// lattice: between two wall particles (2D), at the centre of a square of
/// four (3D). Returns how many keep_out_of_walls moved, and the particle.
template <int D>
std::size_t thread_the_wall(Real behind, Vec<D>& x, Vec<D>& u) {
  const SolverParams s = params<D>();
  ParticleSet<D> p = tank<D>(s);
  const std::size_t i = highest_fluid(p);
  Vec<D> at = Vec<D>::zero();
  at[0] = kWallLayerX + behind * kL0;
  at[1] = 0.15;                  // wall particles at (k + 1/2) l0: a gap
  if (D == 3) at[D - 1] = 0.05;  // and one in z
  p.pos.data()[i] = at;
  Vec<D> v = Vec<D>::zero();
  v[0] = 4.0;
  p.vel.data()[i] = v;
  const std::size_t moved = keep_out(p, s);
  x = p.pos.data()[i];
  u = p.vel.data()[i];
  return moved;
}

template <int D>
void expect_put_back_in_front() {
  for (Real behind : {0.0, 0.1, 0.4}) {
    Vec<D> x, u;
    EXPECT_EQ(thread_the_wall<D>(behind, x, u), 1u) << behind;
    // at the collision distance (0.5 l0) in front of the layer, its normal
    // velocity reflected with e = 0.2, the rest of the motion kept
    EXPECT_NEAR(x[0], kWallLayerX - 0.5 * kL0, 1e-12) << behind;
    EXPECT_NEAR(x[1], 0.15, 1e-12);
    EXPECT_NEAR(u[0], -0.2 * 4.0, 1e-12);
    EXPECT_NEAR(u[1], 0.0, 1e-12);
  }
  // 0.3 l0 in front of the plane, in the gap: the collision model's business.
  Vec<D> x, u;
  EXPECT_EQ(thread_the_wall<D>(-0.3, x, u), 0u);
  EXPECT_EQ(x[0], kWallLayerX - 0.3 * kL0);
  EXPECT_EQ(u[0], 4.0);
}

TEST(WallPenetration, ParticleInAGapOfTheWallIsPutBackInFront2D) {
  expect_put_back_in_front<2>();
}

TEST(WallPenetration, ParticleInAGapOfTheWallIsPutBackInFront3D) {
  expect_put_back_in_front<3>();
}

/// A tank on its lattice and jittered by up to `jitter` l0: nothing moves,
/// at the walls, the floor and the concave corners alike.
template <int D>
void expect_tank_left_alone(Real jitter) {
  const SolverParams s = params<D>();
  ParticleSet<D> p = tank<D>(s);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> r(-jitter, jitter);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind.data()[i] == kind_code(Kind::fluid))
      for (int d = 0; d < D; ++d) p.pos.data()[i][d] += Real(r(rng) * kL0);
  const std::vector<Vec<D>> before(p.pos.data(), p.pos.data() + p.size());
  EXPECT_EQ(keep_out(p, s), 0u);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < D; ++d) ASSERT_EQ(p.pos.data()[i][d], before[i][d]);
}

TEST(WallPenetration, LeavesATankAlone) {
  for (Real jitter : {0.0, 0.2, 0.45}) {
    expect_tank_left_alone<2>(jitter);
    expect_tank_left_alone<3>(jitter);
  }
}

/// The defect itself: one particle shot at 4.4 m/s along a gap of the
/// right wall, without gravity, for 0.03 s (0.13 m of flight from 0.05 m).
/// Where it ends, in m along x.
Real shot_through_a_gap(WallPenetration guard) {
  SolverParams s = params<2>();
  s.gravity = {0, 0, 0};
  s.wall_penetration = guard;
  Geometry g = test::water_in_tank({0.1, 0.1, 0}, {0.1, 0.2, 0});
  g.fluid_boxes[0].min = {0.04, 0.14, 0};
  g.fluid_boxes[0].max = {0.05, 0.15, 0};  // one particle
  ParticleSet<2> p = build_particles<2>(g, s);
  std::size_t shot = 0;
  while (p.kind.data()[shot] != kind_code(Kind::fluid)) ++shot;
  p.pos.data()[shot] = Vec<2>{{0.05, 0.15}};
  p.vel.data()[shot] = Vec<2>{{4.4, 0.0}};
  Solver<2> solver(s, p, 0.0, 0);
  solver.initialize(true);
  while (solver.time() < 0.03) solver.step();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind.data()[i] == kind_code(Kind::fluid)) return p.pos.data()[i][0];
  return 1e30;
}

TEST(WallPenetration, AParticleShotAlongAGapStaysInTheTank) {
  // Without the guard it passes all the wall's layers (the inner face at
  // 0.1 m, the outermost layer at about 0.14 m); with it, it stays inside.
  EXPECT_GT(shot_through_a_gap(WallPenetration::none), 0.14);
  EXPECT_LT(shot_through_a_gap(WallPenetration::push_back), 0.1);
}

}  // namespace
}  // namespace mps
