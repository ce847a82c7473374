#include "mps/app/summary_observer.hpp"

#include <filesystem>
#include <utility>
#include <vector>

#include "mps/app/distribution.hpp"

namespace mps::app {

namespace {

/// Per rank and step: what a projection to more ranks needs
/// (docs/distributed.md). Logs the short version.
std::vector<std::pair<std::string, double>> decomposition_figures(spdlog::logger& log,
                                                                  const ExchangeSummary& e,
                                                                  long steps_taken) {
  std::vector<std::pair<std::string, double>> figures;
  const double steps = steps_taken > 0 ? double(steps_taken) : 1.0;
  auto add = [&](const std::string& key, const ExchangeSummary::Spread& v, double scale,
                 bool with_min) {
    if (with_min) figures.emplace_back(key + "_min", v.min / scale);
    figures.emplace_back(key + "_mean", v.mean / scale);
    figures.emplace_back(key + "_max", v.max / scale);
  };
  add("owned", e.owned, 1, true);
  add("ghosts", e.ghosts, 1, false);
  add("peers", e.peers, 1, false);
  add("migrate_bytes_per_step", e.migrate_bytes, steps, false);
  add("ghost_bytes_per_step", e.ghost_bytes, steps, false);
  add("refresh_bytes_per_step", e.refresh_bytes, steps, false);
  add("messages_per_step", e.messages, steps, false);
  figures.emplace_back("rebalances", e.rebalances);
  log.info(
      "decomposition: {} ranks, {:.0f}-{:.0f} owned and {:.0f} ghosts (mean) per rank, {:.0f} "
      "kB sent per rank and step (mean; {:.0f} kB ghost layers, {:.0f} kB refreshes), {} "
      "rebalance(s)",
      e.ranks, e.owned.min, e.owned.max, e.ghosts.mean,
      (e.migrate_bytes.mean + e.ghost_bytes.mean + e.refresh_bytes.mean) / steps / 1e3,
      e.ghost_bytes.mean / steps / 1e3, e.refresh_bytes.mean / steps / 1e3, e.rebalances);
  return figures;
}

}  // namespace

template <int D>
SummaryObserver<D>::SummaryObserver(spdlog::logger& log, const Case& c,
                                    const std::array<std::size_t, 3>& kinds, exec::Backend backend,
                                    double start_time, const Progress& progress,
                                    DomainExchange<D>* ex)
    : log_(log), case_(c), kinds_(kinds), backend_(backend), progress_(progress), ex_(ex) {
  totals_.start_time = start_time;
}

template <int D>
void SummaryObserver<D>::on_finish(RunEnd end, Solver<D>& solver) {
  if (end == RunEnd::diverged) totals_.status = "diverged";
  totals_.end_time = solver.time();
  totals_.wall_s = progress_.elapsed_s();
  std::vector<std::pair<std::string, double>> figures;
  if (ex_) figures = decomposition_figures(log_, ex_->summary(), totals_.steps);  // collective
  const std::string& dir = case_.output.directory;
  if (process_rank() == 0)
    write_run_summary(case_, kinds_, totals_, backend_, dir + "/summary.json", process_count(),
                      std::move(figures));
  log_.info("done: {} steps, t = {:.6f} s, wall {} ({:.3g} particle-steps/s)", totals_.steps,
            solver.time(), format_duration(totals_.wall_s),
            totals_.wall_s > 0 ? double(totals_.particle_steps) / totals_.wall_s : 0.0);
  log_.info("output: {}/particles.pvd (open it in ParaView), stats.csv, summary.json",
            std::filesystem::absolute(dir).string());
}

template class SummaryObserver<2>;
template class SummaryObserver<3>;

}  // namespace mps::app
