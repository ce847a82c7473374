// kondo2007 surface tension against theory (LABELS validation; minutes).
// - Laplace pressure of a resting drop without gravity: dp = sigma / R (2D),
//   2 sigma / R (3D), measured as the time-averaged mean pressure of the
//   particles with r < R/2 relative to the free-surface particles (p = 0,
//   Dirichlet), R the volume-equivalent radius. This is the test that was to
//   decide the factor 2 of C(sigma) (mps-formulas.md section 3.2).
// - Mode-2 oscillation period of an ellipse/ellipsoid drop against
//   Rayleigh-Lamb: omega^2 = 6 sigma / (rho R^3) (2D), 8 sigma / (rho R^3) (3D).
// - A square drop relaxes towards a circle.
// Tolerance 10 % (the criterion): the discretisation error of a drop
// of R = 10-16 l0 (surface layer of re_st = 3.2 l0) is expected at that level.
// Results of the current model: docs/validation.md, "Surface tension (kondo2007)".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "surface_tension_runs.hpp"

namespace mps::validation {
namespace {

constexpr double kTolerance = 0.10;

template <int D>
void check_laplace(double r_over_l0, double end_time) {
  DropSetup d;
  d.dim = D;
  d.radius = static_cast<Real>(r_over_l0 * d.l0);
  d.nu = 2e-4;  // damps the start-up of the lattice (decay 4 nu / R^2 ~ 5/s)
  d.end_time = static_cast<Real>(end_time);
  d.average_from = static_cast<Real>(end_time / 2);
  const DropResult r = run_drop<D>(d);
  const double ratio = r.p_inner_mean / r.dp_theory;
  std::printf(
      "%dD R = %.2f l0 (%zu particles): p(r < R/2) = %.3f +- %.3f Pa, theory %.3f Pa, "
      "ratio %.3f\n",
      D, r.radius_eff / d.l0, r.particles, r.p_inner_mean, r.p_inner_std, r.dp_theory, ratio);
  EXPECT_NEAR(ratio, 1.0, kTolerance);
}

TEST(SurfaceTensionValidation, LaplacePressure2D_R10) {
  check_laplace<2>(10, 0.5);
}
TEST(SurfaceTensionValidation, LaplacePressure2D_R16) {
  check_laplace<2>(16, 0.5);
}
TEST(SurfaceTensionValidation, LaplacePressure3D_R10) {
  check_laplace<3>(10, 0.15);
}

/// Period of the mode-2 oscillation from s(t) = rms(x) - rms(y): twice the
/// time of the first minimum of s (smoothed over 1/20 of the theoretical
/// period) below half its initial value.
double measured_period(const std::vector<DropSample>& smp, double t_theory) {
  const double w = t_theory / 20;
  std::vector<double> t, s;
  for (const auto& q : smp) {
    t.push_back(q.t);
    s.push_back(q.rms[0] - q.rms[1]);
  }
  std::vector<double> sm(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    double sum = 0, n = 0;
    for (std::size_t j = 0; j < s.size(); ++j)
      if (std::fabs(t[j] - t[i]) <= w / 2) {
        sum += s[j];
        n += 1;
      }
    sm[i] = sum / n;
  }
  for (std::size_t i = 1; i + 1 < sm.size(); ++i)
    if (sm[i] < 0.5 * sm[0] && sm[i] <= sm[i - 1] && sm[i] <= sm[i + 1]) return 2 * t[i];
  return 0;
}

template <int D>
void check_oscillation(double r_over_l0) {
  DropSetup d;
  d.dim = D;
  const double eps = 0.15;
  const double rr = r_over_l0 * d.l0;
  if (D == 2)
    d.semi_axes = {Real(rr * (1 + eps)), Real(rr / (1 + eps)), 0};
  else
    d.semi_axes = {Real(rr * (1 + eps)), Real(rr / std::sqrt(1 + eps)),
                   Real(rr / std::sqrt(1 + eps))};
  d.radius = d.semi_axes[0];
  d.nu = 1e-5;  // decay rate 4 nu / R^2 = 0.3/s: shifts omega by < 0.1 %
  const double omega2 = (D == 2 ? 6.0 : 8.0) * d.sigma / (d.density * rr * rr * rr);
  const double t_theory = 2 * M_PI / std::sqrt(omega2);
  d.end_time = static_cast<Real>(0.8 * t_theory);
  d.average_from = d.end_time;
  const DropResult r = run_drop<D>(d);
  const double t_meas = measured_period(r.samples, t_theory);
  std::printf(
      "%dD R = %.1f l0 (%zu particles): mode-2 period %.4f s, Rayleigh-Lamb %.4f s, "
      "ratio %.3f\n",
      D, r_over_l0, r.particles, t_meas, t_theory, t_meas / t_theory);
  EXPECT_NEAR(t_meas / t_theory, 1.0, kTolerance);
}

TEST(SurfaceTensionValidation, OscillationPeriod2D_R10) {
  check_oscillation<2>(10);
}
TEST(SurfaceTensionValidation, OscillationPeriod2D_R14) {
  check_oscillation<2>(14);
}
TEST(SurfaceTensionValidation, OscillationPeriod3D_R8) {
  check_oscillation<3>(8);
}
TEST(SurfaceTensionValidation, OscillationPeriod3D_R10) {
  check_oscillation<3>(10);
}

TEST(SurfaceTensionValidation, SquareDropRelaxesTowardsCircle) {
  const SolverParams s = drop_solver_params(DropSetup{});
  Geometry g;
  FluidBox b;
  b.min = {-0.012, -0.012, 0};
  b.max = {0.012, 0.012, 0};
  g.fluid_boxes.push_back(b);
  ParticleSet<2> ps = build_particles<2>(g, s);
  Solver<2> solver(s, ps, 0.0, 0);
  solver.initialize(true);
  const double r = volume_radius(2, ps.size(), s.particle_spacing);
  const DropSample s0 = sample_drop(ps, r, 0, 0);
  const double start = s0.outline_max / s0.outline_min;  // about sqrt(2) for the square
  double late = 0, n = 0;
  while (solver.time() < 0.3) {
    solver.step();
    if (solver.time() > 0.2) {
      const DropSample q = sample_drop(ps, r, solver.time(), 0);
      late += q.outline_max / q.outline_min;
      n += 1;
    }
  }
  late /= n;
  std::printf("square drop: outline r_max / r_min %.3f at t = 0, %.3f at t = 0.2-0.3 s\n", start,
              late);
  // The outline (outermost particle of 32 sectors) of a lattice circle has
  // r_max / r_min ~ 1 + 1/R (1.07 at R = 13.5 l0); the square starts near 1.41. Halving the excess
  // is the relaxation the model must show within ~2 capillary times.
  EXPECT_LT(late - 1, 0.5 * (start - 1));
}

}  // namespace
}  // namespace mps::validation
