#include "mps/app/run_command.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "mps/app/progress.hpp"
#include "mps/app/run_summary.hpp"
#include "mps/exec/space.hpp"
#include "mps/exec/timers.hpp"
#include "mps/io/case_error.hpp"
#include "mps/io/case_reader.hpp"
#include "mps/io/pvd_collection.hpp"
#include "mps/io/stats_csv.hpp"
#include "mps/io/vtu_writer.hpp"
#include "mps/setup/geometry_error.hpp"
#include "mps/setup/particle_builder.hpp"
#include "mps/time/divergence_error.hpp"
#include "mps/time/solver.hpp"

namespace mps::app {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kExtraColumns{"ppe_converged",      "surface_particles",
                                             "gradient_fallbacks", "collisions",
                                             "removed_particles",  "mean_pnd_error"};

std::shared_ptr<spdlog::logger> make_logger(const std::string& dir) {
  auto console = std::make_shared<spdlog::sinks::stdout_color_sink_mt>();
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(dir + "/log.txt", true);
  console->set_pattern("%v");
  file->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  auto logger = std::make_shared<spdlog::logger>("mps", spdlog::sinks_init_list{console, file});
  logger->flush_on(spdlog::level::info);
  return logger;
}

/// Writes the frames, the collection and the statistics of one run.
template <int D>
class OutputWriter {
 public:
  OutputWriter(const Case& c, exec::Backend b)
      : case_(c), host_(exec::Backend::host), pvd_(c.output.directory) {
    (void)b;
  }

  void frame(ParticleSet<D>& particles, double time) {
    host_.copy_from(particles);
    const std::string name = vtu_frame_name(frames_);
    write_vtu<D>(case_.output.directory + "/" + name, host_, case_.output.fields,
                 case_.output.encoding, time);
    pvd_.add(time, name);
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
  std::error_code ec;
  fs::create_directories(c.output.directory, ec);
  if (ec)
    throw CaseError("output.directory = \"" + c.output.directory +
                    "\": cannot create it: " + ec.message());
  auto log = make_logger(c.output.directory);
  log->info("mps {} | case {} | backend {} | {} host thread(s)", MPS_VERSION, o.case_file,
            exec::to_string(backend), exec::host_threads());
  write_resolved_case(c, c.output.directory + "/case_resolved.toml");
  return log;
}

template <int D>
int run_dimension(const Case& c, const RunOptions& o, exec::Backend backend) {
  ParticleSet<D> initial(exec::Backend::host);
  try {
    initial = build_particles<D>(c.geometry, c.solver);
  } catch (const GeometryError& e) {
    spdlog::error("{}: geometry: {}", o.case_file, e.what());
    return kExitBadInput;
  }
  std::shared_ptr<spdlog::logger> logger;
  try {
    logger = open_output(c, o, backend);
  } catch (const CaseError& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  spdlog::logger& log = *logger;
  exec::Timers::global().reset();
  const auto kinds = count_by_kind(initial);
  log.info("particles: {} fluid, {} wall, {} dummy", kinds[0], kinds[1], kinds[2]);

  ParticleSet<D> particles(backend);
  particles.copy_from(initial);
  ParticleSet<D> last_good(backend);

  Solver<D> solver(c.solver, particles, c.start_time, 0);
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

  solver.initialize(true);
  OutputWriter<D> out(c, backend);
  out.frame(particles, solver.time());
  StatsWriter stats(c.output.directory + "/stats.csv", kExtraColumns);

  RunTotals totals;
  totals.start_time = solver.time();
  Progress progress(c.start_time, c.end_time, c.output.progress_interval_s);
  double next_output = c.start_time + c.output_interval;
  const double eps = 1e-9 * c.output_interval;
  int exit_code = kExitOk;
  try {
    while (solver.time() < c.end_time - eps && (c.max_steps < 0 || totals.steps < c.max_steps)) {
      last_good.copy_from(particles);
      const double good_time = solver.time();
      try {
        const StepReport r = solver.step();
        totals.add(r);
        const double extras[] = {r.ppe_converged ? 1.0 : 0.0,  double(r.surface_particles),
                                 double(r.gradient_fallbacks), double(r.collisions),
                                 double(r.removed_particles),  double(r.mean_pnd_error)};
        stats.write(to_stats(r), extras);
        if (!r.ppe_converged)
          log.warn("step {}: the pressure solve did not converge ({} iterations, residual {:.3e})",
                   r.step, r.ppe_iterations, r.ppe_residual);
        if (r.removed_particles > 0)
          log.warn("step {}: {} particle(s) left the domain and were removed", r.step,
                   r.removed_particles);
        if (solver.time() >= next_output - eps) {
          out.frame(particles, solver.time());
          while (next_output <= solver.time() + eps) next_output += c.output_interval;
        }
        if (progress.due()) log.info("{}", progress.line(r.time, r.step, r.dt, r.particles));
      } catch (const DivergenceError& e) {
        log.error("the run diverged at step {} (t = {:.6f} s): {}", e.step(), e.time(), e.what());
        particles.copy_from(last_good);
        out.frame(particles, good_time);
        log.error("the last good state (t = {:.6f} s) is frame {} in {}", good_time,
                  out.frames() - 1, c.output.directory);
        exit_code = kExitDiverged;
        break;
      }
    }
  } catch (...) {
    stats.flush();
    throw;
  }
  stats.flush();
  if (exit_code == kExitOk && out.last_frame_time() < solver.time())
    out.frame(particles, solver.time());
  totals.end_time = solver.time();
  totals.wall_s = progress.elapsed_s();
  write_run_summary(c, kinds, totals, backend, c.output.directory + "/summary.json");
  log.info("done: {} steps, t = {:.6f} s, wall {} ({:.3g} particle-steps/s)", totals.steps,
           solver.time(), format_duration(totals.wall_s),
           totals.wall_s > 0 ? double(totals.particle_steps) / totals.wall_s : 0.0);
  log.info("output: {}/particles.pvd (open it in ParaView), stats.csv, summary.json",
           fs::absolute(c.output.directory).string());
  return exit_code;
}

}  // namespace

int run_case(const RunOptions& o) {
  Case c;
  try {
    c = read_case(o.case_file, o.overrides);
  } catch (const CaseError& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  if (!o.out_dir.empty()) c.output.directory = o.out_dir;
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
    return c.solver.dimension == 2 ? run_dimension<2>(c, o, backend)
                                   : run_dimension<3>(c, o, backend);
  } catch (const std::bad_alloc&) {
    spdlog::error("{}: out of memory", o.case_file);
    return kExitInternal;
  } catch (const std::exception& e) {
    spdlog::error("internal error: {}", e.what());
    return kExitInternal;
  }
}

}  // namespace mps::app
