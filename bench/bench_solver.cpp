// mps_bench: cost of the MPS step on the dam-break cases (issue 3 item 7).
//
// For each configuration (case file x resolution) it builds the particles,
// advances the flow a little (warm-up), then measures --steps steps:
//   - PPE iterations per step and ns per particle per CG iteration,
//   - the time of each kernel label per step (exec::Timers),
//   - particle-steps per second,
//   - the PPE's setup (assembly, multigrid hierarchy) and solve time per step,
//     with the preconditioner of the case or of --preconditioner,
// and, on the matrix assembled at the end, the achieved bandwidth of
// ppe::spmv against a STREAM-like copy measured in the same process on the
// same backend. See docs/performance.md for the byte model.
//
// Host C++ only (g++ in every configuration): everything that runs on the
// device is a library call with Backend::cuda.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "mps/exec/bandwidth.hpp"
#include "mps/exec/buffer.hpp"
#include "mps/exec/space.hpp"
#include "mps/exec/timers.hpp"
#include "mps/io/case_reader.hpp"
#include "mps/neighbor/neighbor_search.hpp"
#include "mps/ppe/multigrid.hpp"
#include "mps/ppe/pcg.hpp"
#include "mps/ppe/pressure_solver.hpp"
#include "mps/setup/particle_builder.hpp"
#include "mps/time/solver.hpp"
#include "traffic_model.hpp"

#ifndef MPS_SOURCE_DIR
#define MPS_SOURCE_DIR "."
#endif

