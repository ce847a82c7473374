#include "mps/time/solver.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "mps/exec/parallel.hpp"
#include "mps/operators/operators.hpp"
#include "mps/time/divergence_error.hpp"

namespace mps {

namespace detail {

/// Index of the first particle with a non-finite position, velocity or
/// pressure, or n if there is none.
template <int D>
std::size_t first_non_finite(exec::Backend b, ParticleView<D> p) {
  return exec::reduce_min<std::size_t>(
      b, "check_finite", p.n, MPS_LAMBDA(std::size_t i) {
        bool ok = std::isfinite(p.pressure[i]);
        for (int d = 0; d < D; ++d)
          ok = ok && std::isfinite(p.pos[i][d]) && std::isfinite(p.vel[i][d]);
        return ok ? p.n : i;
      });
}

/// keep[i] = 0 for fluid particles outside [lo, hi]; returns how many.
template <int D>
std::size_t mark_escaped(exec::Backend b, ParticleView<D> p, Vec<D> lo, Vec<D> hi,
                         exec::View<std::uint8_t> keep) {
  return exec::reduce_sum<std::size_t>(
      b, "domain_check", p.n, MPS_LAMBDA(std::size_t i) {
        bool inside = true;
        // Written so that a NaN coordinate counts as inside: non-finite
        // particles are a divergence (check_state), never a silent removal.
        for (int d = 0; d < D; ++d)
          inside = inside && !(p.pos[i][d] < lo[d] || p.pos[i][d] > hi[d]);
        keep[i] = inside ? 1 : 0;
        return std::size_t(inside ? 0 : 1);
      });
}

/// max |u|^2 and sum |u|^2 over fluid particles, in one pass.
struct SpeedSums {
  Real max2 = 0, sum2 = 0;
};
struct SpeedSumsOp {
  MPS_HD SpeedSums operator()(const SpeedSums& a, const SpeedSums& b) const {
    return SpeedSums{a.max2 < b.max2 ? b.max2 : a.max2, a.sum2 + b.sum2};
  }
};

template <int D>
SpeedSums speed_sums(exec::Backend b, ParticleView<D> p) {
  return exec::reduce<SpeedSums>(
      b, "speed_sums", p.n,
      MPS_LAMBDA(std::size_t i) {
        const Real u2 = p.is_fluid(i) ? norm2(p.vel[i]) : Real(0);
        return SpeedSums{u2, u2};
      },
      SpeedSumsOp{}, SpeedSums{});
}

/// Mean |n* - n0| / n0 over fluid particles off the free surface.
struct MeanAcc {
  Real sum = 0, count = 0;
  MPS_HD MeanAcc operator+(const MeanAcc& o) const { return MeanAcc{sum + o.sum, count + o.count}; }
};

template <int D>
MeanAcc pnd_error_sums(exec::Backend b, ParticleView<D> p, Real n0) {
  using Acc = MeanAcc;
  return exec::reduce_sum<Acc>(
      b, "pnd_error", p.n, MPS_LAMBDA(std::size_t i) {
        if (!p.is_fluid(i) || p.surface[i] != 0) return Acc{};
        return Acc{std::fabs(p.pnd[i] - n0) / n0, Real(1)};
      });
}

/// Over the fluid particles off the free surface (the PPE's fluid unknowns):
/// how many had a negative solution, the sum of their pressure after the
/// clamp, and how many there are.
struct ClampSums {
  Real clamped = 0, pressure = 0, count = 0;
  MPS_HD ClampSums operator+(const ClampSums& o) const {
    return ClampSums{clamped + o.clamped, pressure + o.pressure, count + o.count};
  }
};

/// p = max(p, floor), and 0 on dummies (which are not unknowns). With
/// free-surface values (dirichlet non-empty) the surface particles take
/// theirs exactly and the floor is min(0, the lowest of them): no pressure
/// below the lowest boundary value, which the PPE's Laplacian would not
/// make either. scheme.pressure_floor (tension_floor <= 0) lowers the bound
/// further, to keep tension down to it; a solution below floor is counted as
/// clamped whatever tension_floor lets through, so that the share compares
/// across tension floors.
template <int D>
ClampSums clamp_pressure(exec::Backend b, ParticleView<D> p, exec::View<const Real> dirichlet,
                         Real floor, Real tension_floor) {
  const Real bound = floor < tension_floor ? floor : tension_floor;
  return exec::reduce_sum<ClampSums>(
      b, "pressure_clamp", p.n, MPS_LAMBDA(std::size_t i) {
        if (dirichlet.size() != 0 && !p.is_dummy(i) && p.surface[i] != 0) {
          p.pressure[i] = dirichlet[i];
          return ClampSums{};
        }
        const bool negative = p.pressure[i] < floor;
        if (p.pressure[i] < bound) p.pressure[i] = bound;
        if (p.is_dummy(i)) p.pressure[i] = 0;
        if (!p.is_fluid(i) || p.surface[i] != 0) return ClampSums{};
        return ClampSums{negative ? Real(1) : Real(0), p.pressure[i], Real(1)};
      });
}

/// min(0, the lowest free-surface value).
template <int D>
Real lowest_surface_value(exec::Backend b, ParticleView<D> p, exec::View<const Real> dirichlet) {
  return exec::reduce_min<Real>(
      b, "surface_value_min", p.n, MPS_LAMBDA(std::size_t i) {
        return !p.is_dummy(i) && p.surface[i] != 0 && dirichlet[i] < Real(0) ? dirichlet[i]
                                                                             : Real(0);
      });
}

/// n^{k-1} <- n^k, n^k <- PND at the corrected positions.
template <int D>
void shift_pnd_history(exec::Backend b, ParticleView<D> p, exec::View<const Real> pnd_new) {
  exec::parallel_for(
      b, "pnd_history", p.n, MPS_LAMBDA(std::size_t i) {
        p.pnd_km1[i] = p.pnd_k[i];
        p.pnd_k[i] = pnd_new[i];
      });
}

template <int D>
void start_pnd_history(exec::Backend b, ParticleView<D> p) {
  exec::parallel_for(
      b, "pnd_history_init", p.n, MPS_LAMBDA(std::size_t i) {
        p.pnd_k[i] = p.pnd[i];
        p.pnd_km1[i] = p.pnd[i];
      });
}

/// g[i] = first + i for the owned particles (nvcc: no extended lambda in a
/// private member function).
inline void number_rows(exec::Backend b, std::size_t n, std::int64_t first,
                        exec::View<std::int64_t> g) {
  exec::parallel_for(
      b, "ppe_global_index", n,
      MPS_LAMBDA(std::size_t i) { g[i] = first + static_cast<std::int64_t>(i); });
}

template <int D>
Vec<D> to_vec(const std::array<Real, 3>& a) {
  Vec<D> v;
  for (int d = 0; d < D; ++d) v[d] = a[static_cast<std::size_t>(d)];
  return v;
}

}  // namespace detail

template <int D>
Solver<D>::Solver(const SolverParams& params, ParticleSet<D>& particles, double start_time,
                  long start_step)
    : params_(params),
      constants_(make_scheme_constants(params)),
      particles_(particles),
      backend_(particles.backend()),
      neighbors_(particles.backend()),
      pressure_(particles.backend(), params),
      vec_scratch_(particles.backend()),
      real_scratch_(particles.backend()),
      flag_scratch_(particles.backend()),
      curvature_(particles.backend()),
      surface_pressure_(particles.backend()),
      search_pos_(particles.backend()),
      global_index_(particles.backend()),
      time_(start_time),
      step_(start_step) {
  particles_.track_pnd_rate(params.source_term == SourceTerm::khayyer_gotoh2011);
}

template <int D>
void Solver<D>::initialize(bool fresh_history) {
  if (exchange_) {
    sort_into_cell_order(particles_, constants_.re_max);
    exchange_->add_ghosts(particles_, constants_.re_max);
    neighbors_.update(particles_, constants_.re_max, false);
  } else {
    neighbors_.update(particles_, constants_.re_max, true);
  }
  exec::deep_copy(search_pos_, particles_.pos);
  ParticleView<D> p = owned_view();
  ops::compute_pnd(backend_, p, neighbors_.list(), constants_.re_pnd, p.pnd);
  refresh(particles_.pnd);
  if (fresh_history) detail::start_pnd_history(backend_, p);
  ops::detect_free_surface(backend_, p, neighbors_.list(), params_, constants_);
  refresh(particles_.surface);
  max_speed_ = std::sqrt(global_max(detail::speed_sums(backend_, p).max2));
}

template <int D>
void Solver<D>::restore(const SolverState& s, const exec::Buffer<Vec<D>>& search_positions) {
  time_ = s.time;
  step_ = s.step;
  if (search_positions.size() != particles_.size() || particles_.size() == 0) {
    initialize(false);
  } else {
    // The list of the checkpointed step was built at r*, in this particle
    // order; rebuild it there without permuting, then put r^{k+1} back.
    exec::Buffer<Vec<D>> current(backend_);
    exec::deep_copy(current, particles_.pos);
    exec::deep_copy(particles_.pos, search_positions);
    neighbors_.update(particles_, constants_.re_max, false);
    exec::deep_copy(search_pos_, particles_.pos);
    exec::deep_copy(particles_.pos, current);
  }
  max_speed_ = s.max_speed;
  consecutive_ppe_failures_ = s.consecutive_ppe_failures;
}

template <int D>
Real Solver<D>::next_dt() const {
  const Real l0 = constants_.l0;
  Real dt = params_.dt_max;
  if (max_speed_ > Real(0)) dt = std::fmin(dt, params_.courant * l0 / max_speed_);
  if (params_.kinematic_viscosity > Real(0))
    dt = std::fmin(dt, params_.viscous_number * l0 * l0 / params_.kinematic_viscosity);
  if (params_.surface_tension_model != SurfaceTensionModel::none && params_.surface_tension > 0) {
    const Real pi = Real(3.14159265358979323846);
    dt = std::fmin(dt,
                   params_.capillary_number * std::sqrt(params_.density * l0 * l0 * l0 /
                                                        (Real(2) * pi * params_.surface_tension)));
  }
  return dt;
}

// Fluid that touches no wall is held by nothing but its own pressure, whose
// surface values are sigma kappa: the continuum's net force, the closed
// surface integral of sigma kappa n, is zero. The MPS gradient of a particle
// surface's values is not (a jittered drop at rest drifted at a constant
// acceleration: docs/validation.md, "Drops (fuerstenau2020)"), so its mean
// over the fluid is removed: momentum conservation, exact for every free
// body together. With a wall in reach of any fluid particle, or mirror
// images (a symmetry plane carries a force), nothing is changed. Not per
// body: two free drops keep each other's error.
template <int D>
void Solver<D>::remove_net_pressure_force_of_free_fluid(ParticleView<D> p, NeighborList nl) {
  if (exchange_ && exchange_->ghost_sources().size() > 0) return;
  const ops::FluidForceSums<D> s =
      ops::fluid_force_sums(backend_, p, nl, constants_, vec_scratch_.cview());
  double sums[D + 2];
  for (int d = 0; d < D; ++d) sums[d] = double(s.gradient[d]);
  sums[D] = double(s.fluid);
  sums[D + 1] = double(s.anchored);
  if (exchange_) exchange_->sum(sums, D + 2);
  if (sums[D + 1] > 0 || !(sums[D] > 0)) return;
  Vec<D> mean;
  for (int d = 0; d < D; ++d) mean[d] = Real(sums[d] / sums[D]);
  ops::remove_net_gradient(backend_, p, vec_scratch_.view(), mean);
}

template <int D>
StepReport Solver<D>::step() {
  const exec::Backend b = backend_;
  const Real dt = next_dt();
  if (!(dt >= params_.dt_min)) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "time step collapsed to dt = %.3g s (dt_min = %.3g s)",
                  static_cast<double>(dt), static_cast<double>(params_.dt_min));
    throw DivergenceError(msg, step_, time_);
  }
  StepReport rep;
  vec_scratch_.resize(particles_.size());

  // khayyer_gotoh2011: Dn^k/Dt of its error-compensating terms, at r^k and
  // u^k, before the explicit step moves them (on the list that gives n^k).
  if (particles_.tracks_pnd_rate())
    ops::compute_pnd_rate(b, owned_view(), neighbors_.list(), constants_.re_pnd,
                          particles_.pnd_rate_k.view());
  // Explicit part on the list of the previous search (the positions have
  // moved only by the pressure correction since, O(dt^2)).
  ops::explicit_acceleration(b, owned_view(), neighbors_.list(), params_, constants_,
                             vec_scratch_.view());
  ops::predict(b, owned_view(), vec_scratch_.cview(), dt);
  if (exchange_) particles_.resize(exchange_->owned());  // the ghosts are rebuilt at r*

  rep.removed_particles = remove_escaped();

  search();
  exec::deep_copy(search_pos_, particles_.pos);  // for checkpoints (restore())
  const NeighborList nl = neighbors_.list();
  const std::size_t n = particles_.size();
  vec_scratch_.resize(n);
  real_scratch_.resize(n);
  flag_scratch_.resize(n);
  ParticleView<D> p = owned_view();

  rep.collisions = static_cast<std::size_t>(
      global_sum(double(ops::collide(b, p, nl, params_, constants_, dt, vec_scratch_.view()))));
  rep.wall_penetrations = static_cast<std::size_t>(
      global_sum(double(ops::keep_out_of_walls(b, p, nl, params_, constants_))));
  refresh(particles_.pos);
  refresh(particles_.vel);
  // n* and the free surface in one pass: the surface test of i reads only
  // its own n* and sums over its own pairs.
  rep.surface_particles = static_cast<std::size_t>(
      global_sum(double(ops::pnd_and_free_surface(b, p, nl, params_, constants_))));
  refresh(particles_.pnd);
  refresh(particles_.surface);

  exec::View<const Real> dirichlet{};
  if (params_.surface_tension_model == SurfaceTensionModel::fuerstenau2020)
    dirichlet = young_laplace_values(p, nl);
  pressure_.assemble(p, nl, constants_, dt, dirichlet);
  // Mirror images (symmetry planes) are not unknowns: their columns fold onto
  // their sources. Ghosts of other ranks are numbered by the outside solver.
  if (exchange_ && !pressure_.uses_external() && exchange_->ghost_sources().size() > 0)
    pressure_.fold_images(exchange_->ghost_sources());
  const ppe::SolveResult solve = solve_pressure(p);
  rep.ppe_iterations = solve.iterations;
  rep.ppe_residual = solve.relative_residual;
  rep.ppe_converged = solve.converged;
  consecutive_ppe_failures_ = solve.converged ? 0 : consecutive_ppe_failures_ + 1;
  {
    const Real floor =
        dirichlet.size() != 0
            ? std::fmin(Real(0),
                        Real(-global_max(-double(detail::lowest_surface_value(b, p, dirichlet)))))
            : Real(0);
    const detail::ClampSums c =
        detail::clamp_pressure(b, p, dirichlet, floor, params_.pressure_floor);
    double sums[3] = {double(c.clamped), double(c.pressure), double(c.count)};
    if (exchange_) exchange_->sum(sums, 3);
    rep.clamped_share = sums[2] > 0 ? Real(sums[0] / sums[2]) : Real(0);
    rep.mean_pressure = sums[2] > 0 ? Real(sums[1] / sums[2]) : Real(0);
  }
  refresh(particles_.pressure);

  // khayyer_gotoh2008 reads the neighbours' minimum-pressure shift: a pass
  // of its own, and the ghosts' values refreshed like a field.
  exec::View<const Real> p_hat{};
  if (params_.gradient == Gradient::khayyer_gotoh2008) {
    ops::minimum_pressure(b, p, nl, params_, constants_, real_scratch_.view());
    refresh(real_scratch_);
    p_hat = real_scratch_.cview();
  }
  // khayyer_gotoh2008_global_min: one shift for every pair, on every rank.
  Real p_min = 0;
  if (params_.gradient == Gradient::khayyer_gotoh2008_global_min)
    p_min = Real(-global_max(-double(ops::lowest_pressure(b, p, params_))));
  rep.gradient_fallbacks = static_cast<std::size_t>(global_sum(double(ops::pressure_gradient(
      b, p, nl, params_, constants_, vec_scratch_.view(), flag_scratch_.view(), p_hat, p_min))));
  if (params_.surface_tension_model == SurfaceTensionModel::fuerstenau2020)
    remove_net_pressure_force_of_free_fluid(p, nl);
  ops::correct(b, p, vec_scratch_.cview(), params_.density, dt);
  refresh(particles_.pos);
  refresh(particles_.vel);
  {
    const detail::MeanAcc e = detail::pnd_error_sums(b, p, constants_.n0_pnd);
    double sums[2] = {double(e.sum), double(e.count)};
    if (exchange_) exchange_->sum(sums, 2);
    rep.mean_pnd_error = sums[1] > 0 ? Real(sums[0] / sums[1]) : Real(0);
  }
  // Shifting moves r^{k+1}, so the PND history below is that of the shifted particles.
  if (params_.particle_shifting == ParticleShifting::skillen2013) {
    ops::shift_particles(b, p, nl, params_, constants_, dt, vec_scratch_.view());
    refresh(particles_.pos);
  }

  // n^{k+1} for the next step's kondo_koshizuka2011 source term.
  ops::compute_pnd(b, p, nl, constants_.re_pnd, real_scratch_.view());
  detail::shift_pnd_history(b, p, real_scratch_.cview());

  time_ += dt;
  ++step_;
  check_state();
  if (consecutive_ppe_failures_ > params_.ppe_max_failures)
    throw DivergenceError("the pressure solve failed to converge in " +
                              std::to_string(consecutive_ppe_failures_) +
                              " consecutive steps (last relative residual " +
                              std::to_string(solve.relative_residual) + ")",
                          step_, time_);

  const detail::SpeedSums speeds = detail::speed_sums(b, p);
  double sums[2] = {double(speeds.sum2), double(p.n)};
  if (exchange_) exchange_->sum(sums, 2);
  max_speed_ = std::sqrt(global_max(speeds.max2));
  check_speed_limit(speeds.max2);
  rep.step = step_;
  rep.time = time_;
  rep.dt = dt;
  rep.particles = static_cast<std::size_t>(sums[1]);
  rep.max_speed = max_speed_;
  rep.kinetic_energy = Real(0.5) * constants_.particle_mass * Real(sums[0]);
  return rep;
}

