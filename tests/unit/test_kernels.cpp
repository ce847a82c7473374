// Kernel unit tests on perfect and jittered lattices. The pure functions are
// tested on the host directly; the suite KernelsOnBackend runs on every
// backend the build has (tests/support/backends.hpp): the kernels evaluated
// in a launch against the host, the neighbour loop (for_each_neighbor) with
// a kind filter and radius, and the production operators (ops::compute_pnd,
// ops::explicit_acceleration) on lattices of particles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../support/backends.hpp"
#include "kernel_launches.hpp"
#include "mps/kernels/collision.hpp"
#include "mps/kernels/curvature.hpp"
#include "mps/kernels/divergence.hpp"
#include "mps/kernels/explicit_pair_forces.hpp"
#include "mps/kernels/free_surface.hpp"
#include "mps/kernels/gradient_iribe_nakaza2011.hpp"
#include "mps/kernels/gradient_pairs.hpp"
#include "mps/kernels/gradient_standard.hpp"
#include "mps/kernels/laplacian.hpp"
#include "mps/kernels/lattice.hpp"
#include "mps/kernels/pnd.hpp"
#include "mps/kernels/pnd_rate.hpp"
#include "mps/kernels/small_matrix.hpp"
#include "mps/kernels/source_term.hpp"
#include "mps/kernels/surface_tension_kondo2007.hpp"
#include "mps/kernels/weight.hpp"
#include "mps/neighbor/neighbor_loop.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/operators/operators.hpp"
#include "mps/operators/scheme_constants.hpp"

namespace mps {
namespace {

using kernels::weight;

TEST(Weight, DefinitionAndSupport) {
  EXPECT_DOUBLE_EQ(weight(1.0, 2.1), 1.1);
  EXPECT_DOUBLE_EQ(weight(0.5, 2.0), 3.0);
  EXPECT_EQ(weight(2.1, 2.1), 0.0);  // support is open at re
  EXPECT_EQ(weight(3.0, 2.1), 0.0);
  EXPECT_EQ(weight(0.0, 2.1), 0.0);  // no self contribution
}

// The neighbour loop tests r^2 against re^2 and the pair functors then take
// weight_inside(sqrt(r2)): together the same value as weight(|r|) for every
// pair of the lattices the solver sees, the support's edge included.
TEST(Weight, LoopTestThenWeightInsideEqualsWeight) {
  const auto loop_weight = [](double r2, double re) {
    return kernels::within(r2, re * re) ? kernels::weight_inside(std::sqrt(r2), re) : 0.0;
  };
  EXPECT_EQ(loop_weight(0.0, 2.1), 0.0);
  EXPECT_EQ(loop_weight(2.1 * 2.1, 2.1), 0.0);
  EXPECT_EQ(kernels::weight_inside(2.1, 2.1), 0.0);
  EXPECT_FALSE(kernels::within(0.0, 4.41));
  for (double re : {2.1, 3.1, 3.2, 4.0})
    for (int a = 0; a <= 5; ++a)
      for (int b = 0; b <= 5; ++b)
        for (int c = 0; c <= 5; ++c) {
          // lattice offsets of spacing 0.01 as the solver computes them
          const Vec<3> d{(a + 0.5) * 0.01 - 0.5 * 0.01, (b + 0.5) * 0.01 - 0.5 * 0.01,
                         (c + 0.5) * 0.01 - 0.5 * 0.01};
          const double r2 = norm2(d);
          EXPECT_EQ(loop_weight(r2, re * 0.01), weight(std::sqrt(r2), re * 0.01))
              << a << " " << b << " " << c << " re " << re;
        }
}

// data/reference/lattice_constants.csv: n0 and lambda by lattice sums, as in
// MPS-Basic's src/refvalues.cpp (square/cubic lattice, +-4 l0).
// MPS_SOURCE_DIR in the environment names the tree when the binary runs
// away from the one it was built in (scripts/gpu-check on a GPU machine).
TEST(Lattice, MatchesReferenceTable) {
  const char* moved = std::getenv("MPS_SOURCE_DIR");
  const std::string root = moved != nullptr && *moved != '\0' ? moved : MPS_SOURCE_DIR;
  std::ifstream in(root + "/data/reference/lattice_constants.csv");
  ASSERT_TRUE(in) << "missing data/reference/lattice_constants.csv";
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("dim", 0) == 0) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    int dim, neighbours;
    double re, n0, lambda;
    s >> dim >> re >> n0 >> lambda >> neighbours;
    const auto c = kernels::lattice_constants(dim, re);
    // the table has 6-7 significant digits
    EXPECT_NEAR(c.n0, n0, 1e-6 * n0) << "dim " << dim << " re " << re;
    EXPECT_NEAR(c.lambda, lambda, 1e-6 * lambda) << "dim " << dim << " re " << re;
    EXPECT_EQ(c.neighbours, neighbours);
    ++rows;
  }
  EXPECT_EQ(rows, 8);
}

template <int D>
std::vector<Vec<D>> lattice_offsets(double re, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<Vec<D>> out;
  const int m = static_cast<int>(std::ceil(re)) + 1;
  const int kz = D == 3 ? m : 0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -kz; k <= kz; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        Vec<D> r;
        r[0] = i + u(rng);
        r[1] = j + u(rng);
        if constexpr (D == 3) r[2] = k + u(rng);
        if (norm(r) < re) out.push_back(r);
      }
  return out;
}

template <int D>
Vec<D> gradient_of_linear(const std::vector<Vec<D>>& offsets, const Vec<D>& a, double re,
                          bool corrected, double n0, bool& fell_back) {
  Vec<D> sum = Vec<D>::zero();
  kernels::Mat<D> m = kernels::Mat<D>::zero();
  for (const auto& r : offsets) {
    const double r2 = norm2(r);
    const double w = weight(std::sqrt(r2), re);
    sum += kernels::gradient_pair_term(r, r2, w, dot(a, r));  // phi_j - phi_i
    kernels::iribe_nakaza_add_moment(m, r, r2, w);
  }
  fell_back = false;
  if (!corrected) return kernels::gradient_standard(sum, n0);
  return kernels::gradient_iribe_nakaza2011(m, sum, n0, 0.2, fell_back);
}

template <int D>
void check_gradients() {
  Vec<D> a;
  for (int d = 0; d < D; ++d) a[d] = 0.7 - 1.3 * d;
  for (double re : {2.1, 3.1}) {
    const double n0 = kernels::lattice_constants(D, re).n0;
    bool fb = false;
    // Perfect lattice: sum w r (x) r / r^2 = (n0/d) I by cubic symmetry, so
    // the standard gradient of a linear field is exact (round-off only).
    const Vec<D> g = gradient_of_linear<D>(lattice_offsets<D>(re, 0.0, 1), a, re, false, n0, fb);
    for (int d = 0; d < D; ++d) EXPECT_NEAR(g[d], a[d], 1e-12) << "re " << re;
    // Jittered lattice: the standard gradient is no longer exact ...
    const auto jittered = lattice_offsets<D>(re, 0.2, 7);
    const Vec<D> gs = gradient_of_linear<D>(jittered, a, re, false, n0, fb);
    double err_standard = 0;
    for (int d = 0; d < D; ++d) err_standard = std::fmax(err_standard, std::fabs(gs[d] - a[d]));
    EXPECT_GT(err_standard, 1e-3);
    // ... but Iribe & Nakaza's corrected gradient is, to round-off.
    const Vec<D> gc = gradient_of_linear<D>(jittered, a, re, true, n0, fb);
    EXPECT_FALSE(fb);
    for (int d = 0; d < D; ++d) EXPECT_NEAR(gc[d], a[d], 1e-12) << "re " << re;
  }
}