namespace {

using namespace mps;
using Clock = std::chrono::steady_clock;

constexpr double kColumnWidth = 0.05715;  // a of the dam-break cases (m)

struct Options {
  exec::Backend backend = exec::Backend::host;
  int threads = 0;
  int steps = 20;
  double warmup_time = 0.05;  // simulated seconds before measuring
  int warmup_steps = -1;      // >= 0: a fixed number of warm-up steps instead
  int spmv_repeats = 50;
  int copy_repeats = 10;
  double copy_mib = 0;  // 0: clamp(4 x LLC, 256 MiB, 1 GiB) per array
  bool large = false;
  bool gpu_sizes = false;  ///< 3D at about 0.2 M, 1 M and 4 M particles (issue 5)
  bool mg_sizes = false;   ///< 3D at about 0.05 M, 0.2 M and 1 M particles (issue 8)
  /// Wait for the device after every labelled launch (exec::sync_launches):
  /// each label timed alone in wall-clock time, at the cost of a round trip
  /// per launch. Off: CUDA events time the launches, nothing waits.
  bool sync_launches = false;
  /// Preconditioners to run each configuration with ("case": the case file's).
  std::vector<std::string> preconditioners{"case"};
  /// Case keys set on every configuration (--set KEY=VALUE, repeatable).
  std::vector<std::string> overrides;
  std::string filter;
  std::string json_file;
  std::string cases_dir = std::string(MPS_SOURCE_DIR) + "/cases";
};

struct Config {
  std::string name;  // e.g. dam_break_3d_a16
  std::string file;  // case file name in cases_dir
  int dimension;
  int a_over_l0;
};

std::vector<Config> configurations(bool large, bool gpu_sizes, bool mg_sizes) {
  if (mg_sizes)  // walls and dummies included: 0.05 M, 0.20 M and 1.0 M particles
    return {{"dam_break_3d_a17", "dam_break_3d.toml", 3, 17},
            {"dam_break_3d_a32", "dam_break_3d.toml", 3, 32},
            {"dam_break_3d_a63", "dam_break_3d.toml", 3, 63}};
  if (gpu_sizes)  // walls and dummies included: 0.20 M, 1.0 M and 4.0 M particles
    return {{"dam_break_3d_a32", "dam_break_3d.toml", 3, 32},
            {"dam_break_3d_a63", "dam_break_3d.toml", 3, 63},
            {"dam_break_3d_a108", "dam_break_3d.toml", 3, 108}};
  std::vector<Config> c{{"dam_break_2d_a20", "dam_break_2d.toml", 2, 20},
                        {"dam_break_2d_a40", "dam_break_2d.toml", 2, 40},
                        {"dam_break_3d_a10", "dam_break_3d.toml", 3, 10},
                        {"dam_break_3d_a16", "dam_break_3d.toml", 3, 16}};
  if (large) {
    c.push_back({"dam_break_2d_a80", "dam_break_2d.toml", 2, 80});
    c.push_back({"dam_break_2d_a160", "dam_break_2d.toml", 2, 160});
    c.push_back({"dam_break_3d_a24", "dam_break_3d.toml", 3, 24});
    c.push_back({"dam_break_3d_a32", "dam_break_3d.toml", 3, 32});
  }
  return c;
}

[[noreturn]] void usage(const char* why) {
  if (why != nullptr) std::fprintf(stderr, "mps_bench: %s\n", why);
  std::fprintf(stderr,
               "usage: mps_bench [--backend host|cuda] [--threads N] [--steps M]\n"
               "                 [--case-filter TEXT] [--json FILE] [--large] [--gpu-sizes]\n"
               "                 [--mg-sizes] [--preconditioner case|none|jacobi|multigrid|both]\n"
               "                 [--set KEY=VALUE ...]\n"
               "                 [--warmup-time T | --warmup-steps K] [--spmv-repeats R]\n"
               "                 [--copy-mib MIB] [--copy-repeats R] [--cases DIR]\n"
               "                 [--sync-launches]\n");
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) usage((std::string(argv[i]) + " needs a value").c_str());
    return argv[++i];
  };
  auto number = [&](int& i) -> double {
    const std::string flag = argv[i];
    const std::string v = value(i);
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0') usage((flag + " = '" + v + "' is not a number").c_str());
    return x;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--backend") {
      const std::string v = value(i);
      if (!exec::parse_backend(v, o.backend)) usage(("unknown backend '" + v + "'").c_str());
    } else if (a == "--threads") {
      o.threads = static_cast<int>(number(i));
    } else if (a == "--steps") {
      o.steps = std::max(1, static_cast<int>(number(i)));
    } else if (a == "--warmup-time") {
      o.warmup_time = number(i);
    } else if (a == "--warmup-steps") {
      o.warmup_steps = static_cast<int>(number(i));
    } else if (a == "--spmv-repeats") {
      o.spmv_repeats = std::max(1, static_cast<int>(number(i)));
    } else if (a == "--copy-repeats") {
      o.copy_repeats = std::max(1, static_cast<int>(number(i)));
    } else if (a == "--copy-mib") {
      o.copy_mib = number(i);
    } else if (a == "--case-filter") {
      o.filter = value(i);
    } else if (a == "--json") {
      o.json_file = value(i);
    } else if (a == "--cases") {
      o.cases_dir = value(i);
    } else if (a == "--large") {
      o.large = true;
    } else if (a == "--gpu-sizes") {
      o.gpu_sizes = true;
    } else if (a == "--mg-sizes") {
      o.mg_sizes = true;
    } else if (a == "--sync-launches") {
      o.sync_launches = true;
    } else if (a == "--set") {
      o.overrides.push_back(value(i));
    } else if (a == "--preconditioner") {
      const std::string v = value(i);
      if (v == "both")
        o.preconditioners = {"jacobi", "multigrid"};
      else if (v == "case" || v == "none" || v == "jacobi" || v == "multigrid")
        o.preconditioners = {v};
      else
        usage(("unknown preconditioner '" + v + "'").c_str());
    } else if (a == "--help" || a == "-h") {
      usage(nullptr);
    } else {
      usage(("unknown argument '" + a + "'").c_str());
    }
  }
  return o;
}

/// Bytes one y = A x moves, per row, in the "compulsory" model: every matrix
/// array read once (row_ptr 8 B/row, col 4 B and val sizeof(Real) per
/// nonzero), x read once and y written once (sizeof(Real) per row each).
/// The gather model (upper bound) reads x once per nonzero instead.
struct SpmvBytes {
  double compulsory_per_row = 0;
  double gather_per_row = 0;
};

SpmvBytes spmv_bytes(double nonzeros_per_row) {
  const double r = sizeof(Real), row_ptr = sizeof(Offset), col = sizeof(Index);
  SpmvBytes b;
  b.compulsory_per_row = row_ptr + nonzeros_per_row * (col + r) + r + r;
  b.gather_per_row = row_ptr + nonzeros_per_row * (col + r + r) + r;
  return b;
}