template <int D>
exec::View<const Real> Solver<D>::free_surface_curvature(ParticleView<D> p, NeighborList nl) {
  const exec::Backend b = backend_;
  const std::size_t n = particles_.size();
  curvature_.resize(n);
  vec_scratch_.resize(n);
  real_scratch_.resize(n);
  // The sampled colour waits in curvature_, written only after the normals.
  ops::surface_colour(b, p, nl, constants_, curvature_.view(), vec_scratch_.view(),
                      real_scratch_.view());
  refresh(particles_.surface);
  refresh(curvature_);
  ops::surface_normals(b, p, nl, constants_, curvature_.cview(), vec_scratch_.view());
  refresh(vec_scratch_);
  refresh(real_scratch_);
  ops::surface_curvature(b, p, nl, constants_, vec_scratch_.cview(), real_scratch_.cview(),
                         curvature_.view());
  refresh(curvature_);
  // Ping-pong between curvature_ and real_scratch_ (the depth is used up);
  // the result is in whichever holds the last pass.
  exec::Buffer<Real>* from = &curvature_;
  exec::Buffer<Real>* to = &real_scratch_;
  for (int pass = 0; pass < params_.curvature_smoothing_passes; ++pass) {
    ops::smooth_on_surface(b, p, nl, constants_, from->cview(), to->view());
    refresh(*to);
    std::swap(from, to);
  }
  return from->cview();
}