TEST(Gradient, ExactnessForLinearField2D) {
  check_gradients<2>();
}
TEST(Gradient, ExactnessForLinearField3D) {
  check_gradients<3>();
}

TEST(Gradient, IribeNakazaFallsBackOnOneSidedNeighbourhood) {
  // Only neighbours on a line: the moment matrix is singular.
  std::vector<Vec<2>> offsets;
  for (int i = 1; i <= 2; ++i) offsets.push_back(Vec<2>{{double(i), 0.0}});
  bool fb = false;
  const Vec<2> a{{1.0, 2.0}};
  gradient_of_linear<2>(offsets, a, 2.1, true, kernels::lattice_constants(2, 2.1).n0, fb);
  EXPECT_TRUE(fb);
}

TEST(SourceTerm, KondoKoshizukaWithBetaGammaOneIsStandard) {
  const auto kk = kernels::kondo_koshizuka2011_source(1.0, 1.0);
  const auto st = kernels::standard_source(1.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(5.0, 7.0);
  for (int t = 0; t < 100; ++t) {
    const double ns = u(rng), nk = u(rng), nkm1 = u(rng), n0 = 6.54, dt = 1e-4;
    EXPECT_DOUBLE_EQ(kernels::source_term(kk, ns, nk, nkm1, n0, dt),
                     kernels::source_term(st, ns, nk, nkm1, n0, dt));
    // and the standard term is -(rho/dt^2)(n*-n0)/n0 divided by -rho
    EXPECT_NEAR(kernels::source_term(st, ns, nk, nkm1, n0, dt), (ns - n0) / (n0 * dt * dt),
                1e-12 * std::fabs((ns - n0) / (n0 * dt * dt)));
  }
}

TEST(SourceTerm, VanishesAtRestForAnyBetaGamma) {
  for (double beta : {0.8, 0.9, 1.0})
    for (double gamma : {0.001, 0.05, 1.0}) {
      const auto c = kernels::kondo_koshizuka2011_source(beta, gamma);
      EXPECT_EQ(kernels::source_term(c, 6.54, 6.54, 6.54, 6.54, 1e-3), 0.0);
    }
}

// The divergence model is exact for a linear velocity u = A r on a perfect
// lattice: sum_j w r_ij (x) r_ij / r^2 = (n0 / d) I by the lattice's
// symmetry, so <div u> = trace(A) to round-off (1e-12 of |A|).
template <int D>
void divergence_of_linear_is_trace(double re) {
  kernels::Mat<D> a;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) a.a[r][c] = 0.3 * (r + 1) - 0.7 * c + (r == c ? 1.0 : 0.0);
  const auto offsets = lattice_offsets<D>(re, 0.0, 1);
  std::vector<Vec<D>> vel;
  for (const auto& r : offsets) vel.push_back(kernels::mul(a, r));
  kernels::DivergenceSum<D> div{re, exec::View<const Vec<D>>{vel.data(), vel.size()},
                                Vec<D>::zero()};
  for (std::size_t k = 0; k < offsets.size(); ++k)
    div(static_cast<Index>(k), offsets[k], norm2(offsets[k]),
        kernels::weight_inside(std::sqrt(norm2(offsets[k])), Real(re)));
  double trace = 0;
  for (int d = 0; d < D; ++d) trace += a.a[d][d];
  EXPECT_NEAR(div.divergence(kernels::lattice_constants(D, re).n0), trace, 1e-12 * 3.0)
      << "D " << D << " re " << re;
}

TEST(Divergence, ExactForLinearVelocityOnPerfectLattice) {
  for (double re : {2.1, 3.1}) {
    divergence_of_linear_is_trace<2>(re);
    divergence_of_linear_is_trace<3>(re);
  }
}

// tanaka_masunaga2010: -div/dt where the PND is at n0; a compression
// (div < 0, n^k > n0) gives a positive source, as the standard term does.
TEST(SourceTerm, TanakaMasunagaDivergenceAndPndTerms) {
  EXPECT_DOUBLE_EQ(kernels::tanaka_masunaga2010_source(-2.0, 6.5, 6.5, 1e-3, 0.01), 2000.0);
  // 6.5 * 1.01 - 6.5 cancels to ~1e-14 relative
  EXPECT_NEAR(kernels::tanaka_masunaga2010_source(0.0, 6.5 * 1.01, 6.5, 1e-3, 0.05), 500.0,
              1e-9 * 500.0);
  EXPECT_GT(kernels::tanaka_masunaga2010_source(-1.0, 6.6, 6.5, 1e-3, 0.01), 0.0);
}

// khayyer_gotoh2009 (HS): Dn/Dt of a lattice in the uniform strain
// u = eps r (div u = d eps). Each pair stretches as r(t) = r (1 + eps t), so
// the exact derivative of the PND sum is sum_j w'(r) r eps = -eps sum_j re/r
// = -eps (n0 + N) (N pairs inside re): the functor must give it to
// round-off. The continuum's Dn/Dt = -n div u = -d eps n0 is the lattice
// value only as re grows: (n0 + N)/(d n0) = 1.417 in 2D at re = 2.1 (1.073
// in 3D), 1.034 at 20.1. Compression (eps < 0) must give a positive source.
template <int D>
double lattice_pnd_rate(double re, double eps, double& n0, int& pairs) {
  const auto offsets = lattice_offsets<D>(re, 0.0, 1);
  std::vector<Vec<D>> vel;
  for (const auto& r : offsets) vel.push_back(eps * r);
  kernels::PndRateSum<D> rate{re, exec::View<const Vec<D>>{vel.data(), vel.size()}, Vec<D>::zero()};
  n0 = 0;
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const double w = kernels::weight_inside(std::sqrt(norm2(offsets[k])), Real(re));
    rate(static_cast<Index>(k), offsets[k], norm2(offsets[k]), w);
    n0 += w;
  }
  pairs = static_cast<int>(offsets.size());
  return rate.rate;
}

