#pragma once
// Thin drivers of the MPS step: each loops over particles and their CSR
// neighbours and calls the pure kernels of src/mps/kernels. All gather: a
// launch writes only entries of particle i. Each operator filters the shared
// neighbour list (built for the largest radius) by its own radius.
#include <cstddef>

#include "mps/core/params.hpp"
#include "mps/core/particle_set.hpp"
#include "mps/exec/buffer.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/operators/scheme_constants.hpp"

namespace mps::ops {

/// out[i] = sum_j w(r_ij, re) over every neighbour kind.
template <int D>
void compute_pnd(exec::Backend b, ParticleView<D> p, NeighborList nl, Real re,
                 exec::View<Real> out);

/// out[i] = Dn_i/Dt = -sum_j re/r_ij^3 (r_ij . u_ij) over the same pairs as
/// compute_pnd (kernels/pnd_rate.hpp), at the positions and velocities of p.
template <int D>
void compute_pnd_rate(exec::Backend b, ParticleView<D> p, NeighborList nl, Real re,
                      exec::View<Real> out);

/// Explicit acceleration of fluid particles: gravity + nu <lap u> + the
/// kondo2007 force / m (when c.st_coefficient != 0). Zero elsewhere.
template <int D>
void explicit_acceleration(exec::Backend b, ParticleView<D> p, NeighborList nl,
                           const SolverParams& s, const SchemeConstants& c, exec::View<Vec<D>> acc);

/// u* = u + dt a, r* = r + dt u* for fluid particles.
template <int D>
void predict(exec::Backend b, ParticleView<D> p, exec::View<const Vec<D>> acc, Real dt);

/// Collision model; scratch has n entries. Returns the number of particles
/// whose velocity changed.
template <int D>
std::size_t collide(exec::Backend b, ParticleView<D> p, NeighborList nl, const SolverParams& s,
                    const SchemeConstants& c, Real dt, exec::View<Vec<D>> scratch);

/// Puts back in front of the wall the fluid particles that reached the plane
/// of its first layer, at the collision distance, their velocity into the
/// wall reflected (kernels/wall_penetration.hpp); returns how many.
template <int D>
std::size_t keep_out_of_walls(exec::Backend b, ParticleView<D> p, NeighborList nl,
                              const SolverParams& s, const SchemeConstants& c);

/// Sets p.surface from p.pnd (n*), or from the PND on scheme.re_surface_test
/// where that radius is not re_pnd's; returns the number of surface particles.
template <int D>
std::size_t detect_free_surface(exec::Backend b, ParticleView<D> p, NeighborList nl,
                                const SolverParams& s, const SchemeConstants& c);

/// compute_pnd into p.pnd and detect_free_surface in one visit of each
/// particle's neighbours: the surface test of i reads only n*_i and, with
/// pnd_distribution, sum_j w r_ij, both sums of the same pairs. Returns the
/// number of surface particles; the same bits as the two in turn. With
/// scheme.re_surface_test on another radius: compute_pnd, then that test.
template <int D>
std::size_t pnd_and_free_surface(exec::Backend b, ParticleView<D> p, NeighborList nl,
                                 const SolverParams& s, const SchemeConstants& c);

/// The curvature of the free surface (kernels/curvature.hpp), in passes
/// that a decomposed run refreshes the ghosts between. surface_colour: the
/// colour sampled at fluid particles (0 elsewhere), at band ones the kernel
/// gradient's unit outward normal (zero elsewhere) and their depth below the
/// half level, and a fluid particle the PND test put on the surface without
/// a normal (inside the fluid) off it; surface_normals: the band particles'
/// normals from the fit of the sampled colour, with the wall adhesion;
/// surface_curvature:
/// kappa (sum of the principal curvatures, positive where the fluid is
/// convex) at fluid surface particles with a normal, 0 elsewhere;
/// smooth_on_surface: one pass of the weighted average along the surface;
/// young_laplace_pressure: sigma kappa at fluid surface particles; at wall
/// surface particles the Wendland-weighted mean of sigma kappa over the fluid
/// surface particles within re_surface_tension (the liquid's pressure where
/// the contact line meets the wall), 0 without any; 0 elsewhere.
template <int D>
void surface_colour(exec::Backend b, ParticleView<D> p, NeighborList nl, const SchemeConstants& c,
                    exec::View<Real> colour, exec::View<Vec<D>> normal, exec::View<Real> depth);
template <int D>
void surface_normals(exec::Backend b, ParticleView<D> p, NeighborList nl, const SchemeConstants& c,
                     exec::View<const Real> colour, exec::View<Vec<D>> normal);
template <int D>
void surface_curvature(exec::Backend b, ParticleView<D> p, NeighborList nl,
                       const SchemeConstants& c, exec::View<const Vec<D>> normal,
                       exec::View<const Real> depth, exec::View<Real> kappa);
template <int D>
void smooth_on_surface(exec::Backend b, ParticleView<D> p, NeighborList nl,
                       const SchemeConstants& c, exec::View<const Real> value,
                       exec::View<Real> out);
template <int D>
void young_laplace_pressure(exec::Backend b, ParticleView<D> p, NeighborList nl,
                            const SchemeConstants& c, Real sigma, exec::View<const Real> kappa,
                            exec::View<Real> out);

/// grad[i] for fluid particles with the chosen model, with the minimum-
/// pressure shift p_hat_i = min(p_i, p_j over non-dummy j within
/// re_gradient) found in the same pass over i's neighbours (a second pass
/// over them, from cache, instead of a kernel of its own); fallback[i] = 1
/// where iribe_nakaza2011 fell back to the standard gradient. Returns the count.
/// khayyer_gotoh2008 reads every particle's shift from p_hat instead
/// (minimum_pressure, then the ghosts refreshed), as many entries as the
/// particles the list names; the other models ignore it.
/// khayyer_gotoh2008_global_min takes p_min, the one shift of every pair
/// (lowest_pressure, reduced over the ranks); the others ignore it.
template <int D>
std::size_t pressure_gradient(exec::Backend b, ParticleView<D> p, NeighborList nl,
                              const SolverParams& s, const SchemeConstants& c,
                              exec::View<Vec<D>> grad, exec::View<std::uint8_t> fallback,
                              exec::View<const Real> p_hat = {}, Real p_min = 0);

/// The lowest pressure of the particles the gradient reads (non-dummy; with
/// fuerstenau2020 no dry wall), on this rank: khayyer_gotoh2008_global_min's
/// shift once the minimum over the ranks is taken.
template <int D>
Real lowest_pressure(exec::Backend b, ParticleView<D> p, const SolverParams& s);

/// p_hat[i] for every particle of p: the minimum-pressure shift of
/// pressure_gradient (min of p_i and its non-dummy neighbours' p within
/// re_gradient; with fuerstenau2020 no dry wall, and p_i itself at the free
/// surface), which khayyer_gotoh2008 needs at i's neighbours too.
template <int D>
void minimum_pressure(exec::Backend b, ParticleView<D> p, NeighborList nl, const SolverParams& s,
                      const SchemeConstants& c, exec::View<Real> p_hat);

/// skillen2013 particle shifting (kernels/particle_shifting.hpp): r += delta r
/// for fluid particles, from the positions, velocities and surface flags of
/// p; scratch has n entries.
template <int D>
void shift_particles(exec::Backend b, ParticleView<D> p, NeighborList nl, const SolverParams& s,
                     const SchemeConstants& c, Real dt, exec::View<Vec<D>> scratch);

/// Over the fluid particles of p: the sum of grad, how many there are, and
/// how many have a wall or dummy neighbour within re_gradient.
template <int D>
struct FluidForceSums {
  Vec<D> gradient = Vec<D>::zero();
  Real fluid = 0, anchored = 0;
  MPS_HD FluidForceSums operator+(const FluidForceSums& o) const {
    return FluidForceSums{gradient + o.gradient, fluid + o.fluid, anchored + o.anchored};
  }
};
template <int D>
FluidForceSums<D> fluid_force_sums(exec::Backend b, ParticleView<D> p, NeighborList nl,
                                   const SchemeConstants& c, exec::View<const Vec<D>> grad);

/// grad[i] -= mean for every fluid particle.
template <int D>
void remove_net_gradient(exec::Backend b, ParticleView<D> p, exec::View<Vec<D>> grad, Vec<D> mean);

/// u += dt a', r += dt^2 a' with a' = -grad / rho, fluid only.
template <int D>
void correct(exec::Backend b, ParticleView<D> p, exec::View<const Vec<D>> grad, Real density,
             Real dt);

}  // namespace mps::ops
