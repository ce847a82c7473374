#include "mps/app/run_command.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "mps/app/distribution.hpp"
#include "mps/app/progress.hpp"
#include "mps/app/run_summary.hpp"
#include "mps/exec/space.hpp"
#include "mps/exec/timers.hpp"
#include "mps/io/case_error.hpp"
#include "mps/io/case_reader.hpp"
#include "mps/io/checkpoint.hpp"
#include "mps/io/pvd_collection.hpp"
#include "mps/io/stats_csv.hpp"
#include "mps/io/vtu_writer.hpp"
#include "mps/setup/geometry_error.hpp"
#include "mps/setup/lattice_shear_moduli.hpp"
#include "mps/setup/particle_builder.hpp"
#include "mps/setup/speed_limit.hpp"
#include "mps/time/divergence_error.hpp"
#include "mps/time/solver.hpp"

namespace mps::app {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kExtraColumns{"ppe_converged",      "surface_particles",
                                             "gradient_fallbacks", "collisions",
                                             "removed_particles",  "mean_pnd_error"};

std::shared_ptr<spdlog::logger> make_logger(const std::string& dir, bool append) {
  if (process_rank() != 0)  // rank 0 speaks for all
    return std::make_shared<spdlog::logger>("mps", std::make_shared<spdlog::sinks::null_sink_mt>());
  auto console = std::make_shared<spdlog::sinks::stdout_color_sink_mt>();
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(dir + "/log.txt", !append);
  console->set_pattern("%v");
  file->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  auto logger = std::make_shared<spdlog::logger>("mps", spdlog::sinks_init_list{console, file});
  logger->flush_on(spdlog::level::info);
  return logger;
}

/// The shear moduli of the particle lattice under the kondo2007 potential:
/// negative ones mean that a resting drop deforms by itself, positive ones
/// that small deformations are elastic (docs/validation.md, "Why the drops
/// do not rest").
void log_lattice_shear_moduli(spdlog::logger& log, int dim, const SolverParams& s) {
  const ShearModuli g = kondo2007_lattice_shear_moduli(dim, s.re_surface_tension);
  const double unit = s.surface_tension / s.particle_spacing;  // sigma / l0, Pa
  const std::string moduli =
      fmt::format("(C11 - C12)/2 = {:.3g} Pa, C44 = {:.3g} Pa on the perfect lattice",
                  g.axes * unit, g.diagonal * unit);
  if (g.axes < 0 || g.diagonal < 0)
    log.warn(
        "kondo2007: shear moduli {}: the lattice is unstable to shear at re_st = {} l0, and "
        "a drop at rest deforms by itself (docs/validation.md)",
        moduli, s.re_surface_tension);
  else
    log.info(
        "kondo2007: shear moduli {}: small deformations of a drop of radius R are resisted "
        "elastically, about G R / sigma times more than by capillarity (docs/validation.md)",
        moduli);
}

/// Writes the frames, the collection and the statistics of one run.
template <int D>
class OutputWriter {
 public:
  /// A fresh run starts an empty collection; a restart passes the loaded
  /// one and the number of frames already written.
  /// With a decomposition (ex), frames gather the ranks' owned particles
  /// into one file on rank 0 (collective: every rank calls frame()).
  OutputWriter(const Case& c, PvdCollection pvd, std::size_t frames, DomainExchange<D>* ex)
      : case_(c), host_(exec::Backend::host), pvd_(std::move(pvd)), frames_(frames), ex_(ex) {
    if (!pvd_.entries().empty()) last_frame_time_ = pvd_.entries().back().time;
  }

  /// The first `owned` particles are this rank's (the ghosts follow).
  void frame(ParticleSet<D>& particles, std::size_t owned, double time) {
    if (ex_)
      ex_->gather(particles, owned, host_);
    else
      host_.copy_from(particles);
    const std::string name = vtu_frame_name(frames_);
    if (!ex_ || ex_->rank() == 0) {
      write_vtu<D>(case_.output.directory + "/" + name, host_, case_.output.fields,
                   case_.output.encoding, time);
      pvd_.add(time, name);
    }
    ++frames_;
    last_frame_time_ = time;
  }

  std::size_t frames() const { return frames_; }
  double last_frame_time() const { return last_frame_time_; }