TEST(SourceTerm, KhayyerGotohRateOfUniformStrain) {
  for (double eps : {-3.0, 2.0}) {
    double n0 = 0;
    int pairs = 0;
    const double rate = lattice_pnd_rate<2>(2.1, eps, n0, pairs);
    EXPECT_EQ(pairs, 12);
    EXPECT_NEAR(n0, kernels::lattice_constants(2, 2.1).n0, 1e-12);
    EXPECT_NEAR(rate, -eps * (n0 + pairs), 1e-12 * std::fabs(eps) * (n0 + pairs));
    EXPECT_NEAR(rate / (-2 * eps * n0), 1.4175, 1e-4);
    // the sign: compression is a pressure peak, an expansion a trough
    const double b = kernels::khayyer_gotoh2009_source(rate, n0, 1e-3);
    EXPECT_EQ(b > 0, eps < 0) << "eps " << eps;
    EXPECT_NEAR(b, rate / (n0 * 1e-3), 1e-12 * std::fabs(b));
  }
  // The same against a finite difference of the PND of the strained lattice
  // (central, step h: error of order (eps h)^2 = 1e-8 of the rate).
  for (double re : {2.1, 3.1}) {
    const double eps = -2.0, h = 5e-5;
    double n0 = 0;
    int pairs = 0;
    const double rate = lattice_pnd_rate<3>(re, eps, n0, pairs);
    double plus = 0, minus = 0;
    for (const auto& r : lattice_offsets<3>(re, 0.0, 1)) {
      plus += kernels::weight(norm(r) * (1 + eps * h), re);
      minus += kernels::weight(norm(r) * (1 - eps * h), re);
    }
    EXPECT_NEAR(rate, (plus - minus) / (2 * h), 1e-6 * std::fabs(rate)) << "re " << re;
  }
  // towards the continuum's -d eps n0 as the support widens
  double previous = 2;
  for (double re : {2.1, 3.1, 10.1, 20.1}) {
    double n0 = 0;
    int pairs = 0;
    const double ratio = lattice_pnd_rate<2>(re, 1.0, n0, pairs) / (-2 * n0);
    EXPECT_LT(ratio, previous) << "re " << re;
    EXPECT_GT(ratio, 1.0) << "re " << re;
    previous = ratio;
  }
  EXPECT_LT(previous, 1.04);
}

// khayyer_gotoh2011 (ECS): with n^k = n0 both error-compensating terms
// vanish and it is HS, whatever Dn^k/Dt; a compressed PND (n^k > n0) that
// is still being compressed adds to the source (more pressure), an expanded
// one that is still expanding takes from it; the terms are the paper's
// |e| Dn^k/Dt + |Dn^k/Dt| e, e = (n^k - n0)/n0.
TEST(SourceTerm, KhayyerGotohErrorCompensation) {
  const double n0 = 6.54, dt = 1e-3;
  for (double rate : {-40.0, 0.0, 25.0})
    for (double rate_k : {-30.0, 0.0, 15.0})
      EXPECT_EQ(kernels::khayyer_gotoh2011_source(rate, rate_k, n0, n0, dt),
                kernels::khayyer_gotoh2009_source(rate, n0, dt));
  const double hs = kernels::khayyer_gotoh2009_source(10.0, n0, dt);
  EXPECT_GT(kernels::khayyer_gotoh2011_source(10.0, 20.0, 1.02 * n0, n0, dt), hs);
  EXPECT_LT(kernels::khayyer_gotoh2011_source(10.0, -20.0, 0.98 * n0, n0, dt), hs);
  const double e = 0.02, rk = 20.0;
  EXPECT_NEAR(kernels::khayyer_gotoh2011_source(10.0, rk, (1 + e) * n0, n0, dt),
              (10.0 + e * rk + rk * e) / (n0 * dt), 1e-9 * hs);
  // a PND that has drifted but no longer moves is left to HS (beta = 0)
  EXPECT_NEAR(kernels::khayyer_gotoh2011_source(10.0, 0.0, (1 + e) * n0, n0, dt), hs, 1e-9 * hs);
}

// in_physical_time: for a PND history sampled from a smooth n(t) the source
// term tends, as dt -> 0, to c_acc n''/n0 + c_vel n'/(n0 dt_ref) +
// c_disp (n - n0)/(n0 dt_ref^2), independent of dt (the differences are
// first-order accurate, so the error halves with dt); written per step it
// grows as 1/dt^2. At and above dt_ref, and with dt_ref = 0, it is unchanged.
TEST(SourceTerm, InPhysicalTimeTendsToADtIndependentLimit) {
  const double n0 = 6.54, a = 0.01, w = 40.0, t = 0.3, dt_ref = 2e-4;
  const auto n = [&](double time) {
    return n0 * (1 + a * std::sin(w * time) + a);
  };
  const double dn = n0 * a * w * std::cos(w * t);
  const double d2n = -n0 * a * w * w * std::sin(w * t);
  for (const auto c0 :
       {kernels::kondo_koshizuka2011_source(0.8, 0.2), kernels::standard_source(0.2)}) {
    const double limit = c0.c_acc * d2n / n0 + c0.c_vel * dn / (n0 * dt_ref) +
                         c0.c_disp * (n(t) - n0) / (n0 * dt_ref * dt_ref);
    double previous_error = 0;
    for (int k = 1; k <= 6; ++k) {
      const double dt = dt_ref / std::pow(2.0, k);
      const auto c = kernels::in_physical_time(c0, dt, dt_ref);
      const double b = kernels::source_term(c, n(t + dt), n(t), n(t - dt), n0, dt);
      const double error = std::fabs(b - limit);
      if (k > 1) {
        EXPECT_LT(error, 0.6 * previous_error) << "dt " << dt;
      }
      previous_error = error;
      const double per_step = kernels::source_term(c0, n(t + dt), n(t), n(t - dt), n0, dt);
      EXPECT_GT(std::fabs(per_step), std::pow(4.0, k) * 0.9 * std::fabs(limit)) << "dt " << dt;
    }
    EXPECT_LT(previous_error, 0.05 * std::fabs(limit));
    for (const double dt : {dt_ref, 2 * dt_ref}) {
      const auto c = kernels::in_physical_time(c0, dt, dt_ref);
      EXPECT_EQ(c.c_acc, c0.c_acc);
      EXPECT_EQ(c.c_vel, c0.c_vel);
      EXPECT_EQ(c.c_disp, c0.c_disp);
    }
    EXPECT_EQ(kernels::in_physical_time(c0, 1e-6, 0.0).c_disp, c0.c_disp);
  }
}

TEST(SurfaceTensionKondo2007, LatticeSumsMatchReference) {
  // Computed independently of this code with the loop of TaroOmura/mps
  // (mps_fluid3D/src/particle.c): a column i at x = 1..n against all j at x <= 0.
  EXPECT_NEAR(kernels::kondo2007_lattice_sum(2, 3.1), 9.697339, 1e-6);
  EXPECT_NEAR(kernels::kondo2007_lattice_sum(2, 3.2), 12.026572, 1e-6);
  EXPECT_NEAR(kernels::kondo2007_lattice_sum(3, 3.1), 26.457674, 1e-6);
  EXPECT_NEAR(kernels::kondo2007_lattice_sum(3, 3.2), 33.887811, 1e-6);
}