template <int D>
exec::View<const Real> Solver<D>::free_surface_curvature() {
  return free_surface_curvature(owned_view(), neighbors_.list());
}

template <int D>
exec::View<const Real> Solver<D>::young_laplace_values(ParticleView<D> p, NeighborList nl) {
  const exec::View<const Real> kappa = free_surface_curvature(p, nl);
  surface_pressure_.resize(particles_.size());
  ops::young_laplace_pressure(backend_, p, nl, constants_, params_.surface_tension, kappa,
                              surface_pressure_.view());
  refresh(surface_pressure_);
  return surface_pressure_.cview();
}

template <int D>
void Solver<D>::search() {
  if (!exchange_) {
    neighbors_.update(particles_, constants_.re_max, true);
    return;
  }
  // Owned particles into cell order before the ghosts are appended behind
  // them: the kernels run on [0, owned()) and the ghosts must stay there.
  exchange_->migrate(particles_);
  sort_into_cell_order(particles_, constants_.re_max);
  exchange_->add_ghosts(particles_, constants_.re_max);
  neighbors_.update(particles_, constants_.re_max, false);
}

template <int D>
ParticleView<D> Solver<D>::owned_view() {
  ParticleView<D> v = particles_.view();
  v.n = owned();
  return v;
}

template <int D>
double Solver<D>::global_sum(double v) {
  if (exchange_) exchange_->sum(&v, 1);
  return v;
}

