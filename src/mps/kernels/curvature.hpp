#pragma once
// Curvature of the free surface from the particles, for fuerstenau2020's
// Young-Laplace pressure sigma kappa (time/solver.cpp; docs/validation.md,
// "Surface tension (fuerstenau2020)").
//
// The surface is the half level of a smoothed colour function,
//   c(x) = sum_j m_j W(|x - x_j|, h)    (W Wendland C2, support h; m_j = 1
// for fluid, kColourWallWeight for walls and dummies),
// whose gradient gives the unit normal n = -grad c / |grad c| (outward) at
// the band particles: where the colour with walls counted as fluid has
// |grad c| h / c0 > kBandThreshold, c0 the colour of a full lattice. The
// normal's direction is that of a quadratic least-squares fit of c sampled
// at the fluid neighbours (ColourFitSum), not of the kernel's gradient at the
// particle (which stands within h of a wall, where the fit would be one-sided): the kernel's
// gradient tilts each normal against the particle's own displacement from the hole its neighbours
// leave (by -W''(0) e), and the curvature's fit then reads that tilt against the same positions.
// Next to a wall the normal is that of the static contact angle instead (blended with the colour's
// over a spacing further in: wall_adhesion_weight), the wall adhesion of Brackbill, Kothe & Zemach
// (1992, J. Comput. Phys. 100:335): n = -n_w cos(theta) + t_w sin(theta). At a surface particle i
// the normals of i and its band neighbours are fitted by weighted linear least squares along the
// surface (Wendland weights): in the plane normal to their mean normal, with orthonormal tangents
// t_a, n_j = a + sum_a (dn/dt_a) (t_a . r_ij), and
//   kappa_i = sum_a t_a . dn/dt_a,
// the surface divergence of the normal: exact for a linear field on any
// one-sided neighbourhood, and defined where the band is one layer thick.
// (A fit in all D coordinates, tr((I - a a^T/|a|^2) G) with n_j = a + G r_ij,
// is singular there: it gave kappa = 0 on flat faces in 3D and so no contact
// angle on them.) The intercept a is fitted, not i's own normal: anchoring
// the fit at n_i biased kappa upward by ~0.01/l0 at a jitter of 0.1 l0.
// kappa is that of the level through the neighbours' mean position; the
// surface lies further out by i's depth delta = (c_i - c0/2) / |grad c|
// less the mean offset along n, and kappa / (1 + kappa delta / (d-1)) moves
// it there (exact for a circle or a sphere). Then passes of a weighted
// average over surface neighbours smooth the lattice noise along the
// surface. Why each step, and what was measured: docs/validation.md, "Curvature".
#include <cmath>

#include "mps/core/particle_set.hpp"
#include "mps/kernels/pair_lanes.hpp"
#include "mps/kernels/small_matrix.hpp"
#include "mps/kernels/wendland_c2.hpp"