TEST(SurfaceTensionKondo2007, ForceIsMinusPotentialDerivativeAndAntisymmetric) {
  const double l0 = 0.01, re = 3.2 * l0;
  for (double r = 0.3 * l0; r < re; r += 0.07 * l0) {
    const double h = 1e-7 * l0;
    const double dpdr = (kernels::kondo2007_potential(r + h, l0, re) -
                         kernels::kondo2007_potential(r - h, l0, re)) /
                        (2 * h);
    const Vec<2> rij{{r, 0.0}};
    const Vec<2> f = kernels::kondo2007_pair_force(rij, r, l0, re);
    // force on i along +r_ij (towards j) is -dP/d|r_ji|... i.e. -p'(r) e_ij
    EXPECT_NEAR(f[0], -dpdr, 1e-6 * l0 * l0);
    const Vec<2> fji = kernels::kondo2007_pair_force(rij * -1.0, r, l0, re);
    EXPECT_DOUBLE_EQ(fji[0], -f[0]);
  }
  // zero at the lattice spacing and at the cut-off; repulsive below l0
  EXPECT_NEAR(kernels::kondo2007_pair_force(Vec<2>{{l0, 0.0}}, l0, l0, re)[0], 0.0, 1e-18);
  EXPECT_LT(kernels::kondo2007_pair_force(Vec<2>{{0.5 * l0, 0.0}}, 0.5 * l0, l0, re)[0], 0.0);
  EXPECT_GT(kernels::kondo2007_pair_force(Vec<2>{{2 * l0, 0.0}}, 2 * l0, l0, re)[0], 0.0);
}

TEST(SurfaceTensionKondo2007, CoefficientScaling) {
  // C = 2 sigma l0^(d-1) / (S l0^3)
  const double sigma = 0.0728, l0 = 1e-3;
  EXPECT_NEAR(kernels::kondo2007_coefficient(3, sigma, l0, 3.2), 2 * sigma / (33.887811 * l0),
              1e-6 * 2 * sigma / (33.887811 * l0));
  // Young-Dupre: work of adhesion sigma (1 + cos theta) against cohesion 2 sigma.
  // Note theta = 90 deg gives C/2, not 0 (the reference notes say 0 there, which
  // contradicts their own formula); no adhesion is theta = 180 deg.
  EXPECT_NEAR(kernels::kondo2007_wall_coefficient(1.0, 90.0), 0.5, 1e-15);
  EXPECT_NEAR(kernels::kondo2007_wall_coefficient(1.0, 0.0), 1.0, 1e-15);
  EXPECT_NEAR(kernels::kondo2007_wall_coefficient(1.0, 180.0), 0.0, 1e-15);
}

TEST(Collision, ConservesMomentumAndOnlyActsWhenApproaching) {
  const Vec<2> rij{{0.004, 0.001}};
  const Vec<2> ui{{1.0, 0.2}}, uj{{-0.5, 0.1}};
  const double r2 = norm2(rij);
  const Vec<2> dui = kernels::collision_velocity_change(rij, r2, ui, uj, 0.2);
  const Vec<2> duj = kernels::collision_velocity_change(rij * -1.0, r2, uj, ui, 0.2);
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(dui[d] + duj[d], 0.0, 1e-15);
  // after the impulse the normal relative velocity is reversed and scaled by e
  const double before = dot(ui - uj, rij);
  const double after = dot((ui + dui) - (uj + duj), rij);
  EXPECT_NEAR(after, -0.2 * before, 1e-14);
  // separating pair: no change
  const Vec<2> none = kernels::collision_velocity_change(rij, r2, uj, ui, 0.2);
  EXPECT_EQ(none[0], 0.0);
  EXPECT_EQ(none[1], 0.0);
}

// ---- On every backend ------------------------------------------------------

class KernelsOnBackend : public test::BackendTest {};

// The kernels evaluated in a launch on the backend against the same inline
// function called here. On the host: the same bits. On CUDA nvcc contracts
// a * b + c into fused multiply-adds, which skips the rounding of a product:
// a change of at most an ulp of one term, and no term of these functions is
// larger than a few times the function's largest value over the samples, so
// 16 eps of that value bounds the difference.
TEST_P(KernelsOnBackend, PureKernelsMatchTheHost) {
  const exec::Backend b = backend();
  const std::size_t n = 1000;
  std::vector<Real> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = Real(i + 1) / Real(n);
  exec::Buffer<Real> xb(b), out(b, n * test::kKernelValues);
  exec::assign_from_host(xb, x);
  test::evaluate_kernel_samples(b, xb.cview(), out.view());
  const std::vector<Real> got = exec::to_host_vector(out);
  std::vector<Real> want(n * test::kKernelValues);
  for (std::size_t i = 0; i < n; ++i) {
    Real v[test::kKernelValues];
    test::kernel_samples(x[i], v);
    for (int k = 0; k < test::kKernelValues; ++k) want[static_cast<std::size_t>(k) * n + i] = v[k];
  }
  for (int k = 0; k < test::kKernelValues; ++k) {
    double scale = 0;
    for (std::size_t i = 0; i < n; ++i)
      scale = std::fmax(scale, std::fabs(want[static_cast<std::size_t>(k) * n + i]));
    EXPECT_GT(scale, 0) << "value " << k;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = static_cast<std::size_t>(k) * n + i;
      if (b == exec::Backend::host)
        ASSERT_EQ(got[at], want[at]) << "value " << k << " sample " << i;
      else
        ASSERT_NEAR(got[at], want[at], 16 * std::numeric_limits<Real>::epsilon() * scale)
            << "value " << k << " sample " << i;
    }
  }
}

/// Fluid particles on the lattice l0 * {-m .. m}^D, each but the one at the
/// origin jittered by up to jitter l0 per axis.
template <int D>
ParticleSet<D> lattice_particles(int m, Real l0, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const int side = 2 * m + 1;
  const int total = D == 2 ? side * side : side * side * side;
  ParticleSet<D> p(exec::Backend::host, static_cast<std::size_t>(total));
  for (int t = 0; t < total; ++t) {
    const int k[3] = {t % side - m, (t / side) % side - m, t / (side * side) - m};
    const bool origin = k[0] == 0 && k[1] == 0 && (D == 2 || k[2] == 0);
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = (k[d] + (origin ? 0.0 : u(rng))) * l0;
    const auto i = static_cast<std::size_t>(t);
    p.pos.data()[i] = x;
    p.vel.data()[i] = Vec<D>::zero();
    p.pressure.data()[i] = p.pnd.data()[i] = p.pnd_k.data()[i] = p.pnd_km1.data()[i] = 0;
    p.kind.data()[i] = kind_code(Kind::fluid);
    p.surface.data()[i] = 0;
    p.id.data()[i] = t;
  }
  return p;
}

/// Whether x (on the lattice of lattice_particles) has its whole
/// neighbourhood of radius re (in l0) inside the lattice.
template <int D>
bool interior(const Vec<D>& x, int m, Real l0, double re) {
  for (int d = 0; d < D; ++d)
    if (std::fabs(x[d]) > (m - std::ceil(re)) * l0 * (1 + 1e-9)) return false;
  return true;
}

SolverParams lattice_params(int dim, Real l0) {
  SolverParams s;
  s.dimension = dim;
  s.particle_spacing = l0;
  s.re_laplacian = dim == 3 ? 2.1 : 3.1;  // the case schema's defaults
  return s;
}