template <int D>
double Solver<D>::global_max(double v) {
  if (exchange_) exchange_->max(&v, 1);
  return v;
}

template <int D>
ppe::SolveResult Solver<D>::solve_pressure(ParticleView<D> p) {
  ppe::GlobalRows rows;
  if (pressure_.uses_external()) {
    // The outside solver numbers unknowns globally: rank by rank, owned
    // particles in order; a ghost column takes its owner's number.
    global_index_.resize(particles_.size());
    rows.first = exchange_ ? exchange_->first_global_index() : 0;
    detail::number_rows(backend_, p.n, rows.first, global_index_.view());
    refresh(global_index_);
    rows.index = global_index_.cview();
  }
  return pressure_.solve(p, neighbors_.grid(), constants_, rows);
}

template <int D>
void Solver<D>::check_state() {
  const ParticleView<D> p = owned_view();
  const std::size_t bad = detail::first_non_finite(backend_, p);
  // Every rank must throw, or the others wait for it forever.
  const double id = global_max(bad < p.n ? double(exec::read_element(particles_.id, bad)) : -1.0);
  if (id >= 0)
    throw DivergenceError("particle " + std::to_string(std::int64_t(id)) +
                              " has a non-finite position, velocity or pressure",
                          step_, time_, std::int64_t(id));
}