struct Result {
  Config config;
  std::string preconditioner;  // as the case resolved it
  bool ok = false;
  std::string error;
  std::array<std::size_t, 3> kinds{};
  double particle_spacing = 0;
  double re_laplacian = 0;
  double particles = 0;  // mean over the measured steps
  int steps = 0;
  int warmup_steps = 0;
  double measure_start_time = 0, measure_end_time = 0;
  double mean_dt = 0;
  double ppe_iterations_per_step = 0;
  int ppe_unconverged_steps = 0;
  double ns_per_particle_per_cg_iteration = 0;
  double pcg_seconds_per_step = 0;       // the solve, preconditioner applications included
  double assembly_seconds_per_step = 0;  // ppe_count + ppe_scan + ppe_fill
  double mg_setup_seconds_per_step =
      0;  // mg_setup_*: aggregation cells, hierarchy, coarsest factor
  // Multigrid hierarchy of the last state (rows and nonzeros per level).
  std::vector<ppe::MultigridLevelInfo> mg_levels;
  double seconds_per_step = 0;
  double particle_steps_per_second = 0;
  double untimed_seconds_per_step = 0;
  double allocations_per_step = 0;        // Buffer allocations on the backend (grow-only: 0)
  std::vector<exec::TimerEntry> kernels;  // summed over the measured steps
  bench::TrafficSizes traffic_sizes;      // of the final state, for the byte model
  // One Jacobi-PCG iteration (its three passes) alone on the last matrix.
  double cg_iteration_seconds = 0, cg_iteration_best_seconds = 0;
  // SpMV on the last assembled matrix
  std::size_t rows = 0;
  long long nonzeros = 0;
  double nonzeros_per_row = 0;
  double spmv_seconds = 0, spmv_best_seconds = 0;
  double spmv_bytes_per_row = 0, spmv_gather_bytes_per_row = 0;
  double spmv_bandwidth_gbs = 0, spmv_best_bandwidth_gbs = 0, spmv_gather_bandwidth_gbs = 0;
};

