#pragma once
// Particle circles, spheres and blocks and the curvature that fuerstenau2020
// computes on them (Solver::free_surface_curvature, kernels/curvature.hpp),
// for test_curvature.cpp (default suite) and test_curvature_gates.cpp
// (validation). docs/validation.md, "Curvature".

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "surface_tension_runs.hpp"

namespace mps::validation {

struct CurvatureStats {
  std::size_t surface = 0;
  double median = 0;  ///< of kappa R / (d - 1)
  double mean = 0;    ///< of kappa R / (d - 1)
  double iqr = 0;     ///< interquartile range of kappa R / (d - 1)
};

inline double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double x = q * double(v.size() - 1);
  const std::size_t k = static_cast<std::size_t>(x);
  const double f = x - double(k);
  return k + 1 < v.size() ? v[k] * (1 - f) + v[k + 1] * f : v[k];
}

inline SolverParams curvature_params(int dim) {
  DropSetup d;
  d.dim = dim;
  d.model = SurfaceTensionModel::fuerstenau2020;
  return drop_solver_params(d);
}

template <int D>
ParticleSet<D> fluid_particles(const std::vector<Vec<D>>& x) {
  ParticleSet<D> p(exec::Backend::host, x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    p.pos.data()[i] = x[i];
    p.vel.data()[i] = Vec<D>::zero();
    p.pressure.data()[i] = p.pnd.data()[i] = p.pnd_k.data()[i] = p.pnd_km1.data()[i] = 0;
    p.kind.data()[i] = kind_code(Kind::fluid);
    p.surface.data()[i] = 0;
    p.id.data()[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

/// A disc or ball of radius R (in l0) whose particles lie on concentric
/// rings or shells r_k = R - (k + 1/2) l0, about l0 apart along each (shells:
/// a Fibonacci lattice): a particle set whose outermost layer is a circle or
/// sphere, the surface at R, unlike the builder's lattice, whose outline is
/// a staircase of steps of l0.
template <int D>
std::vector<Vec<D>> concentric_ball(double r_over_l0, double l0) {
  std::vector<Vec<D>> x;
  for (int k = 0;; ++k) {
    const double r = r_over_l0 - (k + 0.5);
    if (r < 0.3) {
      if (r > -0.2) x.push_back(Vec<D>::zero());
      break;
    }
    if (D == 2) {
      const int m = std::max(1, static_cast<int>(std::lround(2 * M_PI * r)));
      for (int j = 0; j < m; ++j) {
        const double t = 2 * M_PI * (j + 0.5 * (k % 2)) / m;
        Vec<D> v = Vec<D>::zero();
        v[0] = static_cast<Real>(r * std::cos(t) * l0);
        v[1] = static_cast<Real>(r * std::sin(t) * l0);
        x.push_back(v);
      }
    } else {
      const int m = std::max(1, static_cast<int>(std::lround(4 * M_PI * r * r)));
      for (int j = 0; j < m; ++j) {
        const double q = j + 0.5;
        const double phi = std::acos(1 - 2 * q / m);
        const double th = M_PI * (1 + std::sqrt(5.0)) * q + k;
        Vec<D> v = Vec<D>::zero();
        v[0] = static_cast<Real>(r * std::cos(th) * std::sin(phi) * l0);
        v[1] = static_cast<Real>(r * std::sin(th) * std::sin(phi) * l0);
        if (D == 3) v[D - 1] = static_cast<Real>(r * std::cos(phi) * l0);
        x.push_back(v);
      }
    }
  }
  return x;
}

/// kappa at the surface particles of ps (after initialize()).
template <int D>
std::vector<double> surface_kappa(ParticleSet<D>& ps, const SolverParams& s,
                                  std::vector<Vec<D>>* where = nullptr) {
  Solver<D> solver(s, ps, 0.0, 0);
  solver.initialize(true);
  const exec::View<const Real> view = solver.free_surface_curvature();
  std::vector<Real> kappa(view.size());
  exec::copy_bytes(kappa.data(), view.data(), view.size() * sizeof(Real));
  std::vector<double> k;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.surface.data()[i] != 0) {
      k.push_back(kappa[i]);
      if (where) where->push_back(ps.pos.data()[i]);
    }
  return k;
}

template <int D>
CurvatureStats stats_of(std::vector<double> k, double r) {
  for (double& v : k) v *= r / (D - 1);
  CurvatureStats out;
  out.surface = k.size();
  out.median = quantile(k, 0.5);
  for (double v : k) out.mean += v / double(k.size());
  out.iqr = quantile(k, 0.75) - quantile(k, 0.25);
  return out;
}

/// re_st: the colour kernel in l0 (re_surface_tension), 0 for the default.
template <int D>
CurvatureStats concentric_curvature(double r_over_l0, double jitter, double re_st = 0) {
  SolverParams s = curvature_params(D);
  if (re_st > 0) s.re_surface_tension = static_cast<Real>(re_st);
  const double l0 = s.particle_spacing;
  ParticleSet<D> ps = fluid_particles<D>(concentric_ball<D>(r_over_l0, l0));
  jitter_fluid(ps, jitter, l0, 7);
  const CurvatureStats out = stats_of<D>(surface_kappa(ps, s), r_over_l0 * l0);
  std::printf(
      "%dD concentric R = %.0f l0, jitter %.2f l0, kernel %.2f l0: %zu surface particles, "
      "kappa R/(d-1) median %.4f, IQR %.4f\n",
      D, r_over_l0, jitter, double(s.re_surface_tension), out.surface, out.median, out.iqr);
  return out;
}

template <int D>
CurvatureStats drop_curvature(double r_over_l0, double jitter, double re_st = 0) {
  DropSetup d;
  d.dim = D;
  d.model = SurfaceTensionModel::fuerstenau2020;
  d.radius = static_cast<Real>(r_over_l0 * d.l0);
  d.re_surface_tension = static_cast<Real>(re_st);
  const SolverParams s = drop_solver_params(d);
  ParticleSet<D> ps = build_particles<D>(drop_geometry(d), s);
  jitter_fluid(ps, jitter, d.l0, 7);
  const CurvatureStats out = stats_of<D>(surface_kappa(ps, s), volume_radius(D, ps.size(), d.l0));
  std::printf(
      "%dD lattice R = %.0f l0, jitter %.2f l0, kernel %.2f l0: %zu surface particles, "
      "kappa R/(d-1) median %.4f, IQR %.4f, mean %.4f\n",
      D, r_over_l0, jitter, double(s.re_surface_tension), out.surface, out.median, out.iqr,
      out.mean);
  return out;
}

/// A free block of fluid (builder lattice, 56 x 12 l0, or 40 x 40 x 12 l0):
/// the top face away from the edges is flat; the corners are bounded. "Away"
/// is more than the estimator's reach, 4 kernels (13 l0): the colour's fit
/// samples the colour a kernel out, the normals' fit reads those normals a
/// kernel further, and the smoothing pass one more.
struct BlockCurvature {
  double flat_median = 0, flat_max = 0, elsewhere_max = 0;  ///< kappa l0
};

template <int D>
BlockCurvature block_curvature(double jitter) {
  const SolverParams s = curvature_params(D);
  const Real l0 = s.particle_spacing;
  Geometry g;
  FluidBox b;
  const double half = (D == 2 ? 28 : 20) * l0, height = 12 * l0;
  b.min = {Real(-half), 0, Real(-half)};
  b.max = {Real(half), Real(height), Real(half)};
  if (D == 2) b.min[2] = b.max[2] = 0;
  g.fluid_boxes.push_back(b);
  ParticleSet<D> ps = build_particles<D>(g, s);
  jitter_fluid(ps, jitter, l0, 3);
  std::vector<Vec<D>> x;
  const std::vector<double> k = surface_kappa(ps, s, &x);
  double flat_max = 0, corner_max = 0;
  std::vector<double> flat;
  for (std::size_t i = 0; i < k.size(); ++i) {
    bool inner = x[i][1] > height - 2 * l0;
    for (int d = 0; d < D; d += 2) inner = inner && std::fabs(x[i][d]) < half - 13 * l0;
    if (inner) {
      flat.push_back(k[i] * l0);
      flat_max = std::max(flat_max, std::fabs(k[i] * l0));
    } else {
      corner_max = std::max(corner_max, std::fabs(k[i] * l0));
    }
  }
  const double median = quantile(flat, 0.5);
  std::printf(
      "%dD block, jitter %.2f l0: flat top (%zu particles) kappa l0 median %.2e, max |.| "
      "%.2e; elsewhere max |kappa l0| %.3f\n",
      D, jitter, flat.size(), median, flat_max, corner_max);
  return BlockCurvature{median, flat_max, corner_max};
}

}  // namespace mps::validation