template <int D>
void Solver<D>::check_speed_limit(Real local_max2) {
  const Real limit = params_.speed_limit;
  if (!(limit > Real(0)) || max_speed_ <= limit) return;
  // max_speed_ is global, so every rank gets here. The rank whose own
  // maximum is the global one (the same reduction's values: an exact test)
  // names its fastest fluid particle, found on the host only on failure;
  // the others offer -1.
  double local_id = -1;
  if (local_max2 >= Real(global_max(local_max2))) {
    const ParticleView<D> p = owned_view();
    const auto vel = exec::to_host_vector(particles_.vel);
    const auto kind = exec::to_host_vector(particles_.kind);
    std::size_t fastest = 0;
    Real fastest2 = -1;
    for (std::size_t i = 0; i < p.n; ++i)
      if (kind[i] == kind_code(Kind::fluid) && norm2(vel[i]) > fastest2) {
        fastest = i;
        fastest2 = norm2(vel[i]);
      }
    if (fastest2 >= 0) local_id = double(exec::read_element(particles_.id, fastest));
  }
  const std::int64_t id = std::int64_t(global_max(local_id));
  char msg[200];
  std::snprintf(
      msg, sizeof msg, "particle %lld moves at %.4g m/s, above simulation.speed_limit = %.4g m/s",
      static_cast<long long>(id), static_cast<double>(max_speed_), static_cast<double>(limit));
  throw DivergenceError(msg, step_, time_, id);
}