 private:
  const Case& case_;
  ParticleSet<D> host_;
  PvdCollection pvd_;
  std::size_t frames_ = 0;
  double last_frame_time_ = -1;
  DomainExchange<D>* ex_;
};

StepStats to_stats(const StepReport& r) {
  StepStats s;
  s.step = r.step;
  s.time = r.time;
  s.dt = r.dt;
  s.particles = r.particles;
  s.ppe_iterations = r.ppe_iterations;
  s.ppe_residual = r.ppe_residual;
  s.kinetic_energy = r.kinetic_energy;
  s.max_speed = r.max_speed;
  return s;
}

/// Creates the output directory and the logger; nothing is written before
/// the input has been checked, so a bad case never damages an earlier run.
std::shared_ptr<spdlog::logger> open_output(const Case& c, const RunOptions& o,
                                            exec::Backend backend) {
  if (process_rank() != 0) return make_logger(c.output.directory, false);
  const std::string what = o.out_dir.empty()
                               ? o.case_file + ": output.directory = \"" + c.output.directory + "\""
                               : "--out " + o.out_dir;
  std::error_code ec;
  fs::create_directories(c.output.directory, ec);
  if (ec) throw CaseError(what + ": cannot create it: " + ec.message());
  std::shared_ptr<spdlog::logger> log;
  try {
    log = make_logger(c.output.directory, !o.restart.empty());
  } catch (const spdlog::spdlog_ex& e) {
    throw CaseError(what + ": cannot write log.txt there: " + e.what());
  }
  log->info("mps {} | case {} | backend {} | {} host thread(s){}", MPS_VERSION, o.case_file,
            exec::to_string(backend), exec::host_threads(),
            process_count() > 1 ? fmt::format(" x {} MPI ranks", process_count()) : "");
  write_resolved_case(c, c.output.directory + "/case_resolved.toml");
  return log;
}

/// Where a run starts: a fresh state built from the geometry, or a checkpoint.
template <int D>
struct StartState {
  ParticleSet<D> particles{exec::Backend::host};
  exec::Buffer<Vec<D>> search_positions{exec::Backend::host};
  io::CheckpointInfo checkpoint;  ///< meaningful with a restart only
};

/// Loads and checks --restart FILE against the case; throws CaseError.
template <int D>
void load_restart(const Case& c, const RunOptions& o, StartState<D>& s) {
  try {
    s.checkpoint = io::read_checkpoint<D>(o.restart, s.particles, s.search_positions);
  } catch (const io::CheckpointError& e) {
    throw CaseError("--restart " + std::string(e.what()));
  }
  const io::CheckpointInfo& k = s.checkpoint;
  if (k.particle_spacing != static_cast<double>(c.solver.particle_spacing))
    throw CaseError(
        fmt::format("--restart {}: written with simulation.particle_spacing = {}, but {} has {}",
                    o.restart, k.particle_spacing, o.case_file, c.solver.particle_spacing));
  if (!(k.time < c.end_time))
    throw CaseError(fmt::format(
        "--restart {}: the checkpoint is at t = {} s, not before simulation.end_time = {} s",
        o.restart, k.time, c.end_time));
}

template <int D>
int run_dimension(const Case& c, const RunOptions& o, exec::Backend backend,
                  bool speed_limit_is_automatic) {
  const bool restart = !o.restart.empty();
  // Everything that can be wrong with the input is checked before the
  // output directory is touched.
  StartState<D> start;
  Distribution<D> dist;
  int input = kExitOk;
  try {
    dist = make_distribution<D>(c, o.case_file);
    if ((dist.exchange || dist.external) && backend != exec::Backend::host)
      throw CaseError(o.case_file + ": ppe.solver = \"petsc\" and MPI ranks run with " +
                      "--backend host only");
    // On several ranks rank 0 alone builds the particles (and hands them
    // out), so that no other rank ever holds the whole set.
    if (restart)
      load_restart<D>(c, o, start);
    else if (!dist.exchange || process_rank() == 0)
      start.particles = build_particles<D>(c.geometry, c.solver);
  } catch (const GeometryError& e) {
    const std::string msg = e.what();
    if (msg.find("max_particles") != std::string::npos)
      spdlog::error("{}: geometry: {} [simulation.max_particles = {}]", o.case_file, msg,
                    c.geometry.max_particles);
    else
      spdlog::error("{}: geometry: {}", o.case_file, msg);
    input = kExitBadInput;
  } catch (const CaseError& e) {
    spdlog::error("{}", e.what());
    input = kExitBadInput;
  }
  if (agree_on(input) != kExitOk) return kExitBadInput;  // every rank stops on bad input
  std::shared_ptr<spdlog::logger> logger;
  int opened = kExitOk;
  try {
    logger = open_output(c, o, backend);
  } catch (const CaseError& e) {
    spdlog::error("{}", e.what());
    opened = kExitBadInput;
  }
  if (agree_on(opened) != kExitOk) return kExitBadInput;  // rank 0 alone writes: all stop
  spdlog::logger& log = *logger;
  exec::Timers::global().reset();
  const io::CheckpointInfo& ck = start.checkpoint;
  const auto kinds = count_by_kind(start.particles);
  if (restart) log.info("restart from {}: step {}, t = {:.6f} s", o.restart, ck.step, ck.time);
  log.info("particles: {} fluid, {} wall, {} dummy", kinds[0], kinds[1], kinds[2]);

  ParticleSet<D> particles(backend);
  if (dist.exchange) {
    ParticleSet<D> mine(exec::Backend::host);
    dist.distribute(start.particles, mine);
    particles.copy_from(mine);
  } else {
    particles.copy_from(start.particles);
  }
  start.particles = ParticleSet<D>(exec::Backend::host);  // not needed again: free it
  ParticleSet<D> last_good(backend);
  std::size_t last_good_owned = 0;
  exec::Buffer<Vec<D>> last_good_search(backend);

  Solver<D> solver(c.solver, particles, restart ? ck.time : double(c.start_time),
                   restart ? long(ck.step) : 0L);
  solver.set_distribution(dist.exchange.get(), dist.external.get());
  if (dist.external)
    log.info("pressure solve: {} ({})", dist.external->description(), c.distributed.petsc_options);
  const SchemeConstants& k = solver.constants();
  log.info("scheme: source term {}, gradient {}, surface tension {}",
           c.solver.source_term == SourceTerm::standard ? "standard" : "kondo_koshizuka2011",
           c.solver.gradient == Gradient::standard ? "standard" : "iribe_nakaza2011",
           c.solver.surface_tension_model == SurfaceTensionModel::none ? "none" : "kondo2007");
  log.info("lattice: n0(pnd) = {:.6f}, n0(laplacian) = {:.6f}, lambda = {:.6f} l0^2", k.n0_pnd,
           k.n0_laplacian, k.lambda_laplacian / (k.l0 * k.l0));
  if (k.st_coefficient != 0)
    log.info("kondo2007: C = {:.6e}, C_fluid-wall = {:.6e} (sigma = {} N/m)", k.st_coefficient,
             k.st_wall_coefficient, c.solver.surface_tension);
  if (k.st_coefficient != 0) log_lattice_shear_moduli(log, D, c.solver);
  if (c.solver.speed_limit > 0)
    log.info("speed limit: {:.4g} m/s ({})", c.solver.speed_limit,
             speed_limit_is_automatic
                 ? fmt::format("automatic: {:g} x the reference speed, docs/robustness.md",
                               kSpeedLimitFactor)
                 : "simulation.speed_limit");
  else
    log.info("speed limit: none (no gravity, initial velocity or surface tension sets a scale)");

  const std::string& dir = c.output.directory;
  if (restart) {
    // On several ranks the neighbour lists are rebuilt at the current
    // positions (no search positions): the restart is not bit-identical.
    exec::Buffer<Vec<D>> search(backend);
    if (!dist.exchange) exec::deep_copy(search, start.search_positions);
    solver.restore(SolverState{ck.time, long(ck.step), Real(ck.max_speed), int(ck.ppe_failures)},
                   search);
    if (!ck.has_search_positions || dist.exchange)
      log.warn("{}: the restart is not bit-identical",
               dist.exchange ? "on several ranks" : "the checkpoint has no search positions");
  } else {
    solver.initialize(true);
  }
  OutputWriter<D> out(c, restart ? PvdCollection::load(dir, ck.time) : PvdCollection(dir),
                      restart ? std::size_t(ck.frames) : 0, dist.exchange.get());
  if (!restart) out.frame(particles, solver.owned(), solver.time());
  const bool root = process_rank() == 0;
  std::optional<StatsWriter> stats;
  if (root)
    stats.emplace(restart ? StatsWriter::reopen(dir + "/stats.csv", kExtraColumns, ck.step)
                          : StatsWriter(dir + "/stats.csv", kExtraColumns));
  ParticleSet<D> gathered(exec::Backend::host);
  const exec::Buffer<Vec<D>> no_search(exec::Backend::host);

  RunTotals totals;
  totals.start_time = solver.time();
  Progress progress(solver.time(), c.end_time, c.output.progress_interval_s);
  double next_output = restart ? ck.next_output : c.start_time + c.output_interval;
  const double eps = 1e-9 * c.output_interval;
  const double ck_interval = c.output.checkpoint_interval;
  const double ck_eps = 1e-9 * ck_interval;
  double next_checkpoint =
      restart && ck.next_checkpoint > ck.time ? ck.next_checkpoint : solver.time() + ck_interval;
  std::uint64_t checkpoints = restart ? ck.checkpoints : 0;
  long last_checkpoint_step = restart ? long(ck.step) : -1;
  // Writes the particles p (the first `owned` on each rank) in the state s
  // (and the loop's own counters). Collective with a decomposition: rank 0
  // writes the gathered particles, without search positions (a restart of
  // it is then not bit-identical, and says so).
  auto checkpoint = [&](ParticleSet<D>& p, std::size_t owned, const SolverState& s,
                        const exec::Buffer<Vec<D>>& search) {
    io::CheckpointInfo info;
    info.time = s.time;
    info.step = s.step;
    info.max_speed = s.max_speed;
    info.ppe_failures = s.consecutive_ppe_failures;
    info.next_output = next_output;
    info.frames = out.frames();
    info.next_checkpoint = next_checkpoint;
    info.checkpoints = ++checkpoints;
    info.particle_spacing = c.solver.particle_spacing;
    last_checkpoint_step = s.step;
    if (dist.exchange) {
      dist.exchange->gather(p, owned, gathered);
      if (!root) return;
    }
    const std::string path = dist.exchange ? io::write_checkpoint<D>(dir, info, gathered, no_search)
                                           : io::write_checkpoint<D>(dir, info, p, search);
    log.info("checkpoint: {} (step {}, t = {:.6f} s)", path, s.step, s.time);
  };

  int exit_code = kExitOk;
  try {
    while (solver.time() < c.end_time - eps && (c.max_steps < 0 || totals.steps < c.max_steps)) {
      last_good.copy_from(particles);
      last_good_owned = solver.owned();
      exec::deep_copy(last_good_search, solver.search_positions());
      const SolverState good = solver.state();
      try {
        const StepReport r = solver.step();
        totals.add(r);
        const double extras[] = {r.ppe_converged ? 1.0 : 0.0,  double(r.surface_particles),
                                 double(r.gradient_fallbacks), double(r.collisions),
                                 double(r.removed_particles),  double(r.mean_pnd_error)};
        if (stats) stats->write(to_stats(r), extras);
        if (!r.ppe_converged)
          log.warn("step {}: the pressure solve did not converge ({} iterations, residual {:.3e})",
                   r.step, r.ppe_iterations, r.ppe_residual);
        if (r.removed_particles > 0)
          log.warn(
              "step {} (t = {:.6f} s): {} particle(s) left the domain and were removed, {} "
              "remain",
              r.step, r.time, r.removed_particles, r.particles);
        if (solver.time() >= next_output - eps) {
          out.frame(particles, solver.owned(), solver.time());
          while (next_output <= solver.time() + eps) next_output += c.output_interval;
        }
        if (ck_interval > 0 && solver.time() >= next_checkpoint - ck_eps) {
          while (next_checkpoint <= solver.time() + ck_eps) next_checkpoint += ck_interval;
          checkpoint(particles, solver.owned(), solver.state(), solver.search_positions());
        }
        if (progress.due()) log.info("{}", progress.line(r.time, r.step, r.dt, r.particles));
      } catch (const DivergenceError& e) {
        // e.step() is the solver's count when it noticed; the step that
        // failed is the one after the last good state.
        log.error("the run diverged at step {} (t = {:.6f} s): {}", good.step + 1, e.time(),
                  e.what());
        particles.copy_from(last_good);
        if (out.last_frame_time() < good.time) out.frame(particles, last_good_owned, good.time);
        log.error("the last good state (step {}, t = {:.6f} s) is frame {} in {}", good.step,
                  good.time, out.frames() - 1, dir);
        checkpoint(particles, last_good_owned, good, last_good_search);
        exit_code = kExitDiverged;
        totals.status = "diverged";
        break;
      }
    }
  } catch (...) {
    if (stats) stats->flush();
    throw;
  }
  if (stats) stats->flush();
  if (exit_code == kExitOk && out.last_frame_time() < solver.time())
    out.frame(particles, solver.owned(), solver.time());
  if (exit_code == kExitOk && ck_interval > 0 && last_checkpoint_step != solver.step_count())
    checkpoint(particles, solver.owned(), solver.state(), solver.search_positions());
  totals.end_time = solver.time();
  totals.wall_s = progress.elapsed_s();
  std::vector<std::pair<std::string, double>> dist_figures;
  if (dist.exchange) {
    // Per rank and step: what a projection to more ranks needs (docs/distributed.md).
    const ExchangeSummary e = dist.exchange->summary();
    const double steps = totals.steps > 0 ? double(totals.steps) : 1.0;
    auto add = [&](const std::string& key, const ExchangeSummary::Spread& v, double scale,
                   bool with_min) {
      if (with_min) dist_figures.emplace_back(key + "_min", v.min / scale);
      dist_figures.emplace_back(key + "_mean", v.mean / scale);
      dist_figures.emplace_back(key + "_max", v.max / scale);
    };
    add("owned", e.owned, 1, true);
    add("ghosts", e.ghosts, 1, false);
    add("peers", e.peers, 1, false);
    add("migrate_bytes_per_step", e.migrate_bytes, steps, false);
    add("ghost_bytes_per_step", e.ghost_bytes, steps, false);
    add("refresh_bytes_per_step", e.refresh_bytes, steps, false);
    add("messages_per_step", e.messages, steps, false);
    dist_figures.emplace_back("rebalances", e.rebalances);
    log.info(
        "decomposition: {} ranks, {:.0f}-{:.0f} owned and {:.0f} ghosts (mean) per rank, {:.0f} "
        "kB sent per rank and step (mean; {:.0f} kB ghost layers, {:.0f} kB refreshes), {} "
        "rebalance(s)",
        e.ranks, e.owned.min, e.owned.max, e.ghosts.mean,
        (e.migrate_bytes.mean + e.ghost_bytes.mean + e.refresh_bytes.mean) / steps / 1e3,
        e.ghost_bytes.mean / steps / 1e3, e.refresh_bytes.mean / steps / 1e3, e.rebalances);
  }
  if (root)
    write_run_summary(c, kinds, totals, backend, dir + "/summary.json", process_count(),
                      std::move(dist_figures));
  log.info("done: {} steps, t = {:.6f} s, wall {} ({:.3g} particle-steps/s)", totals.steps,
           solver.time(), format_duration(totals.wall_s),
           totals.wall_s > 0 ? double(totals.particle_steps) / totals.wall_s : 0.0);
  log.info("output: {}/particles.pvd (open it in ParaView), stats.csv, summary.json",
           fs::absolute(dir).string());
  return exit_code;
}

}  // namespace

