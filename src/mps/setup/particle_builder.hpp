#pragma once
// Initial particles from geometry primitives (host only).
#include <array>
#include <cstddef>

#include "mps/core/params.hpp"
#include "mps/core/particle_set.hpp"
#include "mps/setup/geometry.hpp"
#include "mps/setup/geometry_error.hpp"

namespace mps {

/// Builds the particles of g on the host (Backend::host):
/// - fluid boxes, containers and wall boxes use the global lattice
///   x = (k + 1/2) l0 on every axis (points with min < x < max, up to
///   1e-9 l0), l0 = s.particle_spacing;
/// - fluid spheres (circles in 2D) use the lattice center + k l0, points with
///   |x - center| < radius, or sum_d ((x_d - center_d) / a_d)^2 < 1 with
///   semi_axes a (ellipse/ellipsoid; radius must be the largest a_d);
/// - a container gets wall_layers wall layers just outside its inner box on
///   the sides (+-x, and +-z in 3D), the bottom (-y) and the top unless
///   open_top, then dummy layers outside those; corners are filled; open-top
///   walls reach up to max y. dummy_layers < 0 means
///   max(1, ceil(s.max_radius()) - wall_layers);
/// - a wall box is all wall particles (all dummy if dummy is set).
/// Boundary particles that coincide (two primitives sharing lattice points)
/// are merged, wall winning over dummy.
/// Order: fluid boxes, spheres, containers, wall boxes; id = 0..n-1;
/// velocities from the primitives; pressure, pnd*, surface zero.
/// Throws GeometryError for: no fluid, an empty or degenerate primitive, a
/// fluid particle closer than 0.5 l0 to a wall/dummy particle or to a fluid
/// particle of another primitive, and more than g.max_particles particles
/// (checked before anything is allocated).
template <int D>
ParticleSet<D> build_particles(const Geometry& g, const SolverParams& s);

/// Number of particles the primitives of g would create before merging
/// coincident boundary particles, computed without building anything (exact,
/// except that a sphere certainly above g.max_particles contributes a lower
/// bound). Throws GeometryError for degenerate primitives.
template <int D>
double count_particles(const Geometry& g, const SolverParams& s);

/// Dummy layers a container gets: c.dummy_layers, or, when negative,
/// max(1, ceil(s.max_radius()) - c.wall_layers).
int resolved_dummy_layers(const Container& c, const SolverParams& s);

/// {fluid, wall, dummy} counts (any backend; copies kinds to the host).
template <int D>
std::array<std::size_t, 3> count_by_kind(const ParticleSet<D>& p);

}  // namespace mps