template <int D>
void run_case(const Options& o, const Case& c, Result& res) {
  const exec::Backend b = o.backend;
  ParticleSet<D> particles(b);
  {
    const ParticleSet<D> initial = build_particles<D>(c.geometry, c.solver);
    res.kinds = count_by_kind(initial);
    particles.copy_from(initial);
  }
  Solver<D> solver(c.solver, particles, c.start_time, 0);
  solver.initialize(true);

  // Warm-up: let the column start to collapse so that the measured steps
  // see a moving free surface and a developed pressure field.
  const double warm_until = c.start_time + o.warmup_time;
  while (o.warmup_steps >= 0 ? res.warmup_steps < o.warmup_steps : solver.time() < warm_until) {
    solver.step();
    ++res.warmup_steps;
  }

  exec::synchronize(b);
  exec::Timers::global().reset();
  res.measure_start_time = solver.time();
  double particle_steps = 0, iterations = 0, iteration_rows = 0, dt_sum = 0;
  const std::size_t allocations_before = exec::allocation_count(b);
  const auto t0 = Clock::now();
  for (int s = 0; s < o.steps; ++s) {
    const StepReport r = solver.step();
    particle_steps += static_cast<double>(r.particles);
    iterations += r.ppe_iterations;
    iteration_rows += static_cast<double>(r.ppe_iterations) * static_cast<double>(r.particles);
    dt_sum += r.dt;
    if (!r.ppe_converged) ++res.ppe_unconverged_steps;
  }
  exec::synchronize(b);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  res.allocations_per_step =
      double(exec::allocation_count(b) - allocations_before) / double(o.steps);
  res.kernels = exec::Timers::global().entries();
  res.measure_end_time = solver.time();
  res.steps = o.steps;
  res.particles = particle_steps / o.steps;
  res.mean_dt = dt_sum / o.steps;
  res.ppe_iterations_per_step = iterations / o.steps;
  double pcg = 0, timed = 0, assembly = 0, mg_setup = 0;
  for (const exec::TimerEntry& e : res.kernels) {
    timed += e.seconds;
    if (e.label.rfind("pcg_", 0) == 0) pcg += e.seconds;
    if (e.label == "ppe_count" || e.label == "ppe_scan" || e.label == "ppe_fill")
      assembly += e.seconds;
    if (e.label.rfind("mg_setup_", 0) == 0) mg_setup += e.seconds;
  }
  res.pcg_seconds_per_step = pcg / o.steps;
  res.assembly_seconds_per_step = assembly / o.steps;
  res.mg_setup_seconds_per_step = mg_setup / o.steps;
  res.ns_per_particle_per_cg_iteration = iteration_rows > 0 ? pcg / iteration_rows * 1e9 : 0;
  res.seconds_per_step = wall / o.steps;
  res.untimed_seconds_per_step = std::max(0.0, wall - timed) / o.steps;
  res.particle_steps_per_second = wall > 0 ? particle_steps / wall : 0;

  // The SpMV alone, on the PPE matrix of the current state (the positions,
  // PND and surface flags the last step left; the same sparsity the solver saw).
  NeighborSearch<D> search(b);
  search.update(particles, solver.constants().re_max, false);
  ppe::PressureSolver<D> pressure(b, c.solver);
  pressure.assemble(particles.view(), search.list(), solver.constants(), solver.next_dt());
  const ppe::PressureSystem<D>& system = pressure.system();
  const ppe::CsrView a = system.matrix().view();
  if (pressure.setup_multigrid(particles.pos.cview(), search.grid(), solver.constants()))
    res.mg_levels = pressure.multigrid().levels();
  res.rows = a.rows;
  res.nonzeros = static_cast<long long>(system.matrix().nonzeros());
  res.traffic_sizes.dimension = D;
  res.traffic_sizes.particles = static_cast<double>(a.rows);
  res.traffic_sizes.neighbor_pairs = static_cast<double>(search.total_pairs());
  res.traffic_sizes.matrix_nonzeros = static_cast<double>(res.nonzeros);
  res.traffic_sizes.cells = static_cast<double>(search.grid().num_cells());
  {
    int bits = 1;  // as the search sorts: bits for the cell ids, 8 per radix pass
    while (bits < 32 && (std::uint64_t{1} << bits) < search.grid().num_cells()) ++bits;
    res.traffic_sizes.sort_passes = (bits + 7) / 8;
  }
  res.nonzeros_per_row = a.rows > 0 ? double(res.nonzeros) / double(a.rows) : 0;
  exec::Buffer<Real> y(b, a.rows);
  const exec::View<const Real> x = particles.pressure.cview();
  for (int k = 0; k < 3; ++k) ppe::spmv(b, a, x, y.view());  // caches, clocks, first touch
  exec::synchronize(b);
  exec::Timers::global().reset();
  double best = 0;
  for (int k = 0; k < o.spmv_repeats; ++k) {
    const auto s0 = Clock::now();
    ppe::spmv(b, a, x, y.view());
    exec::synchronize(b);
    const double s = std::chrono::duration<double>(Clock::now() - s0).count();
    best = k == 0 ? s : std::min(best, s);
  }
  for (const exec::TimerEntry& e : exec::Timers::global().entries())
    if (e.label == "ppe_spmv" && e.calls > 0) res.spmv_seconds = e.seconds / double(e.calls);
  exec::Timers::global().reset();
  res.spmv_best_seconds = best;
  const SpmvBytes bytes = spmv_bytes(res.nonzeros_per_row);
  res.spmv_bytes_per_row = bytes.compulsory_per_row;
  res.spmv_gather_bytes_per_row = bytes.gather_per_row;
  const double rows = static_cast<double>(a.rows);
  if (res.spmv_seconds > 0) {
    res.spmv_bandwidth_gbs = bytes.compulsory_per_row * rows / res.spmv_seconds * 1e-9;
    res.spmv_gather_bandwidth_gbs = bytes.gather_per_row * rows / res.spmv_seconds * 1e-9;
  }
  if (best > 0) res.spmv_best_bandwidth_gbs = bytes.compulsory_per_row * rows / best * 1e-9;

  // Jacobi-PCG iterations alone on the same matrix, right after the SpMV (the
  // same quiet or busy moment of the machine): the three passes of an
  // iteration, timed per solve of kCgIterations iterations (tolerance 0).
  constexpr int kCgIterations = 10;
  ppe::PcgSolver cg(b);
  ppe::JacobiPreconditioner jacobi{system.inv_diag()};
  exec::Buffer<Real> xs(b, a.rows);
  double cg_sum = 0, cg_best = 0;
  int cg_solves = 0;
  for (int k = 0; k < o.spmv_repeats + 1; ++k) {
    xs.fill_zero();
    exec::synchronize(b);
    exec::Timers::global().reset();
    const ppe::SolveResult sr =
        cg.solve(a, system.rhs(), xs.view(), jacobi, Real(0), kCgIterations);
    exec::synchronize(b);
    if (sr.iterations <= 0) break;
    double pass_seconds = 0;
    for (const exec::TimerEntry& e : exec::Timers::global().entries())
      if (e.label == "pcg_spmv_dot" || e.label == "pcg_update" || e.label == "pcg_direction")
        pass_seconds += e.seconds;
    const double per_iteration = pass_seconds / sr.iterations;
    if (k == 0) continue;  // first touch of the solver's vectors
    cg_sum += per_iteration;
    cg_best = cg_solves == 0 ? per_iteration : std::min(cg_best, per_iteration);
    ++cg_solves;
  }
  exec::Timers::global().reset();
  if (cg_solves > 0) {
    res.cg_iteration_seconds = cg_sum / cg_solves;
    res.cg_iteration_best_seconds = cg_best;
  }
  res.ok = true;
}

