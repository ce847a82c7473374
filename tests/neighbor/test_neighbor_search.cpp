// Neighbour lists against brute force, on every backend this binary can use.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../support/backends.hpp"
#include "mps/core/particle_set.hpp"
#include "mps/exec/buffer.hpp"
#include "mps/exec/space.hpp"
#include "mps/neighbor/neighbor_search.hpp"

namespace mps {
namespace {

/// Host, and CUDA where built and a device exists (tests/support/backends.hpp).
std::vector<exec::Backend> backends() {
  return test::usable_backends();
}

/// Host particle set with the given positions; every other field is a
/// function of the original index, so a permutation can be checked.
template <int D>
ParticleSet<D> make_set(const std::vector<Vec<D>>& pts) {
  ParticleSet<D> p(exec::Backend::host, pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    p.pos.data()[i] = pts[i];
    Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = Real(i) + Real(d) * Real(0.5);
    p.vel.data()[i] = v;
    p.pressure.data()[i] = Real(2 * i);
    p.pnd.data()[i] = Real(3 * i);
    p.pnd_k.data()[i] = Real(4 * i);
    p.pnd_km1.data()[i] = Real(5 * i);
    p.kind.data()[i] = static_cast<std::uint8_t>(i % 3);
    p.surface.data()[i] = static_cast<std::uint8_t>(i % 2);
    p.id.data()[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

template <int D>
std::vector<std::vector<std::int64_t>> brute_force(const std::vector<Vec<D>>& pts, Real radius) {
  const Real r2 = radius * radius;
  std::vector<std::vector<std::int64_t>> nb(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (i != j && norm2(pts[j] - pts[i]) < r2) nb[i].push_back(static_cast<std::int64_t>(j));
  return nb;
}

struct Result {
  std::vector<Offset> offsets;
  std::vector<Index> index;
  std::vector<std::int64_t> id;
  Offset total = 0;
};

/// Runs the search on backend b and returns the lists on the host; the
/// particles come back in set out (host) in their possibly new order.
template <int D>
Result run_search(exec::Backend b, const std::vector<Vec<D>>& pts, Real radius, bool reorder,
                  ParticleSet<D>* out = nullptr, CellGrid<D>* grid = nullptr) {
  ParticleSet<D> host = make_set<D>(pts);
  ParticleSet<D> p(b);
  p.copy_from(host);
  NeighborSearch<D> ns(b);
  ns.update(p, radius, reorder);
  Result r;
  exec::Buffer<Offset> off(exec::Backend::host);
  exec::Buffer<Index> idx(exec::Backend::host);
  NeighborList l = ns.list();
  r.offsets.resize(l.offsets.size());
  r.index.resize(l.index.size());
  if (!r.offsets.empty())
    exec::copy_bytes(r.offsets.data(), l.offsets.data(), r.offsets.size() * sizeof(Offset));
  if (!r.index.empty())
    exec::copy_bytes(r.index.data(), l.index.data(), r.index.size() * sizeof(Index));
  r.id = exec::to_host_vector(p.id);
  r.total = ns.total_pairs();
  if (out) out->copy_from(p);
  if (grid) *grid = ns.grid();
  return r;
}

/// Compares with brute force through the id field (the original index).
template <int D>
void expect_matches_brute_force(const std::vector<Vec<D>>& pts, Real radius, bool reorder) {
  const auto expected = brute_force<D>(pts, radius);
  for (exec::Backend b : backends()) {
    SCOPED_TRACE(exec::to_string(b));
    const Result r = run_search<D>(b, pts, radius, reorder);
    const std::size_t n = pts.size();
    ASSERT_EQ(r.offsets.size(), n + 1);
    ASSERT_EQ(r.offsets[0], 0);
    ASSERT_EQ(static_cast<std::size_t>(r.offsets[n]), r.index.size());
    ASSERT_EQ(r.total, r.offsets[n]);
    std::size_t expected_total = 0;
    for (const auto& v : expected) expected_total += v.size();
    EXPECT_EQ(static_cast<std::size_t>(r.total), expected_total);
    std::vector<char> seen(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t oi = r.id[i];
      ASSERT_GE(oi, 0);
      ASSERT_LT(oi, static_cast<std::int64_t>(n));
      seen[static_cast<std::size_t>(oi)] = 1;
      std::vector<std::int64_t> got;
      for (Offset k = r.offsets[i]; k < r.offsets[i + 1]; ++k) {
        const Index j = r.index[static_cast<std::size_t>(k)];
        ASSERT_GE(j, 0);
        ASSERT_LT(static_cast<std::size_t>(j), n);
        got.push_back(r.id[static_cast<std::size_t>(j)]);
      }
      if (reorder) {
        // After reordering, each list is ascending in the new indices.
        for (Offset k = r.offsets[i] + 1; k < r.offsets[i + 1]; ++k)
          ASSERT_LT(r.index[static_cast<std::size_t>(k - 1)], r.index[static_cast<std::size_t>(k)]);
      } else {
        ASSERT_EQ(oi, static_cast<std::int64_t>(i));
      }
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, expected[static_cast<std::size_t>(oi)]) << "particle " << oi;
    }
    for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(seen[i]) << "id " << i << " lost";
  }
}

template <int D>
std::vector<Vec<D>> random_points(std::size_t n, Real extent, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, static_cast<double>(extent));
  std::vector<Vec<D>> pts(n);
  for (auto& p : pts)
    for (int d = 0; d < D; ++d) p[d] = static_cast<Real>(u(rng));
  // A few exact duplicates: distance 0 is a neighbour, only self is excluded.
  if (n > 10) {
    pts[n - 1] = pts[0];
    pts[n - 2] = pts[1];
  }
  return pts;
}

template <int D>
std::vector<Vec<D>> lattice_points(int per_axis, Real spacing, Vec<D> origin) {
  std::vector<Vec<D>> pts;
  int k[3] = {0, 0, 0};
  const int total = D == 2 ? per_axis * per_axis : per_axis * per_axis * per_axis;
  for (int t = 0; t < total; ++t) {
    k[0] = t % per_axis;
    k[1] = (t / per_axis) % per_axis;
    k[2] = t / (per_axis * per_axis);
    Vec<D> p;
    for (int d = 0; d < D; ++d) p[d] = origin[d] + Real(k[d]) * spacing;
    pts.push_back(p);
  }
  // Shuffle so that the input is not already in cell order.
  std::mt19937 rng(7);
  std::shuffle(pts.begin(), pts.end(), rng);
  return pts;
}

TEST(NeighborSearch, RandomPoints2D) {
  for (bool reorder : {false, true}) {
    SCOPED_TRACE(reorder);
    expect_matches_brute_force<2>(random_points<2>(3000, Real(1), 1), Real(0.031), reorder);
    expect_matches_brute_force<2>(random_points<2>(500, Real(1), 2), Real(0.2), reorder);
  }
}

TEST(NeighborSearch, RandomPoints3D) {
  for (bool reorder : {false, true}) {
    SCOPED_TRACE(reorder);
    expect_matches_brute_force<3>(random_points<3>(3000, Real(1), 3), Real(0.1), reorder);
    expect_matches_brute_force<3>(random_points<3>(400, Real(1), 4), Real(0.45), reorder);
  }
}

TEST(NeighborSearch, LatticeExactRadius2D) {
  // Spacing and radii are exact binary numbers: pairs at distance == radius
  // must be excluded (strict <).
  for (bool reorder : {false, true}) {
    SCOPED_TRACE(reorder);
    const Vec<2> o{{Real(-3), Real(5)}};
    expect_matches_brute_force<2>(lattice_points<2>(12, Real(1), o), Real(2), reorder);
    expect_matches_brute_force<2>(lattice_points<2>(12, Real(0.25), o), Real(0.5), reorder);
    expect_matches_brute_force<2>(lattice_points<2>(12, Real(0.25), o), Real(0.75), reorder);
    expect_matches_brute_force<2>(lattice_points<2>(12, Real(1), o), Real(1), reorder);
    // Far from the origin: coordinates carry fewer fraction bits.
    const Vec<2> far{{Real(1e5), Real(-3e4)}};
    expect_matches_brute_force<2>(lattice_points<2>(12, Real(0.25), far), Real(0.5), reorder);
  }
}

TEST(NeighborSearch, LatticeExactRadius3D) {
  for (bool reorder : {false, true}) {
    SCOPED_TRACE(reorder);
    const Vec<3> o{{Real(1), Real(-2), Real(0.5)}};
    expect_matches_brute_force<3>(lattice_points<3>(7, Real(1), o), Real(2), reorder);
    expect_matches_brute_force<3>(lattice_points<3>(7, Real(0.5), o), Real(1), reorder);
    expect_matches_brute_force<3>(lattice_points<3>(7, Real(0.5), o), Real(1.5), reorder);
  }
}

/// Interior lattice particles have a known number of neighbours.
template <int D>
void expect_interior_count(Real radius, std::size_t expected) {
  const int m = 9;
  const auto pts = lattice_points<D>(m, Real(1), Vec<D>::zero());
  const Result r = run_search<D>(exec::Backend::host, pts, radius, true);
  std::size_t interior = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec<D>& p = pts[static_cast<std::size_t>(r.id[i])];
    bool inside = true;
    for (int d = 0; d < D; ++d) inside = inside && p[d] >= Real(3) && p[d] <= Real(m - 4);
    if (!inside) continue;
    ++interior;
    EXPECT_EQ(static_cast<std::size_t>(r.offsets[i + 1] - r.offsets[i]), expected);
  }
  EXPECT_GT(interior, 0u);
}

TEST(NeighborSearch, LatticeInteriorCounts) {
  expect_interior_count<2>(Real(2), 8);  // |k|^2 in {1, 2}; 4 excluded
  expect_interior_count<2>(Real(2.1), 12);
  expect_interior_count<3>(Real(2), 26);  // |k|^2 in {1, 2, 3}
  expect_interior_count<3>(Real(2.1), 32);
}

template <int D>
void expect_fields_follow_permutation() {
  const auto pts = random_points<D>(2000, Real(1), 11);
  const ParticleSet<D> before = make_set<D>(pts);
  for (exec::Backend b : backends()) {
    SCOPED_TRACE(exec::to_string(b));
    ParticleSet<D> after(exec::Backend::host);
    CellGrid<D> grid;
    run_search<D>(b, pts, Real(0.07), true, &after, &grid);
    ASSERT_EQ(after.size(), before.size());
    std::uint32_t last_cell = 0;
    for (std::size_t i = 0; i < after.size(); ++i) {
      const auto o = static_cast<std::size_t>(after.id.data()[i]);
      ASSERT_LT(o, before.size());
      for (int d = 0; d < D; ++d) {
        EXPECT_EQ(after.pos.data()[i][d], before.pos.data()[o][d]);
        EXPECT_EQ(after.vel.data()[i][d], before.vel.data()[o][d]);
      }
      EXPECT_EQ(after.pressure.data()[i], before.pressure.data()[o]);
      EXPECT_EQ(after.pnd.data()[i], before.pnd.data()[o]);
      EXPECT_EQ(after.pnd_k.data()[i], before.pnd_k.data()[o]);
      EXPECT_EQ(after.pnd_km1.data()[i], before.pnd_km1.data()[o]);
      EXPECT_EQ(after.kind.data()[i], before.kind.data()[o]);
      EXPECT_EQ(after.surface.data()[i], before.surface.data()[o]);
      // Cell order, stable: ascending cell, ascending original index within a cell.
      const std::uint32_t cell = grid.cell_id(after.pos.data()[i]);
      ASSERT_GE(cell, last_cell);
      if (i > 0 && cell == last_cell) {
        EXPECT_LT(after.id.data()[i - 1], after.id.data()[i]);
      }
      last_cell = cell;
    }
  }
}

TEST(NeighborSearch, PermutationKeepsFieldsConsistent2D) {
  expect_fields_follow_permutation<2>();
}
TEST(NeighborSearch, PermutationKeepsFieldsConsistent3D) {
  expect_fields_follow_permutation<3>();
}

template <int D>
void expect_outlier_ok() {
  auto pts = lattice_points<D>(D == 2 ? 30 : 10, Real(0.1), Vec<D>::zero());
  Vec<D> far = Vec<D>::filled(Real(1e6));
  far[0] = Real(-3e5);
  pts.push_back(far);
  Vec<D> near_far = far;
  near_far[1] += Real(0.05);
  pts.push_back(near_far);  // the outlier has a neighbour of its own
  for (bool reorder : {false, true}) {
    SCOPED_TRACE(reorder);
    expect_matches_brute_force<D>(pts, Real(0.21), reorder);
  }
  CellGrid<D> grid;
  run_search<D>(exec::Backend::host, pts, Real(0.21), true, nullptr, &grid);
  EXPECT_LE(static_cast<double>(grid.num_cells()), std::max(8.0 * pts.size(), 4096.0));
  EXPECT_GE(grid.h, Real(0.21));
}

TEST(NeighborSearch, FarOutlier2D) {
  expect_outlier_ok<2>();
}
TEST(NeighborSearch, FarOutlier3D) {
  expect_outlier_ok<3>();
}

TEST(NeighborSearch, EmptyAndSingle) {
  for (exec::Backend b : backends()) {
    SCOPED_TRACE(exec::to_string(b));
    const Result r0 = run_search<3>(b, {}, Real(1), true);
    ASSERT_EQ(r0.offsets.size(), 1u);
    EXPECT_EQ(r0.offsets[0], 0);
    EXPECT_EQ(r0.total, 0);
    EXPECT_TRUE(r0.index.empty());
    const Result r1 = run_search<2>(b, {Vec<2>{{Real(0.3), Real(-7)}}}, Real(1), false);
    ASSERT_EQ(r1.offsets.size(), 2u);
    EXPECT_EQ(r1.offsets[1], 0);
    EXPECT_EQ(r1.total, 0);
    const Result r2 =
        run_search<2>(b, {Vec<2>{{Real(0), Real(0)}}, Vec<2>{{Real(0), Real(0.5)}}}, Real(1), true);
    EXPECT_EQ(r2.total, 2);
  }
}

TEST(NeighborSearch, RepeatedUpdatesReuseBuffers) {
  const auto pts = random_points<3>(1500, Real(1), 5);
  ParticleSet<3> p = make_set<3>(pts);
  NeighborSearch<3> ns(exec::Backend::host);
  const auto small = brute_force<3>(pts, Real(0.08));
  const auto large = brute_force<3>(pts, Real(0.15));
  for (int round = 0; round < 3; ++round) {
    const Real r = round % 2 == 0 ? Real(0.15) : Real(0.08);
    const auto& expected = round % 2 == 0 ? large : small;
    ns.update(p, r, round != 1);
    const NeighborList l = ns.list();
    for (std::size_t i = 0; i < p.size(); ++i) {
      std::vector<std::int64_t> got;
      for (Offset k = l.offsets[i]; k < l.offsets[i + 1]; ++k)
        got.push_back(p.id.data()[static_cast<std::size_t>(l.index[static_cast<std::size_t>(k)])]);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, expected[static_cast<std::size_t>(p.id.data()[i])]);
    }
  }
}

TEST(NeighborSearch, SymmetricAndDeterministic) {
  const auto pts = random_points<2>(4000, Real(1), 9);
  const Result a = run_search<2>(exec::Backend::host, pts, Real(0.03), false);
  const Result b = run_search<2>(exec::Backend::host, pts, Real(0.03), false);
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.index, b.index);
  for (std::size_t i = 0; i + 1 < a.offsets.size(); ++i)
    for (Offset k = a.offsets[i]; k < a.offsets[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(a.index[static_cast<std::size_t>(k)]);
      const auto* first = a.index.data() + a.offsets[j];
      const auto* last = a.index.data() + a.offsets[j + 1];
      EXPECT_NE(std::find(first, last, static_cast<Index>(i)), last);
    }
}

TEST(NeighborSearch, RejectsBadInput) {
  ParticleSet<2> p = make_set<2>(random_points<2>(10, Real(1), 1));
  NeighborSearch<2> ns(exec::Backend::host);
  EXPECT_THROW(ns.update(p, Real(0)), std::invalid_argument);
  EXPECT_THROW(ns.update(p, Real(-1)), std::invalid_argument);
  EXPECT_THROW(ns.update(p, std::nan("")), std::invalid_argument);
}

TEST(CellGrid, ClampsAndCovers) {
  const CellGrid<3> g =
      make_cell_grid<3>(Vec<3>{{0, 0, 0}}, Vec<3>{{Real(1), Real(2), Real(0)}}, Real(0.25), 100);
  EXPECT_GE(g.h, Real(0.25));
  EXPECT_EQ(g.dims[2], 1);
  int c[3];
  g.coords(Vec<3>{{Real(-5), Real(1e9), Real(0)}}, c);
  EXPECT_EQ(c[0], 0);
  EXPECT_EQ(c[1], g.dims[1] - 1);
  g.coords(Vec<3>{{std::nan(""), Real(1), Real(0)}}, c);
  EXPECT_EQ(c[0], 0);
  EXPECT_LT(g.cell_id(Vec<3>{{Real(1), Real(2), Real(0)}}), g.num_cells());
}

}  // namespace
}  // namespace mps
