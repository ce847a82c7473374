// The free-surface curvature of fuerstenau2020 (kernels/curvature.hpp) where
// it is met (default suite, label unit): on particle circles and spheres
// whose outer layer lies on the circle or sphere (concentric rings and
// shells), the median over surface particles of kappa R / (d - 1) within
// 5 % of 1 at R = 10, 20, 40 l0 (2D) and 10, 20 l0 (3D), its error falling
// with resolution; on the flat top of a block, more than the estimator's
// reach (four kernel radii, 13 l0) from its edges, |kappa| l0 below 1e-6 on
// the lattice (the normals there are all vertical: zero but for round-off
// through the fit; 1.3e-16 measured) and its median below 1e-2 jittered by
// 0.05 l0 (the jitter's slope noise, 0.05 l0 over a kernel of 3.2 l0,
// divided by that length);
// at the edges and corners |kappa| l0 at most 1.5 (a curvature radius of
// no less than two thirds of a spacing: bounded, where the true one is
// infinite). The gates with jittered and builder's lattices, on a kernel
// that grows with the resolution: test_curvature_gates.cpp. Numbers:
// docs/validation.md, "Curvature".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "curvature_fixtures.hpp"
#include "mps/kernels/curvature.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/operators/operators.hpp"
#include "mps/operators/scheme_constants.hpp"