std::string spacing_text(double l0) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", l0);
  return buf;
}

nlohmann::json to_json(const Result& r, const Options& o, const exec::CopyBandwidth& copy,
                       const std::string& device) {
  nlohmann::json j;
  j["case"] = r.config.name;
  j["case_file"] = r.config.file;
  j["dimension"] = r.config.dimension;
  j["a_over_l0"] = r.config.a_over_l0;
  j["preconditioner"] = r.preconditioner;
  j["particle_spacing"] = r.particle_spacing;
  j["backend"] = exec::to_string(o.backend);
  j["threads"] = exec::host_threads();
  j["device"] = device;
  j["precision"] = sizeof(Real) == 8 ? "double" : "single";
  j["re_laplacian"] = r.re_laplacian;  // PPE radius, multiple of l0 (sets nnz per row)
  j["ok"] = r.ok;
  if (!r.ok) {
    j["error"] = r.error;
    return j;
  }
  j["particles"] = r.particles;
  j["fluid_particles"] = r.kinds[0];
  j["wall_particles"] = r.kinds[1];
  j["dummy_particles"] = r.kinds[2];
  j["warmup_steps"] = r.warmup_steps;
  j["steps"] = r.steps;
  j["measure_start_time"] = r.measure_start_time;
  j["measure_end_time"] = r.measure_end_time;
  j["mean_dt"] = r.mean_dt;
  j["ppe_iterations_per_step"] = r.ppe_iterations_per_step;
  j["ppe_unconverged_steps"] = r.ppe_unconverged_steps;
  j["ns_per_particle_per_cg_iteration"] = r.ns_per_particle_per_cg_iteration;
  j["pcg_seconds_per_step"] = r.pcg_seconds_per_step;
  j["ppe_assembly_seconds_per_step"] = r.assembly_seconds_per_step;
  j["mg_setup_seconds_per_step"] = r.mg_setup_seconds_per_step;
  j["ppe_setup_seconds_per_step"] = r.assembly_seconds_per_step + r.mg_setup_seconds_per_step;
  nlohmann::json levels = nlohmann::json::array();
  for (const ppe::MultigridLevelInfo& l : r.mg_levels)
    levels.push_back({{"rows", l.rows}, {"nonzeros", l.nonzeros}});
  j["mg_levels"] = levels;
  j["seconds_per_step"] = r.seconds_per_step;
  j["untimed_seconds_per_step"] = r.untimed_seconds_per_step;
  j["allocations_per_step"] = r.allocations_per_step;
  j["particle_steps_per_second"] = r.particle_steps_per_second;
  nlohmann::json k = nlohmann::json::object(), calls = nlohmann::json::object();
  for (const exec::TimerEntry& e : r.kernels) {
    k[e.label] = e.seconds / r.steps;
    calls[e.label] = double(e.calls) / r.steps;
  }
  j["kernel_seconds"] = k;    // label -> seconds per step
  j["kernel_calls"] = calls;  // label -> launches per step
  // Entries of the neighbour list of the final state (re_max, both
  // directions): the pair visits of one pass of a pair loop.
  j["neighbor_pairs"] = r.traffic_sizes.neighbor_pairs;
  j["ppe_rows"] = r.rows;
  j["nonzeros"] = r.nonzeros;
  j["nonzeros_per_row"] = r.nonzeros_per_row;
  j["spmv_byte_model"] = "compulsory";
  j["spmv_bytes_per_row"] = r.spmv_bytes_per_row;
  j["spmv_gather_bytes_per_row"] = r.spmv_gather_bytes_per_row;
  j["spmv_repeats"] = o.spmv_repeats;
  j["spmv_seconds"] = r.spmv_seconds;
  j["spmv_best_seconds"] = r.spmv_best_seconds;
  j["spmv_bandwidth_gbs"] = r.spmv_bandwidth_gbs;
  j["spmv_best_bandwidth_gbs"] = r.spmv_best_bandwidth_gbs;
  j["spmv_gather_bandwidth_gbs"] = r.spmv_gather_bandwidth_gbs;
  j["copy_bandwidth_gbs"] = copy.best_gbs;
  j["copy_mean_bandwidth_gbs"] = copy.mean_gbs;
  j["copy_bytes_per_array"] = copy.bytes_per_array;
  // Like with like: the fastest SpMV call against the fastest copy (STREAM style).
  j["spmv_fraction_of_copy"] = copy.best_gbs > 0 ? r.spmv_best_bandwidth_gbs / copy.best_gbs : 0.0;
  // Achieved bandwidth of every modelled label and of the step's parts, against
  // the same copy (bench/traffic_model.hpp). The CG model is Jacobi-PCG's.
  const bench::TrafficReport t = bench::traffic_report(r.kernels, r.steps, r.traffic_sizes);
  j["traffic"] = bench::to_json(t, r.particles, copy.best_gbs);
  {
    // The Jacobi-PCG iteration alone on the last matrix, like the SpMV: the
    // mean and the fastest of the timed solves, against the fastest copy.
    const double per_row = bench::cg_iteration_bytes_per_row(r.nonzeros_per_row);
    const double bytes = per_row * double(r.rows);
    const double mean = r.cg_iteration_seconds > 0 ? bytes / r.cg_iteration_seconds * 1e-9 : 0;
    const double best =
        r.cg_iteration_best_seconds > 0 ? bytes / r.cg_iteration_best_seconds * 1e-9 : 0;
    j["cg_iteration_bytes_per_row"] = per_row;
    j["cg_iteration_seconds"] = r.cg_iteration_seconds;
    j["cg_iteration_bandwidth_gbs"] = mean;
    j["cg_iteration_best_bandwidth_gbs"] = best;
    j["cg_iteration_fraction_of_copy"] = copy.best_gbs > 0 ? best / copy.best_gbs : 0.0;
  }
  return j;
}