namespace mps::kernels {

/// Band particles carry a normal: |grad c| h / c0 above this. Below it the
/// colour is nearly flat (the interior) and its gradient's direction is noise.
inline constexpr Real kBandThreshold = Real(0.3);

/// The colour weight of wall and dummy particles: 1/2, the weight at which
/// the half level meets a wall at 90 degrees (a kernel centred on a contact
/// point at angle theta holds theta / 2 pi of fluid and half of wall). The
/// contact angle itself is the wall adhesion's (wall_adhesion_normal): with
/// the weight 1 - theta / pi as well, the drops of 60 and 120 degrees came
/// to 70 and 92 degrees, and with that weight alone to 89 and 133
/// (docs/validation.md, contact angle).
inline constexpr Real kColourWallWeight = Real(0.5);

/// The wall adhesion's reach (in l0, from the nearest wall or dummy
/// particle): band particles closer than kWallAdhesionFull take the
/// adhesion normal, those between it and kWallAdhesionReach a blend of it
/// and the colour's normal whose weight falls linearly to 0 at the reach.
/// On a lattice: the first fluid layer (1 l0 from the wall's first layer)
/// takes the wall's angle, the second (2 l0) half of it. The prescribed
/// normal is the boundary condition at the wall, and the blend relaxes it
/// over a spacing into the fluid. Both layers in full made a skirt of two
/// layers that spread along the floor of the 3D sessile drops (at 120
/// degrees out to 12-13 mm around a drop of 7.5 mm); the first alone gave
/// 72 degrees for an input of 60 in 2D (docs/validation.md, contact angle).
inline constexpr Real kWallAdhesionFull = Real(1.5);
inline constexpr Real kWallAdhesionReach = Real(2.5);

/// The weight of the adhesion normal at a particle whose nearest wall or
/// dummy particle is at distance sqrt(nearest2) (l0: the spacing).
MPS_HD inline Real wall_adhesion_weight(Real nearest2, Real l0) {
  const Real full = kWallAdhesionFull * l0, reach = kWallAdhesionReach * l0;
  if (!(nearest2 < reach * reach)) return Real(0);
  if (nearest2 <= full * full) return Real(1);
  return (reach - std::sqrt(nearest2)) / (reach - full);
}

/// The wall adhesion leaves a colour normal within 10 degrees of the wall's
/// alone (this is sin 10 deg, the smallest tangential part it acts on): such
/// a surface runs along the wall, a film over it and not a contact line, and
/// the adhesion would turn its noisy tangent into the normal. (On the 24 x
/// 12 l0 sessile drops it changes no angle.)
inline constexpr Real kContactLineMinTilt = Real(0.17364817766693033);

/// Brackbill, Kothe & Zemach (1992) wall adhesion: the outward unit normal
/// of the fluid at a wall, n = -n_w cos(theta) + t sin(theta), with n_w the
/// unit normal into the wall (towards_wall normalised) and t the unit
/// tangent of the wall in the plane of n_w and the colour's normal n,
/// pointing out of the fluid. n itself where there is no wall or n is
/// within 10 degrees of the wall's normal (kContactLineMinTilt).
template <int D>
MPS_HD inline Vec<D> wall_adhesion_normal(const Vec<D>& n, const Vec<D>& towards_wall,
                                          Real cos_theta, Real sin_theta) {
  const Real lw = norm(towards_wall);
  if (!(lw > Real(0))) return n;
  const Vec<D> nw = towards_wall * (Real(1) / lw);
  const Vec<D> along = n - nw * dot(n, nw);
  const Real lt = norm(along);
  if (!(lt > kContactLineMinTilt)) return n;
  return nw * (-cos_theta) + along * (sin_theta / lt);
}

/// Pair functor over all neighbours within h: the colour c_i (without the
/// particle itself) and its gradient, which points into the fluid; fluid
/// particles weigh 1, walls and dummies kColourWallWeight. Also the gradient
/// with walls weighing 1 (walls as fluid), which is zero along a wetted wall:
/// it decides which particles are at the free surface (the band), so that
/// a wall does not make every particle along it a band particle with a
/// normal into it.
template <int D>
struct ColourSum {
  Real h;
  exec::View<const std::uint8_t> kind;
  Real colour = 0;
  Vec<D> gradient = Vec<D>::zero();
  Vec<D> gradient_walls_as_fluid = Vec<D>::zero();
  MPS_HD void operator()(Index j, const Vec<D>& rij, Real r2) {
    const Real r = std::sqrt(r2);
    const bool fluid = kind[static_cast<std::size_t>(j)] == kind_code(Kind::fluid);
    const Real m = fluid ? Real(1) : kColourWallWeight;
    const Vec<D> slope = rij * wendland_c2_minus_slope_over_r(r, h);
    colour += m * wendland_c2(r, h);
    gradient += slope * m;
    gradient_walls_as_fluid += slope;
  }
#if !defined(__CUDA_ARCH__)
  /// The host's lane loop (neighbor_loop.hpp, SumsInLanes): the same sums,
  /// eight pairs at a time. Visited per pair, this pass (every fluid
  /// particle, on the colour's radius) took 19 % of a 3D crown's wall time
  /// (docs/performance.md, "The colour in lanes").
  struct Lanes {
    RealLanes colour;
    RealLanes gradient[D];
    RealLanes walls_as_fluid[D];
  };
  void start_lanes(Lanes&) const {}
  void add_block(Lanes& s, const PairLanes<D>& b) const {
    const RealLanes zero = lanes_of(0), one = lanes_of(1);
    const RealLanes r = make_lanes([&](int t) { return std::sqrt(b.r2[t]); });
    // Visited lanes lie within h (the loop's radius is h): the kernel
    // without its cut-off test, zeroed in the lanes not visited.
    const RealLanes w = b.visit ? wendland_c2_inside(r, h) : zero;
    const RealLanes slope = b.visit ? wendland_c2_minus_slope_over_r_inside(r, h) : zero;
    const LaneMask fluid = make_lanes<LaneMask>([&](int t) {
      return kind[static_cast<std::size_t>(b.j[t])] == kind_code(Kind::fluid) ? -1 : 0;
    });
    const RealLanes m = fluid ? one : lanes_of(kColourWallWeight);
    s.colour += m * w;
    for (int d = 0; d < D; ++d) {
      const RealLanes g = b.d[d] * slope;
      s.gradient[d] += g * m;
      s.walls_as_fluid[d] += g;
    }
  }
  void merge(const Lanes& s) {
    colour += lane_sum(s.colour);
    for (int d = 0; d < D; ++d) {
      gradient[d] += lane_sum(s.gradient[d]);
      gradient_walls_as_fluid[d] += lane_sum(s.walls_as_fluid[d]);
    }
  }
#endif
};

/// The colour at fluid particle i itself, its own kernel (W(0) = 1)
/// included: the value the colour fit samples.
MPS_HD inline Real sampled_colour(Real colour_without_self) {
  return colour_without_self + Real(1);
}

/// The band normal and depth of a particle from its ColourSum: normal zero
/// off the band; depth the distance to the half level c0/2 along the normal.
template <int D>
struct BandNormal {
  Vec<D> normal = Vec<D>::zero();
  Real depth = 0;
};

/// Whether the colour at the particle, its own kernel included, is above the
/// surface's half level c0 / 2.
template <int D>
MPS_HD inline bool inside_half_level(const ColourSum<D>& s, Real c0) {
  return sampled_colour(s.colour) >= Real(0.5) * c0;
}

/// The band membership, the kernel gradient's normal (the fit's fallback,
/// ColourFitSum) and the depth.
template <int D>
MPS_HD inline BandNormal<D> band_normal(const ColourSum<D>& s, Real c0) {
  BandNormal<D> out;
  if (!(norm(s.gradient_walls_as_fluid) * s.h > kBandThreshold * c0)) return out;
  const Real g = norm(s.gradient);
  if (!(g > Real(0))) return out;
  out.normal = s.gradient * (Real(-1) / g);
  out.depth = (sampled_colour(s.colour) - Real(0.5) * c0) / g;
  return out;
}

/// The colour fit's smallest pivot, relative to its diagonal entry: 1 - R^2 of
/// each basis function against those before it. Below it the neighbourhood
/// cannot tell the gradient from the quadratic terms (too thin or one-sided a
/// spread, as around a particle that has nearly left the surface) and the
/// kernel gradient's normal stands. On the jittered circles, spheres and
/// lattices of the curvature tests no fit comes near it; in the 2D mode-2
/// drop of R = 24 l0 the particles that had nearly left the tips fell to
/// 3e-3-1e-2, their fitted normals turned over within a few steps, and one was
/// thrown off with sigma kappa < 0 (docs/validation.md, "Curvature").
inline constexpr Real kColourFitConditioning = Real(3e-2);

/// Pair functor over all neighbours within h of a band particle i: the
/// weighted least-squares fit of the colour sampled at its fluid neighbours
/// (sampled_colour) about c_i, c_j - c_i = g . r_ij + (1/2) r_ij^T H r_ij
/// (Wendland weights, the offsets in units of h), whose g gives i's normal.
/// The quadratic term takes up the colour's curvature across the band, which
/// a linear fit on a one-sided neighbourhood turns into a tilt wherever the
/// neighbours are not spread evenly (measured on jittered circles:
/// docs/validation.md, "Curvature"). Walls and dummies are not sampled: the
/// colour at them would cost a pass over every wall and dummy particle (15
/// times the fluid's colour pass in the 3D sessile drop, whose container
/// holds 25 times as many of them as fluid), and a particle with one of them
/// within h keeps the kernel gradient's normal (fitted_normal). They give the
/// wall adhesion the direction towards the walls (sum of r_ij / |r_ij| over
/// wall and dummy neighbours) and the squared distance to the nearest of them.
template <int D>
struct ColourFitSum {
  static constexpr int N = D + D * (D + 1) / 2;
  Real h;
  exec::View<const Real> colour;
  exec::View<const std::uint8_t> kind;
  Real colour_i;
  Real moments[N][N] = {};
  Real rhs[N] = {};
  Vec<D> towards_wall = Vec<D>::zero();
  Real nearest_wall2 = Real(1e30);
  MPS_HD void operator()(Index j, const Vec<D>& rij, Real r2) {
    const std::size_t k = static_cast<std::size_t>(j);
    const Real r = std::sqrt(r2);
    if (kind[k] != kind_code(Kind::fluid)) {
      towards_wall += rij * (Real(1) / r);
      if (r2 < nearest_wall2) nearest_wall2 = r2;
      return;
    }
    const Real w = wendland_c2(r, h);
    const Real inv_h = Real(1) / h;
    Real phi[N];
    int n = 0;
    for (int a = 0; a < D; ++a) phi[n++] = rij[a] * inv_h;
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) phi[n++] = phi[a] * phi[b];
    const Real dc = w * (colour[k] - colour_i);
    for (int a = 0; a < N; ++a) {
      rhs[a] += phi[a] * dc;
      const Real wa = w * phi[a];
      for (int b = a; b < N; ++b) moments[a][b] += wa * phi[b];
    }
  }
  /// The fitted colour gradient g; false where the neighbourhood does not fix
  /// it (too few or too flat a spread of neighbours for a quadratic).
  MPS_HD bool gradient(Vec<D>& g) const {
    Real a[N][N];
    Real x[N];
    for (int r = 0; r < N; ++r) {
      x[r] = rhs[r];
      for (int c = 0; c < N; ++c) a[r][c] = moments[r][c];
    }
    if (!cholesky_solve<N>(a, x, kColourFitConditioning)) return false;
    for (int d = 0; d < D; ++d) g[d] = x[d] / h;
    return true;
  }
};

