#pragma once
// The semi-implicit MPS time step (Koshizuka & Oka 1996, with the paper's
// choices of source term and gradient):
//   explicit forces -> u*, r* -> neighbour search -> collision -> n* and
//   free surface -> PPE assemble + solve -> p >= 0 -> gradient -> u, r.
#include <cstddef>

#include "mps/core/params.hpp"
#include "mps/core/particle_set.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/operators/scheme_constants.hpp"
#include "mps/ppe/external_solver.hpp"
#include "mps/ppe/pressure_solver.hpp"
#include "mps/time/domain_exchange.hpp"
#include "mps/time/step_report.hpp"

namespace mps {

/// The scalars of a Solver that the next step depends on besides the
/// particles (what a checkpoint must keep for a bit-identical restart).
struct SolverState {
  double time = 0;
  long step = 0;
  Real max_speed = 0;                ///< fluid max speed after the last step (next_dt)
  int consecutive_ppe_failures = 0;  ///< unconverged solves in a row
};

template <int D>
class Solver {
 public:
  /// particles must already live in the backend b.
  Solver(const SolverParams& params, ParticleSet<D>& particles, double start_time, long start_step);

  /// Neighbour search and PND at t0. With fresh_history the PND history of
  /// kondo_koshizuka2011 starts at the current PND (a restart keeps its own).
  void initialize(bool fresh_history = true);

  /// Runs on one subdomain of a decomposition (ex: particles then holds
  /// this rank's owned particles; ghosts are added) and/or solves the PPE
  /// with an outside solver instead of PcgSolver. Both must outlive the
  /// solver; null means serial, or our own PCG. Call before initialize().
  void set_distribution(DomainExchange<D>* ex, ppe::ExternalSolver* external) {
    exchange_ = ex;
    pressure_.set_external(external);
  }

  /// Particles this rank owns (all of them when serial); the ghosts follow.
  std::size_t owned() const { return exchange_ ? exchange_->owned() : particles_.size(); }

  StepReport step();

  /// The curvature of the free surface at the current positions and
  /// surface flags, as fuerstenau2020 computes it in a step (kernels/
  /// curvature.hpp): per particle, in the particles' current order; valid
  /// until the next step. Also takes particles without a colour normal off
  /// the surface. After initialize() it is that of the initial state.
  exec::View<const Real> free_surface_curvature();

  /// The dt the next step will take (Courant, viscous and capillary limits).
  Real next_dt() const;

  double time() const { return time_; }
  long step_count() const { return step_; }
  const SchemeConstants& constants() const { return constants_; }
  const SolverParams& params() const { return params_; }
  ParticleSet<D>& particles() { return particles_; }

  /// Checkpointing: the scalars the next step depends on.
  SolverState state() const {
    return SolverState{time_, step_, max_speed_, consecutive_ppe_failures_};
  }
  /// Positions at which the current neighbour list was built (the predicted
  /// positions r* of the last step; the initial positions after initialize()).
  /// Together with the particles and state() they determine the next step.
  const exec::Buffer<Vec<D>>& search_positions() const { return search_pos_; }

  /// Restart instead of initialize(): the particles already hold a
  /// checkpoint (pnd, surface, PND history and pressure included). Rebuilds
  /// the neighbour list at search_positions (same size and order as the
  /// particles, any backend) without reordering, so that the next step is
  /// bit-identical to the one the checkpointed run would have taken. With an
  /// empty search_positions it falls back to initialize(false).
  void restore(const SolverState& s, const exec::Buffer<Vec<D>>& search_positions);

 private:
  void check_state();
  /// Throws DivergenceError above params.speed_limit; local_max2 is this
  /// rank's largest fluid |u|^2, as summed into max_speed_.
  void check_speed_limit(Real local_max2);
  ppe::SolveResult solve_pressure(ParticleView<D> p);
  std::size_t remove_escaped();
  void search();
  exec::View<const Real> free_surface_curvature(ParticleView<D> p, NeighborList nl);
  /// fuerstenau2020: sigma kappa at the free surface into surface_pressure_.
  exec::View<const Real> young_laplace_values(ParticleView<D> p, NeighborList nl);
  ParticleView<D> owned_view();
  template <class T>
  void refresh(exec::Buffer<T>& f) {
    if (exchange_) exchange_->refresh(f);
  }
  void remove_net_pressure_force_of_free_fluid(ParticleView<D> p, NeighborList nl);
  double global_sum(double v);
  double global_max(double v);

  SolverParams params_;
  SchemeConstants constants_;
  ParticleSet<D>& particles_;
  exec::Backend backend_;
  NeighborSearch<D> neighbors_;
  ppe::PressureSolver<D> pressure_;
  exec::Buffer<Vec<D>> vec_scratch_;
  exec::Buffer<Real> real_scratch_;
  exec::Buffer<std::uint8_t> flag_scratch_;
  exec::Buffer<Real>
      curvature_;  ///< fuerstenau2020: the sampled colour, then kappa, then a smoothing buffer
  exec::Buffer<Real> surface_pressure_;  ///< fuerstenau2020: the PPE's free-surface values
  exec::Buffer<Vec<D>> search_pos_;
  exec::Buffer<std::int64_t> global_index_;  ///< PPE row of each particle, for PETSc
  DomainExchange<D>* exchange_ = nullptr;
  double time_ = 0;
  long step_ = 0;
  int consecutive_ppe_failures_ = 0;
  Real max_speed_ = 0;
};

}  // namespace mps
