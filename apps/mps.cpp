// mps: the command-line entry point (run, render, info).
#include <CLI/CLI.hpp>

#include <iostream>

#include "mps/app/distribution.hpp"
#include "mps/app/info_command.hpp"
#include "mps/app/render.hpp"
#include "mps/app/run_command.hpp"

int main(int argc, char** argv) {
  const mps::app::ProcessSession session;  // MPI and PETSc in MPS_ENABLE_MPI builds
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

  mps::app::RenderOptions render;
  double render_time = 0, render_vmin = 0, render_vmax = 0;
  CLI::App* render_cmd =
      cli.add_subcommand("render", "a PNG picture of one frame (shaded particles, no ParaView)");
  render_cmd->add_option("input", render.input, "run directory (particles.pvd) or FILE.vtu")
      ->required();
  render_cmd->add_option("--out", render.out, "the PNG to write")->required();
  auto* time_opt = render_cmd->add_option("--time", render_time,
                                          "the frame nearest to this time (default: the last)");
  render_cmd
      ->add_option("--field", render.field,
                   "colour by this point array (vectors: magnitude), height (y) or none")
      ->capture_default_str();
  render_cmd->add_option("--view", render.view, "3d, or xy: orthographic x-y (2D runs: xy)")
      ->capture_default_str();
  render_cmd
      ->add_option("--camera-azimuth", render.azimuth,
                   "degrees about the vertical y axis; 0 looks along -z")
      ->capture_default_str();
  render_cmd->add_option("--camera-elevation", render.elevation, "degrees above the horizontal")
      ->capture_default_str();
  render_cmd->add_option("--zoom", render.zoom, "1 fits fluid and walls into the image")
      ->capture_default_str();
  render_cmd->add_option("--width", render.width, "image width (pixels)")->capture_default_str();
  render_cmd->add_option("--height", render.height, "image height (pixels)")->capture_default_str();
  render_cmd
      ->add_option("--particle-scale", render.particle_scale,
                   "sphere diameter as a multiple of the particle spacing")
      ->capture_default_str();
  render_cmd->add_flag("--walls", render.walls, "draw wall particles too (grey)");
  render_cmd
      ->add_option("--clip", render.clip,
                   "keep particles with AXIS<VALUE or AXIS>VALUE, e.g. z<2.5")
      ->take_all();
  auto* vmin_opt = render_cmd->add_option("--min", render_vmin, "lower end of the colour range");
  auto* vmax_opt = render_cmd->add_option("--max", render_vmax, "upper end of the colour range");
  render_cmd->add_option("--colormap", render.colormap, "viridis or coolwarm")
      ->capture_default_str();
  render_cmd->add_option("--title", render.title, "text after the time in the top-left corner");
  render_cmd->add_flag("!--no-annotate", render.annotate, "no time, title or colour bar");

  CLI::App* info_cmd = cli.add_subcommand("info", "version, backends, precision, threads, GPU");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : mps::app::kExitBadInput;
  }
  if (*info_cmd) {
    if (mps::app::process_rank() == 0) std::cout << mps::app::info_text();
    return 0;
  }
  if (*render_cmd) {
    if (*time_opt) render.time = render_time;
    if (*vmin_opt) render.vmin = render_vmin;
    if (*vmax_opt) render.vmax = render_vmax;
    return mps::app::render_command(render);
  }
  return mps::app::run_case(run);
}