// ops::compute_pnd (for_each_neighbor + kernels::PndSum) on a perfect
// lattice gives the lattice's n0 at every interior particle. The pair
// weights differ from the lattice sum's by the rounding of r^2, sqrt(r^2)
// and re/r (a few eps of re/r <= 3.1 each, FMA or not), the sums by their
// order: at most 30 pairs x 13 eps, 400 eps < 1e-13 n0 (n0 >= 6.5).
template <int D>
void expect_lattice_pnd(exec::Backend b, double re) {
  const Real l0 = 0.01;
  const int m = 6;
  const ParticleSet<D> host = lattice_particles<D>(m, l0, 0.0, 1);
  ParticleSet<D> p(b);
  p.copy_from(host);
  NeighborSearch<D> nb(b);
  nb.update(p, Real(re) * l0, false);
  exec::Buffer<Real> out(b, p.size());
  ops::compute_pnd<D>(b, p.view(), nb.list(), Real(re) * l0, out.view());
  const std::vector<Real> pnd = exec::to_host_vector(out);
  const double n0 = kernels::lattice_constants(D, re).n0;
  int checked = 0;
  for (std::size_t i = 0; i < host.size(); ++i) {
    if (!interior<D>(host.pos.data()[i], m, l0, re)) continue;
    EXPECT_NEAR(pnd[i], n0, 1e-13 * n0) << "D " << D << " re " << re << " particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST_P(KernelsOnBackend, PndOfPerfectLatticeIsLatticeN0) {
  expect_lattice_pnd<2>(backend(), 2.1);
  expect_lattice_pnd<2>(backend(), 3.1);
  expect_lattice_pnd<3>(backend(), 2.1);
}

// ops::compute_pnd_rate (the HS source's Dn/Dt) on a perfect lattice in the
// uniform strain u = eps r: -eps (n0 + N) at every interior particle (see
// SourceTerm.KhayyerGotohRateOfUniformStrain; independent of l0), to the
// round-off of expect_lattice_pnd's sums times |eps| (re/r <= 3.1 per pair).
template <int D>
void expect_lattice_pnd_rate(exec::Backend b, double re, double eps) {
  const Real l0 = 0.01;
  const int m = 6;
  ParticleSet<D> host = lattice_particles<D>(m, l0, 0.0, 1);
  for (std::size_t i = 0; i < host.size(); ++i) host.vel.data()[i] = eps * host.pos.data()[i];
  ParticleSet<D> p(b);
  p.copy_from(host);
  NeighborSearch<D> nb(b);
  nb.update(p, Real(re) * l0, false);
  exec::Buffer<Real> out(b, p.size());
  ops::compute_pnd_rate<D>(b, p.view(), nb.list(), Real(re) * l0, out.view());
  const std::vector<Real> rate = exec::to_host_vector(out);
  const double n0 = kernels::lattice_constants(D, re).n0;
  const double pairs = double(lattice_offsets<D>(re, 0.0, 1).size());
  const double want = -eps * (n0 + pairs);
  int checked = 0;
  for (std::size_t i = 0; i < host.size(); ++i) {
    if (!interior<D>(host.pos.data()[i], m, l0, re)) continue;
    EXPECT_NEAR(rate[i], want, 1e-12 * std::fabs(want))
        << "D " << D << " re " << re << " particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST_P(KernelsOnBackend, PndRateOfUniformStrain) {
  expect_lattice_pnd_rate<2>(backend(), 2.1, -3.0);
  expect_lattice_pnd_rate<2>(backend(), 2.1, 2.0);
  expect_lattice_pnd_rate<3>(backend(), 2.1, -3.0);
}

/// <lap phi> at the particles, through ops::explicit_acceleration with
/// nu = 1, no gravity and no surface tension: the Laplacian model of the
/// production path (for_each_neighbor + kernels::ExplicitPairForces, whose
/// viscous part is kernels::LaplacianSum) applied to u_0 = phi.
/// phi = |x|^2 + 0.3 l0 x_0 (x from the origin particle, which is not jittered;
/// in units of l0 the field |x|^2 + 0.3 x_0 of the lattice-offset tests).
template <int D>
std::vector<Vec<D>> laplacian_of_quadratic(exec::Backend b, int m, double jitter,
                                           ParticleSet<D>& host) {
  const Real l0 = 0.01;
  host = lattice_particles<D>(m, l0, jitter, 3);
  for (std::size_t i = 0; i < host.size(); ++i) {
    const Vec<D> x = host.pos.data()[i];
    host.vel.data()[i][0] = norm2(x) + Real(0.3) * l0 * x[0];
  }
  SolverParams s = lattice_params(D, l0);
  s.kinematic_viscosity = 1;
  s.gravity = {0, 0, 0};
  const SchemeConstants c = make_scheme_constants(s);
  EXPECT_EQ(c.st_coefficient, 0);
  ParticleSet<D> p(b);
  p.copy_from(host);
  NeighborSearch<D> nb(b);
  nb.update(p, c.re_max, false);
  exec::Buffer<Vec<D>> acc(b, p.size());
  ops::explicit_acceleration<D>(b, p.view(), nb.list(), s, c, acc.view());
  return exec::to_host_vector(acc);
}

// The exact value is 2d. With the lattice lambda the model is exact on a
// perfect lattice by construction (lambda = sum r^2 w / sum w, and
// sum r w = 0 by symmetry), to round-off: phi and its differences carry
// about 256 eps l0^2 (|x| <= 8 l0), times 2d / lambda (lambda >= 2.6 l0^2
// in these units): below 1e-13, on either backend (FMA or not).
template <int D>
void expect_exact_on_perfect_lattice(exec::Backend b) {
  const int m = D == 2 ? 8 : 5;
  const double re = D == 2 ? 3.1 : 2.1;
  ParticleSet<D> host(exec::Backend::host);
  const std::vector<Vec<D>> acc = laplacian_of_quadratic<D>(b, m, 0.0, host);
  int checked = 0;
  for (std::size_t i = 0; i < host.size(); ++i) {
    if (!interior<D>(host.pos.data()[i], m, Real(0.01), re)) continue;
    EXPECT_NEAR(acc[i][0], 2.0 * D, 1e-12) << "D " << D << " particle " << i;
    for (int d = 1; d < D; ++d) EXPECT_EQ(acc[i][d], 0.0);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

// On a lattice jittered by 5 % of l0 (the origin particle fixed) the sums
// change at first order in the jitter amplitude; 5 % is the tolerance that
// follows. Checked at the origin, where phi is centred.
template <int D>
double laplacian_at_origin_of_jittered_lattice(exec::Backend b) {
  ParticleSet<D> host(exec::Backend::host);
  const std::vector<Vec<D>> acc = laplacian_of_quadratic<D>(b, 4, 0.05, host);
  for (std::size_t i = 0; i < host.size(); ++i)
    if (norm2(host.pos.data()[i]) == 0) return acc[i][0];
  ADD_FAILURE() << "no particle at the origin";
  return 0;
}

TEST_P(KernelsOnBackend, LaplacianOfQuadraticField) {
  expect_exact_on_perfect_lattice<2>(backend());
  expect_exact_on_perfect_lattice<3>(backend());
  EXPECT_NEAR(laplacian_at_origin_of_jittered_lattice<2>(backend()), 4.0, 0.05 * 4.0);
  EXPECT_NEAR(laplacian_at_origin_of_jittered_lattice<3>(backend()), 6.0, 0.05 * 6.0);
}

/// grad p at every particle of a free cluster (no wall, no dummy) through
/// ops::minimum_pressure, ops::lowest_pressure and ops::pressure_gradient, as
/// the solver calls them (one rank: the lowest pressure is the global one).
template <int D>
std::vector<Vec<D>> cluster_gradient(exec::Backend b, const ParticleSet<D>& host, Gradient g,
                                     SurfaceTensionModel st) {
  SolverParams s = lattice_params(D, Real(0.01));
  s.gradient = g;
  s.surface_tension_model = st;
  const SchemeConstants c = make_scheme_constants(s);
  ParticleSet<D> p(b);
  p.copy_from(host);
  NeighborSearch<D> nb(b);
  nb.update(p, c.re_max, false);
  exec::Buffer<Real> p_hat(b, p.size());
  exec::Buffer<Vec<D>> grad(b, p.size());
  exec::Buffer<std::uint8_t> fallback(b, p.size());
  ops::minimum_pressure<D>(b, p.view(), nb.list(), s, c, p_hat.view());
  const Real p_min = ops::lowest_pressure<D>(b, p.view(), s);
  ops::pressure_gradient<D>(b, p.view(), nb.list(), s, c, grad.view(), fallback.view(),
                            p_hat.cview(), p_min);
  return exec::to_host_vector(grad);
}

/// max_d |sum_i grad_i| / sum_i |grad_i|: the net pressure force on the
/// cluster relative to the forces on its particles.
template <int D>
double net_force_share(const std::vector<Vec<D>>& grad) {
  Vec<D> net = Vec<D>::zero();
  double total = 0;
  for (const Vec<D>& g : grad) {
    net += g;
    total += std::sqrt(double(norm2(g)));
  }
  double m = 0;
  for (int d = 0; d < D; ++d) m = std::fmax(m, std::fabs(double(net[d])));
  return m / total;
}

// A free cluster (a jittered lattice, 20 % of l0, no walls) with arbitrary
// pressures (uniform in [-500, 1500] Pa) and its outer layer flagged as free
// surface (fuerstenau2020 takes differences to a surface particle's own
// pressure there). khayyer_gotoh2008's pair terms are antisymmetric to the
// bit (kernels/gradient_khayyer_gotoh2008.hpp), and so are those of
// khayyer_gotoh2008_global_min (the same bracket, one shift), so the net force is only the
// rounding of the per-particle sums, at most a few tens of terms each of at
// most |grad_i|-sized parts: 1e4 eps of sum |grad_i| bounds it with room.
// The standard and corrected gradients are not antisymmetric: on this
// cluster their net force is of the order of the forces themselves, and
// the 1e-3 bound shows that the test can fail.
template <int D>
void expect_cluster_momentum(exec::Backend b) {
  const int m = D == 2 ? 7 : 4;
  const Real l0 = 0.01;
  ParticleSet<D> host = lattice_particles<D>(m, l0, 0.2, 13);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-500.0, 1500.0);
  for (std::size_t i = 0; i < host.size(); ++i) {
    host.pressure.data()[i] = static_cast<Real>(u(rng));
    host.surface.data()[i] = interior<D>(host.pos.data()[i], m, l0, 1.0) ? 0 : 1;
  }
  const double eps = std::numeric_limits<Real>::epsilon();
  for (SurfaceTensionModel st : {SurfaceTensionModel::none, SurfaceTensionModel::fuerstenau2020}) {
    const char* name = st == SurfaceTensionModel::none ? "none" : "fuerstenau2020";
    const double kg =
        net_force_share<D>(cluster_gradient<D>(b, host, Gradient::khayyer_gotoh2008, st));
    const double gm = net_force_share<D>(
        cluster_gradient<D>(b, host, Gradient::khayyer_gotoh2008_global_min, st));
    const double sd = net_force_share<D>(cluster_gradient<D>(b, host, Gradient::standard, st));
    const double in =
        net_force_share<D>(cluster_gradient<D>(b, host, Gradient::iribe_nakaza2011, st));
    std::printf(
        "D = %d, surface tension %s, |sum grad| / sum |grad|: khayyer_gotoh2008 %.3g, "
        "khayyer_gotoh2008_global_min %.3g, standard %.3g, iribe_nakaza2011 %.3g\n",
        D, name, kg, gm, sd, in);
    EXPECT_LT(kg, 1e4 * eps) << "D " << D << " surface tension " << name;
    EXPECT_LT(gm, 1e4 * eps) << "D " << D << " surface tension " << name;
    EXPECT_GT(sd, 1e-3) << "D " << D << " surface tension " << name;
    EXPECT_GT(in, 1e-3) << "D " << D << " surface tension " << name;
  }
}

TEST_P(KernelsOnBackend, KhayyerGotohConservesMomentumOfFreeCluster) {
  expect_cluster_momentum<2>(backend());
  expect_cluster_momentum<3>(backend());
}

/// The largest error |grad - a| / |a| of each model at the particles whose
/// neighbours' neighbourhoods are whole (two radii inside the lattice), for
/// p = 2000 Pa + a . x on a lattice jittered by `jitter` l0.
template <int D>
void linear_field_errors(exec::Backend b, double jitter, double err[4]) {
  const int m = D == 2 ? 8 : 7;
  const Real l0 = 0.01;
  ParticleSet<D> host = lattice_particles<D>(m, l0, jitter, 23);
  Vec<D> a;
  for (int d = 0; d < D; ++d) a[d] = Real(7e4) * (Real(0.7) - Real(1.3) * d);
  for (std::size_t i = 0; i < host.size(); ++i)
    host.pressure.data()[i] = Real(2000) + dot(a, host.pos.data()[i]);
  const Gradient models[4] = {Gradient::standard, Gradient::iribe_nakaza2011,
                              Gradient::khayyer_gotoh2008, Gradient::khayyer_gotoh2008_global_min};
  for (int k = 0; k < 4; ++k) {
    const std::vector<Vec<D>> g =
        cluster_gradient<D>(b, host, models[k], SurfaceTensionModel::none);
    err[k] = 0;
    int checked = 0;
    for (std::size_t i = 0; i < host.size(); ++i) {
      if (!interior<D>(host.pos.data()[i], m, l0, 2 * 2.1)) continue;
      err[k] = std::fmax(err[k], std::sqrt(double(norm2(g[i] - a)) / double(norm2(a))));
      ++checked;
    }
    EXPECT_GT(checked, 0);
  }
}

// The price of the symmetric bracket. On a perfect lattice p - p_hat is the
// same number at every particle whose neighbourhood is whole (the drop to
// its lowest neighbour), so (p_i - p_hat_i) + (p_j - p_hat_j) is a constant
// and its sum against r_ij w / r^2 vanishes by symmetry: khayyer_gotoh2008
// gives no gradient of a linear field at all (error 1), where the standard
// gradient is exact (to 1e-12 of |a|: p ~ 2e3 Pa, its round-off over the
// lattice's ~1e2 |a| l0 differences). On a jittered lattice (10 % of l0)
// none is exact: the standard and the corrected ones err by the shift's
// (p_i - p_hat_i) sum_j r_ij w / r^2, khayyer_gotoh2008 still misses the
// gradient (error about 2 here, printed). docs/validation.md gives the numbers.
// khayyer_gotoh2008_global_min's bracket is (p_j - p_i) + 2 (p_i - P) with
// one P for all: the first part is the exact difference, and the second's
// sum against r_ij w / r^2 vanishes on a perfect lattice but for round-off,
// of the same 1e-12 order (p_i - P is at most the lattice's ~1e4 Pa span).
template <int D>
void expect_linear_field_accuracy(exec::Backend b) {
  double perfect[4], jittered[4];
  linear_field_errors<D>(b, 0.0, perfect);
  linear_field_errors<D>(b, 0.1, jittered);
  EXPECT_LT(perfect[0], 1e-12) << "D " << D;
  EXPECT_LT(perfect[1], 1e-12) << "D " << D;
  EXPECT_NEAR(perfect[2], 1.0, 1e-9) << "D " << D;
  EXPECT_LT(perfect[3], 1e-12) << "D " << D;
  std::printf(
      "D = %d, linear p, max |grad - a| / |a|: perfect lattice standard %.3g, "
      "iribe_nakaza2011 %.3g, khayyer_gotoh2008 %.3g, khayyer_gotoh2008_global_min %.3g; "
      "jittered 0.1 l0: %.3g, %.3g, %.3g, %.3g\n",
      D, perfect[0], perfect[1], perfect[2], perfect[3], jittered[0], jittered[1], jittered[2],
      jittered[3]);
  EXPECT_GT(jittered[2], jittered[0]) << "D " << D;
}

TEST_P(KernelsOnBackend, KhayyerGotohGradientOfLinearField) {
  expect_linear_field_accuracy<2>(backend());
  expect_linear_field_accuracy<3>(backend());
}

// for_each_neighbor shows a functor exactly the pairs of the list inside its
// radius (a smaller one than the list's) that pass the kind filter: the
// count and the sum of j exactly, the sum of r^2 to its summation order
// (at most 2 x 40 eps of the sum). A jittered lattice, every third particle
// a dummy. (A pair within an ulp of the radius could flip under FMA; with
// a random jitter there is none.)
template <int D>
void expect_neighbor_visits(exec::Backend b) {
  const Real l0 = 0.01, radius = Real(2.1) * l0;
  ParticleSet<D> host = lattice_particles<D>(D == 2 ? 7 : 4, l0, 0.2, 5);
  for (std::size_t i = 0; i < host.size(); ++i)
    if (i % 3 == 1) host.kind.data()[i] = kind_code(Kind::dummy);
  ParticleSet<D> p(b);
  p.copy_from(host);
  NeighborSearch<D> nb(b);
  nb.update(p, Real(3.1) * l0, false);
  const std::size_t n = host.size();
  exec::Buffer<Index> count(b, n);
  exec::Buffer<std::int64_t> sum_j(b, n);
  exec::Buffer<Real> sum_r2(b, n);
  test::visit_non_dummy_neighbors<D>(b, p.view(), nb.list(), radius, count.view(), sum_j.view(),
                                     sum_r2.view());
  const std::vector<Index> got_count = exec::to_host_vector(count);
  const std::vector<std::int64_t> got_j = exec::to_host_vector(sum_j);
  const std::vector<Real> got_r2 = exec::to_host_vector(sum_r2);
  int visited = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Index want_count = 0;
    std::int64_t want_j = 0;
    Real want_r2 = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || host.kind.data()[j] == kind_code(Kind::dummy)) continue;
      const Real r2 = norm2(host.pos.data()[j] - host.pos.data()[i]);
      if (!(r2 < radius * radius)) continue;
      ++want_count;
      want_j += static_cast<std::int64_t>(j);
      want_r2 += r2;
    }
    ASSERT_EQ(got_count[i], want_count) << "particle " << i;
    ASSERT_EQ(got_j[i], want_j) << "particle " << i;
    EXPECT_NEAR(got_r2[i], want_r2, 80 * std::numeric_limits<Real>::epsilon() * want_r2);
    visited += want_count;
  }
  EXPECT_GT(visited, static_cast<int>(n));
}