void print_result(const Result& r, const exec::CopyBandwidth& copy) {
  if (!r.ok) {
    std::printf("%-18s  FAILED: %s\n", r.config.name.c_str(), r.error.c_str());
    return;
  }
  std::printf("%-18s %-9s %9.0f %8.1f %9.2f %9.2f %9.2f %7.1f%% %7.2f %10.3f %9.3g\n",
              r.config.name.c_str(), r.preconditioner.c_str(), r.particles,
              r.ppe_iterations_per_step, r.ns_per_particle_per_cg_iteration, r.spmv_bandwidth_gbs,
              r.spmv_best_bandwidth_gbs,
              copy.best_gbs > 0 ? 100.0 * r.spmv_best_bandwidth_gbs / copy.best_gbs : 0.0,
              r.nonzeros_per_row, 1e3 * r.seconds_per_step, r.particle_steps_per_second);
  std::fflush(stdout);
}

void print_kernels(const Result& r) {
  if (!r.ok) return;
  std::printf("\n%s, %s: %d steps (t = %.4f .. %.4f s, mean dt %.3g s), %.1f ms/step\n",
              r.config.name.c_str(), r.preconditioner.c_str(), r.steps, r.measure_start_time,
              r.measure_end_time, r.mean_dt, 1e3 * r.seconds_per_step);
  std::printf(
      "  PPE per step: %.1f CG it, setup %.3f ms (assembly %.3f + multigrid %.3f), "
      "solve %.3f ms\n",
      r.ppe_iterations_per_step, 1e3 * (r.assembly_seconds_per_step + r.mg_setup_seconds_per_step),
      1e3 * r.assembly_seconds_per_step, 1e3 * r.mg_setup_seconds_per_step,
      1e3 * r.pcg_seconds_per_step);
  if (!r.mg_levels.empty()) {
    std::printf("  multigrid levels (rows/nonzeros):");
    for (const ppe::MultigridLevelInfo& l : r.mg_levels)
      std::printf(" %zu/%lld", l.rows, static_cast<long long>(l.nonzeros));
    std::printf("\n");
  }
  std::printf("  %-26s %10s %7s %9s\n", "label", "ms/step", "share", "calls/st");
  double pcg = 0;
  for (const exec::TimerEntry& e : r.kernels) {
    if (e.label.rfind("pcg_", 0) == 0) pcg += e.seconds;
    const double per = e.seconds / r.steps;
    if (per < 0.005 * r.seconds_per_step) continue;
    std::printf("  %-26s %10.3f %6.1f%% %9.1f\n", e.label.c_str(), 1e3 * per,
                100.0 * per / r.seconds_per_step, double(e.calls) / r.steps);
  }
  std::printf("  %-26s %10.3f %6.1f%%\n", "(all pcg_*)", 1e3 * pcg / r.steps,
              100.0 * pcg / r.steps / r.seconds_per_step);
  std::printf("  %-26s %10.3f %6.1f%%\n", "(untimed host work)", 1e3 * r.untimed_seconds_per_step,
              100.0 * r.untimed_seconds_per_step / r.seconds_per_step);
  std::printf("  buffer allocations per step: %.1f\n", r.allocations_per_step);
}

