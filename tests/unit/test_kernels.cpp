// Kernel unit tests on perfect and jittered lattices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mps/kernels/collision.hpp"
#include "mps/kernels/gradient_iribe_nakaza2011.hpp"
#include "mps/kernels/gradient_standard.hpp"
#include "mps/kernels/laplacian.hpp"
#include "mps/kernels/lattice.hpp"
#include "mps/kernels/source_term.hpp"
#include "mps/kernels/surface_tension_kondo2007.hpp"
#include "mps/kernels/weight.hpp"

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

// The loops take w from r^2 (no square root outside re): the same value as
// weight(|r|) for every pair of the lattices the solver sees, support included.
TEST(Weight, FromSquaredDistanceEqualsWeightOfDistance) {
  EXPECT_EQ(kernels::weight_of_r2(0.0, 2.1), 0.0);
  EXPECT_EQ(kernels::weight_of_r2(2.1 * 2.1, 2.1), 0.0);
  EXPECT_FALSE(kernels::within(0.0, 4.41));
  for (double re : {2.1, 3.1, 3.2, 4.0})
    for (int a = 0; a <= 5; ++a)
      for (int b = 0; b <= 5; ++b)
        for (int c = 0; c <= 5; ++c) {
          // lattice offsets of spacing 0.01 as the solver computes them
          const Vec<3> d{(a + 0.5) * 0.01 - 0.5 * 0.01, (b + 0.5) * 0.01 - 0.5 * 0.01,
                         (c + 0.5) * 0.01 - 0.5 * 0.01};
          const double r2 = norm2(d);
          EXPECT_EQ(kernels::weight_of_r2(r2, re * 0.01), weight(std::sqrt(r2), re * 0.01))
              << a << " " << b << " " << c << " re " << re;
        }
}

// The table of shared/reference (lattice sums, as in MPS-Basic refvalues.cpp).
TEST(Lattice, MatchesReferenceTable) {
  std::ifstream in(std::string(MPS_SOURCE_DIR) + "/data/reference/lattice_constants.csv");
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

template <int D>
double laplacian_of_quadratic(double re, double jitter) {
  const auto offsets = lattice_offsets<D>(re, jitter, 3);
  const auto lc = kernels::lattice_constants(D, re);
  // phi = |x|^2 + 0.3 x_0 around x_i = 0: phi_j - phi_i = |r|^2 + 0.3 r_0.
  double s = 0;
  for (const auto& r : offsets) s += (norm2(r) + 0.3 * r[0]) * weight(norm(r), re);
  return kernels::laplacian_coefficient(D, lc.n0, lc.lambda) * s;
}

TEST(Laplacian, QuadraticField) {
  // The exact value is 2d. With the lattice lambda the model is exact on a
  // perfect lattice by construction (lambda = sum r^2 w / sum w), to round-off.
  EXPECT_NEAR(laplacian_of_quadratic<2>(3.1, 0.0), 4.0, 1e-12);
  EXPECT_NEAR(laplacian_of_quadratic<3>(2.1, 0.0), 6.0, 1e-12);
  // On a lattice jittered by 5 % of l0 the sums change at first order in the
  // jitter amplitude; 5 % is the tolerance that follows.
  EXPECT_NEAR(laplacian_of_quadratic<2>(3.1, 0.05), 4.0, 0.05 * 4.0);
  EXPECT_NEAR(laplacian_of_quadratic<3>(2.1, 0.05), 6.0, 0.05 * 6.0);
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

TEST(SurfaceTensionKondo2007, LatticeSumsMatchReference) {
  // mps-formulas.md section 3.2, computed independently there.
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

}  // namespace
}  // namespace mps