TEST_P(KernelsOnBackend, ForEachNeighborVisitsThePairsInsideRadiusAndFilter) {
  expect_neighbor_visits<2>(backend());
  expect_neighbor_visits<3>(backend());
}

// The host's lane loop (neighbor_loop.hpp, SumsInLanes: blocks of
// kPairBlock list entries, each lane summing every eighth entry, the lanes
// added at the end) against a plain per-pair loop over the same list in list
// order that calls the kernels' scalar definitions. Every pair term is the
// same IEEE result in both (-ffp-contract=off keeps g++ from fusing a b + c);
// only the order of the additions differs, and two orders of N terms each
// lie within (N - 1) eps sum|term| of the exact sum, so they differ by at
// most 2 (N - 1) eps sum|term|. The lanes sum the moment matrix's upper
// triangle and mirror it, where the per-pair loop forms (s e_c) e_r below
// the diagonal: one rounding more per term, 2 eps sum|term| more. The bound
// used, (2 N + 4) eps sum|term|, covers both; a lane that added a pair
// twice, dropped one or weighed it wrongly misses it by orders of
// magnitude. The minimum pressure is exact in any order. A jittered
// lattice, every third particle a dummy, the list built for 3.1 l0 and
// summed on 2.1 l0, so that the radius and the kind filter both drop pairs
// inside blocks; list lengths are not multiples of 8.
struct RoundOffSum {
  Real sum = 0, magnitude = 0;
  int terms = 0;
  void add(Real t) {
    sum += t;
    magnitude += std::abs(t);
    ++terms;
  }
  Real bound() const {
    return Real(2 * terms + 4) * std::numeric_limits<Real>::epsilon() * magnitude;
  }
};

