// The curvature gates of issue #19 item 2 (LABELS validation): the median
// over surface particles of kappa R / (d - 1) within 5 % of 1 on circles
// (R = 10, 20, 40 l0) and spheres (R = 10, 20 l0) of particles, perfect and
// jittered by 0.05 l0 and 0.1 l0, and its scatter (the interquartile range)
// shrinking with R / l0. The colour kernel grows with the resolution as
// 3.2 l0 (R / 10 l0)^(2/3): at a fixed kernel in units of l0 a local
// estimator's noise is fixed in units of 1/l0, so relative to 1/R it grows
// as R / l0 and cannot shrink (docs/validation.md, "Curvature", where the
// default kernel's figures are given beside these).
//
// The sets: concentric rings and shells, whose outer layer is the circle or
// sphere, and the builder's lattice (the square or cubic lattice cut by the
// sphere). In 3D the lattice is held to the same gate. In 2D its outline is
// a staircase whose curvature at the kernel's scale varies with the angle
// (at R = 40 l0 from 0.77/R along the axes to 1.11/R at 10-30 degrees from
// them; the colour's exact half level has a median of 1.16/R there), so the
// median is the staircase's, not the circle's: the gate on it is the mean,
// which the total turning of the outline fixes.
#include <gtest/gtest.h>

#include <cmath>

#include "curvature_fixtures.hpp"

namespace mps::validation {
namespace {

double scaled_kernel(double r_over_l0) {
  return 3.2 * std::pow(r_over_l0 / 10, 2.0 / 3.0);
}

template <int D>
void expect_gate(std::initializer_list<double> radii, double jitter, bool lattice) {
  double previous_iqr = 1e300;
  for (double r : radii) {
    const double re_st = scaled_kernel(r);
    const CurvatureStats c =
        lattice ? drop_curvature<D>(r, jitter, re_st) : concentric_curvature<D>(r, jitter, re_st);
    EXPECT_NEAR(c.median, 1.0, 0.05) << D << "D R = " << r << " l0, jitter " << jitter;
    EXPECT_LT(c.iqr, previous_iqr) << D << "D R = " << r << " l0: the scatter must shrink";
    previous_iqr = c.iqr;
  }
}

TEST(CurvatureGates, Circles) {
  for (double jitter : {0.0, 0.05, 0.1}) expect_gate<2>({10, 20, 40}, jitter, false);
}
TEST(CurvatureGates, Spheres) {
  for (double jitter : {0.0, 0.05, 0.1}) expect_gate<3>({10, 20}, jitter, false);
}
TEST(CurvatureGates, LatticeSpheres) {
  for (double jitter : {0.0, 0.05, 0.1}) expect_gate<3>({10, 20}, jitter, true);
}
TEST(CurvatureGates, LatticeCirclesMean) {
  for (double jitter : {0.0, 0.05, 0.1})
    for (double r : {10.0, 20.0, 40.0}) {
      const CurvatureStats c = drop_curvature<2>(r, jitter, scaled_kernel(r));
      EXPECT_NEAR(c.mean, 1.0, 0.05) << "2D lattice R = " << r << " l0, jitter " << jitter;
    }
}

}  // namespace
}  // namespace mps::validation