int run_case(const RunOptions& o) {
  Case c;
  bool speed_limit_is_automatic = false;
  try {
    c = read_case(o.case_file, o.overrides);
  } catch (const CaseError& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  if (!o.out_dir.empty()) c.output.directory = o.out_dir;
  // Resolved before case_resolved.toml is written, so that it holds the value used.
  if (c.solver.speed_limit == Real(0)) {
    c.solver.speed_limit = automatic_speed_limit(c.geometry, c.solver);
    speed_limit_is_automatic = true;
  }
  exec::Backend backend;
  if (!exec::parse_backend(o.backend, backend)) {
    spdlog::error("--backend {}: must be host or cuda", o.backend);
    return kExitBadInput;
  }
  if (backend == exec::Backend::cuda && !exec::cuda_device_available()) {
    spdlog::error("--backend cuda: {}", exec::cuda_device_description());
    return kExitBadInput;
  }
  if (o.threads < 0) {
    spdlog::error("--threads {}: must be >= 1", o.threads);
    return kExitBadInput;
  }
  if (o.threads > 0) exec::set_host_threads(o.threads);
  try {
    return c.solver.dimension == 2 ? run_dimension<2>(c, o, backend, speed_limit_is_automatic)
                                   : run_dimension<3>(c, o, backend, speed_limit_is_automatic);
  } catch (const std::bad_alloc&) {
    spdlog::error("{}: out of memory", o.case_file);
    return abort_all_if_distributed(kExitInternal);
  } catch (const std::exception& e) {
    if (process_rank() == 0)
      spdlog::error("internal error: {}", e.what());
    else  // the other ranks' console log is off
      fmt::print(stderr, "rank {}: internal error: {}\n", process_rank(), e.what());
    return abort_all_if_distributed(kExitInternal);
  }
}

}  // namespace mps::app