namespace mps::validation {
namespace {

template <int D>
void expect_converging_on_concentric_balls(std::initializer_list<double> radii) {
  double previous = 1;
  for (double r : radii) {
    const CurvatureStats c = concentric_curvature<D>(r, 0.0);
    const double error = std::fabs(c.median - 1);
    EXPECT_LT(error, 0.05) << D << "D R = " << r << " l0";
    EXPECT_LT(error, previous) << D << "D R = " << r << " l0: the error must fall with R / l0";
    previous = error;
  }
}

TEST(Curvature, ConvergesOnConcentricCircles) {
  expect_converging_on_concentric_balls<2>({10, 20, 40});
}

TEST(Curvature, ConvergesOnConcentricSpheres) {
  expect_converging_on_concentric_balls<3>({10, 20});
}

TEST(Curvature, FlatSurfaceIsFlatAndCornersAreBounded) {
  const BlockCurvature b2 = block_curvature<2>(0.0), b3 = block_curvature<3>(0.0);
  EXPECT_LT(b2.flat_max, 1e-6);
  EXPECT_LT(b3.flat_max, 1e-6);
  EXPECT_LT(b2.elsewhere_max, 1.5);
  EXPECT_LT(b3.elsewhere_max, 1.5);
  const BlockCurvature j2 = block_curvature<2>(0.05), j3 = block_curvature<3>(0.05);
  EXPECT_LT(std::fabs(j2.flat_median), 1e-2);
  EXPECT_LT(std::fabs(j3.flat_median), 1e-2);
  EXPECT_LT(j2.elsewhere_max, 1.5);
  EXPECT_LT(j3.elsewhere_max, 1.5);
}

// A particle or a few of them on their own (spray) have a flat colour below
// the half level: they stay surface particles, Dirichlet values of the PPE.
// Taken for the interior, as a flat colour above it is, they were blocks of
// unknowns with no boundary value (a singular PPE), and the lab crown with
// fuerstenau2020 diverged (docs/validation.md).
template <int D>
void expect_spray_on_the_surface() {
  const SolverParams s = curvature_params(D);
  const double l0 = s.particle_spacing;
  std::vector<Vec<D>> x;
  for (int cluster = 0; cluster < 3; ++cluster)  // 1, 2 and 3 particles in a row, 20 l0 apart
    for (int k = 0; k <= cluster; ++k) {
      Vec<D> v = Vec<D>::zero();
      v[0] = static_cast<Real>(20 * cluster * l0);
      v[1] = static_cast<Real>(k * l0);
      x.push_back(v);
    }
  ParticleSet<D> ps = fluid_particles<D>(x);
  const std::vector<double> k = surface_kappa(ps, s);
  EXPECT_EQ(k.size(), x.size()) << D << "D: every spray particle is a surface particle";
  for (double v : k) EXPECT_TRUE(std::isfinite(v));
}

TEST(Curvature, SprayStaysOnTheSurface) {
  expect_spray_on_the_surface<2>();
  expect_spray_on_the_surface<3>();
}

// A band one layer thick (a flat face in 3D, where the band is the outer
// layer alone, and the layers next to a wall, whose normals the wall
// adhesion tilts): particles on the plane x = 0 whose normals are those of a
// cylinder of radius R about the z axis, n = (1, y/R, 0)/|.|, carry the
// curvature 1/R. A fit in all D coordinates is singular there (it gave 0, so
// the 3D sessile drops had no contact angle on their flat faces); the fit
// along the surface is exact for a linear normal, and the normalisation's
// cubic term, (h/R)^2 / 2 at most over the kernel, is the tolerance.
template <int D>
void expect_one_layer_curvature(double r_over_h) {
  const Real h = Real(3.2e-3), radius = static_cast<Real>(r_over_h * h);
  const Real step = h / 4;
  std::vector<Vec<D>> offset, normal;
  for (int a = -4; a <= 4; ++a)
    for (int b = (D == 3 ? -4 : 0); b <= (D == 3 ? 4 : 0); ++b) {
      Vec<D> r = Vec<D>::zero();
      r[1] = a * step;
      if (D == 3) r[D - 1] = b * step;
      if (norm(r) >= h) continue;
      Vec<D> n = Vec<D>::zero();
      n[0] = 1;
      n[1] = r[1] / radius;
      offset.push_back(r);
      normal.push_back(n * (Real(1) / norm(n)));
    }
  Vec<D> n_i = Vec<D>::zero();
  n_i[0] = 1;
  kernels::NormalFitSum<D> sum(h, exec::View<const Vec<D>>{normal.data(), normal.size()}, n_i);
  for (std::size_t j = 0; j < offset.size(); ++j)
    if (norm2(offset[j]) > 0) sum(static_cast<Index>(j), offset[j], norm2(offset[j]));
  const double kappa = kernels::surface_curvature(sum, Real(0));
  EXPECT_NEAR(kappa * radius, 1.0, 0.5 / (r_over_h * r_over_h))
      << D << "D, R = " << r_over_h << " h";
}

// The normal of a surface particle moved along a flat surface by delta: the
// surface stays flat at the kernel's scale, and only the colour's particle-
// scale dipole (the particle against the hole it left) tilts the normal. The
// kernel gradient at the particle reads that dipole where its slope is
// steepest, -W''(0) delta (measured: 0.70 delta / l0 rad in 2D, 0.32 in 3D,
// at h = 3.2 l0), and this tilt biased the curvature of jittered circles low
// (docs/validation.md, "Curvature"); the quadratic fit of the colour sampled
// at the neighbours spreads it over the kernel: less than half of it (0.40
// and 0.31 of it measured), at both moves.
template <int D>
std::pair<double, double> tilts_of_a_moved_particle(double delta_over_l0) {
  const Real l0 = Real(1e-3), h = Real(3.2) * l0, h2 = h * h;
  std::vector<Vec<D>> x;
  const int half = 10, layers = 8;
  for (int a = -half; a <= half; ++a)
    for (int b = (D == 3 ? -half : 0); b <= (D == 3 ? half : 0); ++b)
      for (int y = 0; y < layers; ++y) {
        Vec<D> v = Vec<D>::zero();
        v[0] = a * l0;
        v[1] = -y * l0;
        if (D == 3) v[2] = b * l0;
        x.push_back(v);
      }
  std::size_t moved = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (norm2(x[i]) == Real(0)) moved = i;
  x[moved][0] += static_cast<Real>(delta_over_l0) * l0;
  std::vector<std::uint8_t> kind(x.size(), kind_code(Kind::fluid));
  const exec::View<const std::uint8_t> kinds{kind.data(), kind.size()};
  auto over_neighbours = [&](std::size_t i, auto& sum) {
    for (std::size_t j = 0; j < x.size(); ++j) {
      const Vec<D> rij = x[j] - x[i];
      const Real r2 = norm2(rij);
      if (j != i && r2 < h2) sum(static_cast<Index>(j), rij, r2);
    }
  };
  std::vector<Real> colour(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    kernels::ColourSum<D> sum{h, kinds};
    over_neighbours(i, sum);
    colour[i] = kernels::sampled_colour(sum.colour);
  }
  kernels::ColourSum<D> own{h, kinds};
  over_neighbours(moved, own);
  const Real c0 = static_cast<Real>(kernels::wendland_c2_lattice_sum(D, 3.2));
  const kernels::BandNormal<D> band = kernels::band_normal(own, c0);
  kernels::ColourFitSum<D> fit{h, exec::View<const Real>{colour.data(), colour.size()}, kinds,
                               colour[moved]};
  over_neighbours(moved, fit);
  const Vec<D> fitted = kernels::fitted_normal(fit, band.normal, Real(0), Real(1), l0);
  return {std::asin(std::fabs(band.normal[0])), std::asin(std::fabs(fitted[0]))};
}

TEST(Curvature, FittedNormalTiltsLessThanHalfAsMuchAsTheKernels) {
  for (int dim : {2, 3}) {
    const auto [kernel_1, fit_1] =
        dim == 2 ? tilts_of_a_moved_particle<2>(0.1) : tilts_of_a_moved_particle<3>(0.1);
    const auto [kernel_2, fit_2] =
        dim == 2 ? tilts_of_a_moved_particle<2>(0.05) : tilts_of_a_moved_particle<3>(0.05);
    std::printf(
        "%dD, moved by 0.1 / 0.05 l0: kernel normal tilted by %.4f / %.4f rad, fitted %.2e / "
        "%.2e rad\n",
        dim, kernel_1, kernel_2, fit_1, fit_2);
    EXPECT_GT(kernel_2, 0.1 * 0.05) << dim << "D: the dipole must tilt the kernel's normal";
    EXPECT_LT(fit_1, 0.5 * kernel_1) << dim << "D, moved by 0.1 l0";
    EXPECT_LT(fit_2, 0.5 * kernel_2) << dim << "D, moved by 0.05 l0";
  }
}

// Within h of a wall the colour fit, which samples only the fluid, is one-
// sided; there the kernel gradient's normal stands (beyond the adhesion's
// reach of 2.5 l0 unchanged, closer blended with the wall's as before). A
// fit on the fluid's side alone let the 3D sessile drop of 60 degrees creep
// along the floor to its container's walls (docs/validation.md).
TEST(Curvature, KernelNormalStandsWithinAKernelOfAWall) {
  const Real l0 = Real(1e-3), h = Real(3.2) * l0;
  std::vector<Real> colour(2, Real(1));  // [1], the wall's, is not read
  std::vector<std::uint8_t> kind{kind_code(Kind::fluid), kind_code(Kind::wall)};
  kernels::ColourFitSum<2> fit{h, exec::View<const Real>{colour.data(), colour.size()},
                               exec::View<const std::uint8_t>{kind.data(), kind.size()}, Real(2)};
  // Fluid samples whose colour falls along +x: the fit's normal is +x.
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b) {
      if (a == 0 && b == 0) continue;
      const Vec<2> r{a * l0, b * l0};
      colour[0] = Real(2) - Real(0.1) * a - Real(0.001) * (a * a + b * b);
      fit(0, r, norm2(r));
    }
  const Vec<2> kernel_normal{0, 1};
  const Vec<2> far = kernels::fitted_normal(fit, kernel_normal, Real(0), Real(1), l0);
  EXPECT_NEAR(far[0], 1.0, 1e-12) << "no wall within h: the fit's normal";
  const Vec<2> wall_at{0, Real(-3) * l0};  // beyond the adhesion's reach, within h
  fit(1, wall_at, norm2(wall_at));
  const Vec<2> near = kernels::fitted_normal(fit, kernel_normal, Real(0), Real(1), l0);
  EXPECT_EQ(near[0], kernel_normal[0]);
  EXPECT_EQ(near[1], kernel_normal[1]);
}

TEST(Curvature, OneLayerBandCarriesItsCurvature) {
  for (double r : {3.0, 10.0}) {
    expect_one_layer_curvature<2>(r);
    expect_one_layer_curvature<3>(r);
  }
}

// The Dirichlet values of fuerstenau2020's PPE: sigma kappa at fluid surface
// particles; at a wall on the surface (a dry wall) the Wendland-weighted
// mean of sigma kappa over the fluid surface particles within h, the
// liquid's pressure where a contact line meets the wall (0 there made the
// liquid at the contact line press into the wall and along it); 0 at a dry
// wall out of reach of the liquid, at dummies and inside the fluid.
TEST(Curvature, WallsAtTheContactLineTakeTheLiquidsPressure) {
  SolverParams s = curvature_params(2);
  const SchemeConstants c = make_scheme_constants(s);
  const Real l0 = s.particle_spacing, sigma = s.surface_tension;
  std::vector<Vec<2>> x = {{0, 0}, {l0, 0}, {2 * l0, 0}, {0, -l0}, {20 * l0, -l0}, {l0, -l0}};
  ParticleSet<2> ps = fluid_particles<2>(x);
  // 0, 1: fluid surface; 2: fluid inside; 3: wall at the contact line;
  // 4: a wall far from the liquid; 5: a dummy.
  const std::uint8_t surface[] = {1, 1, 0, 1, 1, 0};
  for (std::size_t i = 0; i < x.size(); ++i) ps.surface.data()[i] = surface[i];
  ps.kind.data()[3] = ps.kind.data()[4] = kind_code(Kind::wall);
  ps.kind.data()[5] = kind_code(Kind::dummy);
  NeighborSearch<2> nb(exec::Backend::host);
  nb.update(ps, c.re_max, false);
  const std::vector<Real> kappa = {100, 200, 300, 0, 0, 0};
  std::vector<Real> out(x.size(), -1);
  ops::young_laplace_pressure<2>(exec::Backend::host, ps.view(), nb.list(), c, sigma,
                                 exec::View<const Real>{kappa.data(), kappa.size()},
                                 exec::View<Real>{out.data(), out.size()});
  const Real h = c.re_surface_tension;
  const Real w0 = kernels::wendland_c2(l0, h),
             w1 = kernels::wendland_c2(std::sqrt(Real(2)) * l0, h);
  EXPECT_DOUBLE_EQ(out[0], sigma * 100);
  EXPECT_DOUBLE_EQ(out[1], sigma * 200);
  EXPECT_EQ(out[2], 0);
  EXPECT_NEAR(out[3], sigma * (w0 * 100 + w1 * 200) / (w0 + w1), 1e-12);
  EXPECT_EQ(out[4], 0);
  EXPECT_EQ(out[5], 0);
}

// Brackbill et al.'s wall adhesion: the normal it gives makes the contact
// angle with the wall, lies in the plane of the wall's normal and the
// colour's, points out of the fluid along the wall, and is a unit vector.
template <int D>
void expect_adhesion_normal_at(double theta_deg, const Vec<D>& colour_normal) {
  const double theta = theta_deg * 3.14159265358979323846 / 180;
  Vec<D> down = Vec<D>::zero();
  down[1] = Real(-3);  // towards a floor, not normalised
  const Vec<D> n = kernels::wall_adhesion_normal(colour_normal, down, Real(std::cos(theta)),
                                                 Real(std::sin(theta)));
  EXPECT_NEAR(norm(n), 1, 1e-12);
  // The angle inside the fluid between the floor and the surface is the
  // angle between the outward normal and the floor's outward (upward) normal.
  EXPECT_NEAR(std::acos(std::clamp(double(n[1]), -1.0, 1.0)) * 180 / 3.14159265358979323846,
              theta_deg, 1e-9);
  // Along the wall it points where the colour's normal does (out of the drop).
  Vec<D> along = colour_normal;
  along[1] = 0;
  EXPECT_GT(dot(n, along), 0);
  EXPECT_NEAR(std::fabs(dot(n, along)), std::sin(theta) * norm(along), 1e-12);
}

TEST(Curvature, WallAdhesionNormalMakesTheContactAngle) {
  for (double theta : {30.0, 60.0, 90.0, 120.0, 150.0}) {
    expect_adhesion_normal_at<2>(theta, Vec<2>{0.8, 0.6});
    expect_adhesion_normal_at<2>(theta, Vec<2>{-0.6, -0.8});
    expect_adhesion_normal_at<3>(theta, Vec<3>{0.48, 0.6, 0.64});
  }
  // No wall, or a colour normal within 10 degrees of the wall's (a film
  // along the wall, no contact line): the colour's normal stays.
  const Vec<2> up{0, 1};
  EXPECT_EQ(norm(kernels::wall_adhesion_normal(up, Vec<2>{0, -1}, Real(0.5), Real(0.866)) - up), 0);
  EXPECT_EQ(norm(kernels::wall_adhesion_normal(up, Vec<2>{0, 0}, Real(0.5), Real(0.866)) - up), 0);
  const Vec<2> tilted{Real(std::sin(0.15)), Real(std::cos(0.15))};  // 8.6 degrees
  EXPECT_EQ(
      norm(kernels::wall_adhesion_normal(tilted, Vec<2>{0, -1}, Real(0.5), Real(0.866)) - tilted),
      0);
}

// The adhesion's weight: the wall's angle in full on the first fluid layer
// (1 l0 from the wall's first layer on a lattice), half of it on the second
// (2 l0), none from 2.5 l0 on, linear in the distance in between so that a
// particle moving off the wall sees its normal turn without a jump.
TEST(Curvature, WallAdhesionFadesOverASpacing) {
  const Real l0 = 1e-3;
  auto weight = [&](double d) {
    return kernels::wall_adhesion_weight(Real(d * d) * l0 * l0, l0);
  };
  EXPECT_EQ(weight(0.5), 1);
  EXPECT_EQ(weight(1.0), 1);
  EXPECT_NEAR(weight(1.5), 1, 1e-12);
  EXPECT_NEAR(weight(2.0), 0.5, 1e-12);
  EXPECT_NEAR(weight(2.25), 0.25, 1e-12);
  EXPECT_EQ(weight(2.5), 0);
  EXPECT_EQ(weight(4.0), 0);
  for (double d = 1.5; d < 2.5; d += 0.1) EXPECT_GE(weight(d), weight(d + 0.1)) << d;
}

}  // namespace
}  // namespace mps::validation
