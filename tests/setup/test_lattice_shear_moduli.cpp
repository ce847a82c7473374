#include <gtest/gtest.h>

#include <cmath>

#include "mps/kernels/surface_tension_kondo2007.hpp"
#include "mps/setup/lattice_shear_moduli.hpp"

namespace mps {
namespace {

/// Springs of stiffness k1 between nearest and k2 between next-nearest
/// neighbours, each at rest: the textbook square lattice, (C11 - C12)/2 =
/// k1/2 and C44 = k2 per unit area (the nearest-neighbour lattice alone has
/// no stiffness against diagonal shear).
PairEnergy springs(double k1, double k2) {
  PairEnergy e;
  e.cutoff = 1.5;
  auto k = [=](double r) {
    return r < 1.2 ? k1 : k2;
  };
  auto rest = [](double r) {
    return r < 1.2 ? 1.0 : std::sqrt(2.0);
  };
  e.first = [=](double r) {
    return k(r) * (r - rest(r));
  };
  e.second = [=](double r) {
    return k(r);
  };
  return e;
}

TEST(LatticeShearModuli, SpringLatticeHasTheTextbookModuli) {
  const ShearModuli g = lattice_shear_moduli(2, springs(3.0, 0.7));
  EXPECT_NEAR(g.axes, 1.5, 1e-12);
  EXPECT_NEAR(g.diagonal, 0.7, 1e-12);
  const ShearModuli nn = lattice_shear_moduli(2, springs(3.0, 0.0));
  EXPECT_NEAR(nn.diagonal, 0.0, 1e-12);
  // Simple cubic, nearest neighbours only: the same (C11 - C12)/2 = k1/2.
  PairEnergy cubic = springs(3.0, 0.0);
  cubic.cutoff = 1.2;
  const ShearModuli g3 = lattice_shear_moduli(3, cubic);
  EXPECT_NEAR(g3.axes, 1.5, 1e-12);
  EXPECT_NEAR(g3.diagonal, 0.0, 1e-12);
}

/// Energy per particle of the strained lattice, summed directly: the Born
/// sum's check by finite differences (an independent route).
double strained_energy(int dim, double re, double strain, bool diagonal) {
  const double c = kernels::kondo2007_coefficient(dim, 1.0, 1.0, re);
  const double fx = 1 + strain, fy = 1 / (1 + strain);
  const double h = std::sqrt(0.5);
  const int m = static_cast<int>(std::ceil(re)) + 2, mz = dim == 3 ? m : 0;
  double sum = 0;
  for (int x = -m; x <= m; ++x)
    for (int y = -m; y <= m; ++y)
      for (int z = -mz; z <= mz; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        double a = x, b = y;
        if (diagonal) {  // R diag(fx, fy) R^T with R the 45-degree turn
          const double p = h * (a + b), q = h * (b - a);
          a = h * (fx * p - fy * q);
          b = h * (fx * p + fy * q);
        } else {
          a *= fx;
          b *= fy;
        }
        const double r = std::sqrt(a * a + b * b + double(z) * z);
        sum += -c * kernels::kondo2007_potential(r, 1.0, re);
      }
  return 0.5 * sum;
}

TEST(LatticeShearModuli, Kondo2007BornSumMatchesFiniteDifferences) {
  const double h = 1e-4;
  for (int dim : {2, 3})
    for (double re : {2.5, 2.8, 3.2}) {
      const ShearModuli g = kondo2007_lattice_shear_moduli(dim, re);
      for (bool diagonal : {false, true}) {
        const double d2 =
            (strained_energy(dim, re, h, diagonal) - 2 * strained_energy(dim, re, 0, diagonal) +
             strained_energy(dim, re, -h, diagonal)) /
            (h * h);
        const double born = diagonal ? g.diagonal : g.axes;
        // central differences: O(h^2) truncation, O(eps E / h^2) round-off
        EXPECT_NEAR(d2 / 4, born, 1e-5 * (1 + std::fabs(born)))
            << "dim " << dim << " re " << re << (diagonal ? " diagonal" : " axes");
      }
    }
}

TEST(LatticeShearModuli, Kondo2007LatticeIsShearUnstableAtTheDefaultRadius) {
  // docs/validation.md, "Why the drops do not rest": at re_st = 3.2 l0 both
  // moduli are negative in 2D and 3D, at 2.8 l0 both are positive.
  for (int dim : {2, 3}) {
    const ShearModuli unstable = kondo2007_lattice_shear_moduli(dim, 3.2);
    EXPECT_LT(unstable.axes, 0) << dim;
    EXPECT_LT(unstable.diagonal, 0) << dim;
    const ShearModuli stable = kondo2007_lattice_shear_moduli(dim, 2.8);
    EXPECT_GT(stable.axes, 0) << dim;
    EXPECT_GT(stable.diagonal, 0) << dim;
  }
}

}  // namespace
}  // namespace mps