/// The unit outward normal of band particle i from its colour fit, then,
/// within reach of a wall (wall_adhesion_weight; l0 the spacing), blended
/// with the static contact angle's (cos_theta, sin_theta). The kernel
/// gradient's normal of band_normal stands where the fit is singular and
/// within h of a wall or dummy particle: walls are not sampled, and the fit
/// on the fluid's side alone let the 3D sessile drop of 60 degrees creep
/// along the floor to its container's walls (16 mm from the axis at 3 s,
/// where the cap's contact line is at 12.7 mm; docs/validation.md).
template <int D>
MPS_HD inline Vec<D> fitted_normal(const ColourFitSum<D>& s, const Vec<D>& kernel_normal,
                                   Real cos_theta, Real sin_theta, Real l0) {
  Vec<D> normal = kernel_normal;
  Vec<D> g;
  if (!(s.nearest_wall2 < s.h * s.h) && s.gradient(g)) {
    const Real len = norm(g);
    if (len > Real(0)) normal = g * (Real(-1) / len);
  }
  const Real a = wall_adhesion_weight(s.nearest_wall2, l0);
  if (a > Real(0)) {
    const Vec<D> wall = wall_adhesion_normal(normal, s.towards_wall, cos_theta, sin_theta);
    const Vec<D> blend = wall * a + normal * (Real(1) - a);
    const Real len = norm(blend);
    // Opposite normals (a blend of nearly zero length) take the wall's.
    normal = len > Real(1e-6) ? blend * (Real(1) / len) : wall;
  }
  return normal;
}