template <int D>
std::size_t Solver<D>::remove_escaped() {
  const std::size_t n = particles_.size();  // owned only: no ghosts here
  flag_scratch_.resize(n);
  const std::size_t local =
      detail::mark_escaped(backend_, particles_.view(), detail::to_vec<D>(params_.domain_min),
                           detail::to_vec<D>(params_.domain_max), flag_scratch_.view());
  const std::size_t escaped = static_cast<std::size_t>(global_sum(double(local)));
  if (escaped == 0) return 0;
  if (params_.out_of_domain == OutOfDomain::error) {
    double first = -1;
    if (local > 0) {
      const std::vector<std::uint8_t> keep = exec::to_host_vector(flag_scratch_);
      for (std::size_t i = 0; i < n; ++i)
        if (keep[i] == 0) {
          first = double(exec::read_element(particles_.id, i));
          break;
        }
    }
    // The largest first id over the ranks, so that every rank names the same.
    const std::int64_t id = std::int64_t(global_max(first));
    throw DivergenceError(
        std::to_string(escaped) + " particle(s) left the domain, first id " + std::to_string(id),
        step_, time_, id);
  }
  if (local > 0) particles_.compact(flag_scratch_.cview());
  return escaped;
}

template class Solver<2>;
template class Solver<3>;

}  // namespace mps