/// Bytes moved (compulsory model) and bandwidth achieved, per part of the step.
void print_traffic(const Result& r, const exec::CopyBandwidth& copy) {
  if (!r.ok) return;
  const bench::TrafficReport t = bench::traffic_report(r.kernels, r.steps, r.traffic_sizes);
  const char* names[3] = {"non-PPE (search, operators)", "PPE assembly", "CG solve (modelled)"};
  std::printf("  %-28s %12s %9s %8s\n", "traffic (compulsory)", "B/particle", "GB/s", "of copy");
  for (int k = 0; k < 3; ++k) {
    const double s = t.group_seconds[k];
    const double gbs = s > 0 ? t.group_bytes[k] / s * 1e-9 : 0;
    std::printf("  %-28s %12.0f %9.2f %7.1f%%\n", names[k], t.group_bytes[k] / r.particles, gbs,
                copy.best_gbs > 0 ? 100 * gbs / copy.best_gbs : 0.0);
  }
  std::printf("  %-28s %10.3f ms/step\n", "(unmodelled labels)",
              1e3 * t.unmodelled_seconds_per_step);
  const double cg_bytes = bench::cg_iteration_bytes_per_row(r.nonzeros_per_row) * double(r.rows);
  auto frac = [&](double seconds, double bytes) {
    return seconds > 0 && copy.best_gbs > 0 ? 100 * bytes / seconds * 1e-9 / copy.best_gbs : 0.0;
  };
  std::printf(
      "  alone on the last matrix (best / mean of copy): SpMV %.1f%% / %.1f%%, "
      "Jacobi-CG iteration %.1f%% / %.1f%% (%.0f B/row)\n",
      frac(r.spmv_best_seconds, r.spmv_bytes_per_row * double(r.rows)),
      frac(r.spmv_seconds, r.spmv_bytes_per_row * double(r.rows)),
      frac(r.cg_iteration_best_seconds, cg_bytes), frac(r.cg_iteration_seconds, cg_bytes),
      bench::cg_iteration_bytes_per_row(r.nonzeros_per_row));
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  if (o.threads > 0) exec::set_host_threads(o.threads);
  if (o.sync_launches) exec::set_sync_launches(true);
  if (o.backend == exec::Backend::cuda && !exec::cuda_device_available()) {
    std::fprintf(stderr, "mps_bench: --backend cuda: %s\n",
                 exec::cuda_device_description().c_str());
    return 2;
  }
  std::vector<Config> configs;
  for (const Config& c : configurations(o.large, o.gpu_sizes, o.mg_sizes))
    if (o.filter.empty() || c.name.find(o.filter) != std::string::npos) configs.push_back(c);
  if (configs.empty()) usage(("no configuration matches '" + o.filter + "'").c_str());

  const std::string device = exec::device_description(o.backend);
  const std::size_t llc = exec::last_level_cache_bytes(o.backend);
  std::size_t copy_bytes =
      std::clamp<std::size_t>(4 * llc, std::size_t(256) << 20, std::size_t(1) << 30);
  if (o.copy_mib > 0) copy_bytes = static_cast<std::size_t>(o.copy_mib * 1024 * 1024);
  const exec::CopyBandwidth copy =
      exec::measure_copy_bandwidth(o.backend, copy_bytes, o.copy_repeats);
  exec::Timers::global().reset();

  std::printf("mps_bench | backend %s | %d thread(s) | %s | %s precision | launches %s\n",
              exec::to_string(o.backend), exec::host_threads(), device.c_str(),
              sizeof(Real) == 8 ? "double" : "single",
              exec::sync_launches() ? "waited for one by one (wall-clock timers)"
                                    : "queued (CUDA event timers on the device)");
  std::printf(
      "copy bandwidth: %.2f GB/s best, %.2f GB/s mean (2 x %.0f MiB arrays, read + write; "
      "LLC %.0f MiB)\n",
      copy.best_gbs, copy.mean_gbs, double(copy.bytes_per_array) / (1 << 20),
      double(llc) / (1 << 20));
  std::printf("steps measured: %d after warm-up to t = %g s%s\n\n", o.steps, o.warmup_time,
              o.warmup_steps >= 0 ? " (overridden by --warmup-steps)" : "");
  std::printf("%-18s %-9s %9s %8s %9s %9s %9s %8s %7s %10s %9s\n", "case", "precond", "particles",
              "it/step", "ns/(p*it)", "SpMV GB/s", "SpMV best", "of copy", "nnz/row", "ms/step",
              "p-steps/s");

  std::vector<Result> results;
  for (const Config& cfg : configs)
    for (const std::string& precond : o.preconditioners) {
      Result r;
      r.config = cfg;
      r.particle_spacing = kColumnWidth / cfg.a_over_l0;
      try {
        std::vector<std::string> overrides{"simulation.particle_spacing=" +
                                           spacing_text(r.particle_spacing)};
        if (precond != "case") overrides.push_back("ppe.preconditioner=" + precond);
        overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
        const Case c = read_case(o.cases_dir + "/" + cfg.file, overrides);
        r.preconditioner = precond != "case"                                      ? precond
                           : c.solver.preconditioner == Preconditioner::multigrid ? "multigrid"
                           : c.solver.preconditioner == Preconditioner::jacobi    ? "jacobi"
                                                                                  : "none";
        if (c.solver.dimension != cfg.dimension)
          throw std::runtime_error(cfg.file + " is not a " + std::to_string(cfg.dimension) +
                                   "D case");
        r.re_laplacian = c.solver.re_laplacian;
        if (cfg.dimension == 2)
          run_case<2>(o, c, r);
        else
          run_case<3>(o, c, r);
      } catch (const std::exception& e) {
        r.ok = false;
        r.error = e.what();
      }
      print_result(r, copy);
      results.push_back(std::move(r));
    }
  for (const Result& r : results) {
    print_kernels(r);
    print_traffic(r, copy);
  }

  if (!o.json_file.empty()) {
    nlohmann::json doc;
    doc["benchmark"] = "mps_bench";
    doc["backend"] = exec::to_string(o.backend);
    doc["threads"] = exec::host_threads();
    doc["device"] = device;
    doc["precision"] = sizeof(Real) == 8 ? "double" : "single";
    doc["sync_launches"] = exec::sync_launches();
    doc["last_level_cache_bytes"] = llc;
    doc["copy_bandwidth_gbs"] = copy.best_gbs;
    doc["copy_mean_bandwidth_gbs"] = copy.mean_gbs;
    doc["copy_bytes_per_array"] = copy.bytes_per_array;
    doc["copy_repeats"] = copy.repeats;
    doc["warmup_time"] = o.warmup_time;
    doc["runs"] = nlohmann::json::array();
    for (const Result& r : results) doc["runs"].push_back(to_json(r, o, copy, device));
    std::ofstream out(o.json_file);
    out << doc.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "mps_bench: cannot write %s\n", o.json_file.c_str());
      return 1;
    }
    std::printf("\nwrote %s\n", o.json_file.c_str());
  }
  bool all_ok = true;
  for (const Result& r : results) all_ok = all_ok && r.ok;
  return all_ok ? 0 : 1;
}