/// Pair functor over fluid neighbours within h: the weighted moments of a
/// linear least-squares fit of n_j against r_ij over the neighbours that carry
/// a normal and particle i itself (r = 0, weight W(0) = 1), with the
/// intercept a free: i's own normal, as noisy as any, does not anchor the fit.
template <int D>
struct NormalFitSum {
  Real h;
  exec::View<const Vec<D>> normal;
  Real weight = 0;
  Vec<D> offset = Vec<D>::zero();          ///< sum w r
  Vec<D> normals = Vec<D>::zero();         ///< sum w n
  Mat<D> moments = Mat<D>::zero();         ///< sum w r (x) r
  Mat<D> normal_moments = Mat<D>::zero();  ///< sum w n (x) r
  /// Starts the sums with particle i's own normal.
  MPS_HD NormalFitSum(Real h_, exec::View<const Vec<D>> normal_, const Vec<D>& normal_i)
      : h(h_), normal(normal_), weight(1), normals(normal_i) {}
  MPS_HD void operator()(Index j, const Vec<D>& rij, Real r2) {
    const Vec<D> nj = normal[static_cast<std::size_t>(j)];
    if (norm2(nj) == Real(0)) return;
    const Real w = wendland_c2(std::sqrt(r2), h);
    weight += w;
    offset += rij * w;
    normals += nj * w;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        moments.a[a][b] += w * rij[a] * rij[b];
        normal_moments.a[a][b] += w * nj[a] * rij[b];
      }
  }
};

