// mps: the command-line entry point (run, info; render comes with the milk crown).
#include <CLI/CLI.hpp>

#include <iostream>

#include "mps/app/info_command.hpp"
#include "mps/app/run_command.hpp"

int main(int argc, char** argv) {
  CLI::App cli{"mps: incompressible free-surface flow by the MPS method"};
  cli.require_subcommand(1);

  mps::app::RunOptions run;
  CLI::App* run_cmd = cli.add_subcommand("run", "run a case file");
  run_cmd->add_option("case", run.case_file, "case file (TOML)")->required();
  run_cmd->add_option("--out", run.out_dir, "output directory (overrides output.directory)");
  run_cmd->add_option("--set", run.overrides, "override a case key: --set simulation.end_time=0.2")
      ->take_all();
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: all)");
  run_cmd->add_option("--backend", run.backend, "host or cuda")->default_val("host");
  run_cmd->add_option("--restart", run.restart, "continue from a checkpoint file");

  CLI::App* info_cmd = cli.add_subcommand("info", "version, backends, precision, threads, GPU");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : mps::app::kExitBadInput;
  }
  if (*info_cmd) {
    std::cout << mps::app::info_text();
    return 0;
  }
  return mps::app::run_case(run);
}