#define EXPECT_WITHIN_ROUND_OFF(lanes, ref, what, i)      \
  EXPECT_LE(std::abs((lanes) - (ref).sum), (ref).bound()) \
      << what << " of particle " << i << ": lanes " << (lanes) << ", list order " << (ref).sum

template <int D>
void expect_lane_loop_matches_per_pair_loop() {
  const Real l0 = 0.01, re = Real(2.1) * l0, re2 = re * re;
  ParticleSet<D> p = lattice_particles<D>(D == 2 ? 6 : 3, l0, 0.2, 11);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i % 3 == 1) p.kind.data()[i] = kind_code(Kind::dummy);
    p.pressure.data()[i] = static_cast<Real>(1000 * u(rng));
    for (int d = 0; d < D; ++d) p.vel.data()[i][d] = static_cast<Real>(u(rng));
  }
  NeighborSearch<D> nb(exec::Backend::host);
  nb.update(p, Real(3.1) * l0, true);
  const ParticleView<D> v = p.view();
  const NeighborList nl = nb.list();
  int visited = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    kernels::PndSum pnd{re};
    for_each_neighbor(v, nl, i, re2, AnyNeighbor{}, pnd);
    kernels::PndOffsetSum<D, true> both{re};
    for_each_neighbor(v, nl, i, re2, AnyNeighbor{}, both);
    kernels::MinimumPressure shift{v.pressure, v.pressure[i]};
    for_each_neighbor(v, nl, i, re2, NonDummyNeighbor{}, shift);
    kernels::GradientPairSum<D, true> grad{re, v.pressure, shift.min};
    for_each_neighbor(v, nl, i, re2, NonDummyNeighbor{}, grad);
    kernels::ExplicitPairForces<D, false> visc{};
    visc.viscous = {kernels::LaplacianPair{re}, v.vel, v.vel[i], Vec<D>::zero()};
    for_each_neighbor(v, nl, i, re2, AnyNeighbor{}, visc);

    RoundOffSum n, offsets[D], sum[D], moment[D][D], viscous[D];
    Real p_hat = v.pressure[i];
    for (Offset k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(nl.index[static_cast<std::size_t>(k)]);
      if (kernels::within(norm2(v.pos[j] - v.pos[i]), re2) && !v.is_dummy(j))
        p_hat = std::min(p_hat, v.pressure[j]);
    }
    for (Offset k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(nl.index[static_cast<std::size_t>(k)]);
      const Vec<D> rij = v.pos[j] - v.pos[i];
      const Real r2 = norm2(rij);
      if (!kernels::within(r2, re2)) continue;
      const Real w = kernels::weight_inside(std::sqrt(r2), re);
      n.add(w);
      const Vec<D> du = v.vel[j] - v.vel[i];
      for (int d = 0; d < D; ++d) {
        offsets[d].add(rij[d] * w);
        viscous[d].add(du[d] * w);
      }
      ++visited;
      if (v.is_dummy(j)) continue;
      const Vec<D> term = kernels::gradient_pair_term(rij, r2, w, v.pressure[j] - p_hat);
      const Real scale = kernels::iribe_nakaza_moment_scale(r2, w);
      for (int d = 0; d < D; ++d) {
        sum[d].add(term[d]);
        for (int c = 0; c < D; ++c) moment[d][c].add(scale * rij[d] * rij[c]);
      }
    }
    ASSERT_EQ(shift.min, p_hat) << "particle " << i;
    EXPECT_WITHIN_ROUND_OFF(pnd.n, n, "PND", i);
    EXPECT_WITHIN_ROUND_OFF(both.n, n, "PND with the offsets", i);
    for (int d = 0; d < D; ++d) {
      EXPECT_WITHIN_ROUND_OFF(both.offsets[d], offsets[d], "offset sum", i);
      EXPECT_WITHIN_ROUND_OFF(grad.sum[d], sum[d], "gradient sum", i);
      EXPECT_WITHIN_ROUND_OFF(visc.viscous.sum[d], viscous[d], "viscous sum", i);
      for (int c = 0; c < D; ++c)
        EXPECT_WITHIN_ROUND_OFF(grad.moment.a[d][c], moment[d][c], "moment", i);
    }
  }
  EXPECT_GT(visited, static_cast<int>(8 * p.size()));
}