/// An orthonormal basis of the plane normal to the unit vector n: D - 1
/// vectors (2D: n turned by 90 degrees; 3D: n x e, e the axis least
/// aligned with n, and n x that).
template <int D>
MPS_HD inline void tangent_basis(const Vec<D>& n, Vec<D> t[D - 1]) {
  if constexpr (D == 2) {
    t[0] = Vec<D>{-n[1], n[0]};
  } else {
    int axis = 0;
    for (int a = 1; a < D; ++a)
      if (std::fabs(n[a]) < std::fabs(n[axis])) axis = a;
    Vec<D> e = Vec<D>::zero();
    e[axis] = Real(1);
    const Vec<D> u{n[1] * e[2] - n[2] * e[1], n[2] * e[0] - n[0] * e[2], n[0] * e[1] - n[1] * e[0]};
    t[0] = u * (Real(1) / norm(u));
    t[1] = Vec<D>{n[1] * t[0][2] - n[2] * t[0][1], n[2] * t[0][0] - n[0] * t[0][2],
                  n[0] * t[0][1] - n[1] * t[0][0]};
  }
}

/// kappa at the half level from the sums of particle i, fitted along the
/// surface only: the offsets projected on the plane normal to the mean
/// normal n_mean, the normals fitted linearly in those D - 1 coordinates,
/// n_j = a + sum_a (dn/dt_a) (t_a . r_ij), and
///   kappa = sum_a t_a . dn/dt_a,
/// the surface divergence of n. The normal of nested level sets does not
/// change along the normal, so a fit in the plane loses nothing; a fit in
/// all D coordinates is singular where the band is one layer thick (a flat
/// face in 3D: kappa came out 0 there, also at a contact line) and ill-
/// conditioned where it nearly is. The fit's level is that of the
/// neighbours' weighted mean position, delta = depth - n . r_mean below the
/// surface (depth: i's own); kappa / (1 + kappa delta / (d-1)) moves it
/// there (exact for a circle or a sphere). 0 where the neighbourhood cannot
/// fix a slope.
template <int D>
MPS_HD inline Real surface_curvature(const NormalFitSum<D>& s, Real depth) {
  const Real inv_w = Real(1) / s.weight;
  const Vec<D> r_mean = s.offset * inv_w;
  const Vec<D> n_mean = s.normals * inv_w;
  const Real len = norm(n_mean);
  if (!(len > Real(0))) return Real(0);
  const Vec<D> n = n_mean * (Real(1) / len);
  Vec<D> t[D - 1];
  tangent_basis(n, t);
  // Centred moments m = sum w (r - r_mean)(r - r_mean)^T and
  // T = sum w (n_j - n_mean)(r - r_mean)^T, then their tangential parts.
  Mat<D> m, tm;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) {
      m.a[a][b] = s.moments.a[a][b] - s.weight * r_mean[a] * r_mean[b];
      tm.a[a][b] = s.normal_moments.a[a][b] - s.weight * n_mean[a] * r_mean[b];
    }
  constexpr int T = D - 1;
  Real mt[T][T];  // t_a^T m t_b
  Real nt[T][T];  // t_a^T T t_b: the tangential part of dn/dt_b
  for (int a = 0; a < T; ++a)
    for (int b = 0; b < T; ++b) {
      const Vec<D> mb = mul(m, t[b]);
      const Vec<D> tb = mul(tm, t[b]);
      mt[a][b] = dot(t[a], mb);
      nt[a][b] = dot(t[a], tb);
    }
  Real kappa = 0;
  if constexpr (T == 1) {
    // Neighbours spread along the normal alone fix no slope along the surface.
    if (!(mt[0][0] > Real(1e-3) * (m.a[0][0] + m.a[1][1]))) return Real(0);
    kappa = nt[0][0] / mt[0][0];
  } else {
    const Real det = mt[0][0] * mt[1][1] - mt[0][1] * mt[1][0];
    const Real scale = Real(0.5) * (mt[0][0] + mt[1][1]);
    if (!(scale > Real(0)) || !(det > Real(1e-3) * scale * scale)) return Real(0);
    // kappa = sum_ab nt[a][b] (mt^-1)[b][a]
    const Real i00 = mt[1][1] / det, i11 = mt[0][0] / det;
    const Real i01 = -mt[0][1] / det, i10 = -mt[1][0] / det;
    kappa = nt[0][0] * i00 + nt[0][1] * i10 + nt[1][0] * i01 + nt[1][1] * i11;
  }
  const Real level_depth = depth - dot(n, r_mean);
  const Real stretch = Real(1) + kappa * level_depth / Real(D - 1);
  // A level that would not reach the surface (a sliver thinner than the
  // depth) keeps the fit's own curvature.
  return stretch > Real(0.5) ? kappa / stretch : kappa;
}

/// Pair functor over surface fluid neighbours within h: the Wendland-
/// weighted sum of their curvature (the particle itself weighs W(0) = 1).
struct SurfaceAverageSum {
  Real h;
  exec::View<const Real> value;
  exec::View<const std::uint8_t> on_surface;
  Real sum = 0, weight = 0;
  template <int D>
  MPS_HD void operator()(Index j, const Vec<D>&, Real r2) {
    const std::size_t k = static_cast<std::size_t>(j);
    if (on_surface[k] == 0) return;
    const Real w = wendland_c2(std::sqrt(r2), h);
    sum += w * value[k];
    weight += w;
  }
};

}  // namespace mps::kernels