TEST(NeighborLoop, LaneLoopMatchesPerPairLoopToRoundOff) {
  expect_lane_loop_matches_per_pair_loop<2>();
  expect_lane_loop_matches_per_pair_loop<3>();
}

// fuerstenau2020's colour (kernels/curvature.hpp, ColourSum) in lanes against
// its per-pair operator in list order, on its own radius of 3.2 l0, with a
// third of the particles walls (weight 1/2).
template <int D>
void expect_colour_lanes_match_per_pair_loop() {
  const Real l0 = 0.01, h = Real(3.2) * l0, h2 = h * h;
  ParticleSet<D> p = lattice_particles<D>(D == 2 ? 8 : 5, l0, 0.2, 13);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (i % 3 == 1) p.kind.data()[i] = kind_code(Kind::wall);
  NeighborSearch<D> nb(exec::Backend::host);
  nb.update(p, h, true);
  const ParticleView<D> v = p.view();
  const NeighborList nl = nb.list();
  int walls_seen = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    kernels::ColourSum<D> lanes{h, p.kind.cview()};
    for_each_neighbor(v, nl, i, h2, AnyNeighbor{}, lanes);
    kernels::ColourSum<D> pairs{h, p.kind.cview()};
    RoundOffSum colour, gradient[D], walls_as_fluid[D];
    bool wall_seen = false;
    for (Offset k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const Index j = nl.index[static_cast<std::size_t>(k)];
      const Vec<D> rij = v.pos[static_cast<std::size_t>(j)] - v.pos[i];
      const Real r2 = norm2(rij);
      if (!kernels::within(r2, h2)) continue;
      kernels::ColourSum<D> one{h, p.kind.cview()};
      one(j, rij, r2);
      pairs(j, rij, r2);
      wall_seen = wall_seen || p.kind.data()[static_cast<std::size_t>(j)] == kind_code(Kind::wall);
      colour.add(one.colour);
      for (int d = 0; d < D; ++d) {
        gradient[d].add(one.gradient[d]);
        walls_as_fluid[d].add(one.gradient_walls_as_fluid[d]);
      }
    }
    EXPECT_WITHIN_ROUND_OFF(lanes.colour, colour, "colour", i);
    for (int d = 0; d < D; ++d) {
      EXPECT_WITHIN_ROUND_OFF(lanes.gradient[d], gradient[d], "colour gradient", i);
      EXPECT_WITHIN_ROUND_OFF(lanes.gradient_walls_as_fluid[d], walls_as_fluid[d],
                              "gradient with walls as fluid", i);
    }
    if (wall_seen) ++walls_seen;
  }
  EXPECT_EQ(walls_seen, static_cast<int>(p.size()));
}

TEST(NeighborLoop, ColourLanesMatchPerPairLoopToRoundOff) {
  expect_colour_lanes_match_per_pair_loop<2>();
  expect_colour_lanes_match_per_pair_loop<3>();
}

// The fixed-size Cholesky solve of the colour fit (kernels/small_matrix.hpp):
// a Hilbert-like SPD system of 9 unknowns (3D) against its known solution,
// to its condition number times epsilon; a rank-deficient one refused.
TEST(SmallMatrix, CholeskySolvesAndRefusesASingularSystem) {
  constexpr int N = 9;
  Real a[N][N], b[N], x_true[N];
  for (int k = 0; k < N; ++k) x_true[k] = Real(1) + Real(k) / 3;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) a[r][c] = Real(1) / Real(r + c + 1) + (r == c ? Real(0.1) : 0);
  for (int r = 0; r < N; ++r) {
    b[r] = 0;
    for (int c = 0; c < N; ++c) b[r] += a[r][c] * x_true[c];
  }
  ASSERT_TRUE(kernels::cholesky_solve<N>(a, b, Real(1e-3)));
  for (int k = 0; k < N; ++k) EXPECT_NEAR(b[k], x_true[k], 1e-12) << "unknown " << k;
  Real s[N][N], rhs[N];
  for (int r = 0; r < N; ++r) {  // rank 1: the outer product of (1, 2, ..., N)
    rhs[r] = 1;
    for (int c = 0; c < N; ++c) s[r][c] = Real((r + 1) * (c + 1));
  }
  EXPECT_FALSE(kernels::cholesky_solve<N>(s, rhs, Real(1e-8)));
}

INSTANTIATE_TEST_SUITE_P(Backends, KernelsOnBackend, test::all_backends(), test::backend_name);

}  // namespace
}  // namespace mps
