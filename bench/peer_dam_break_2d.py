#!/usr/bin/env python3
"""Our 2D dam break on the problem of the peer comparison (issue 22, item 5).

cases/dam_break_2d.toml at a/l0 = 50 (simulation.particle_spacing = a/50,
a = 0.05715 m), from T = t sqrt(2g/a) = 0 to 3, run by `mps run` on the
given thread counts, interleaved when repeated. Reports per run the wall
time, particle-steps per second and wall seconds per simulated second (from
the run's summary.json), the CPU seconds of the process (all threads: on a
shared machine the wall time also holds the waits for a core), and the
median of each over the repeats.

The peer it is compared with is MPS-Basic, the Koshizuka-Shibata
laboratory's open MPS code (commit 334886f, serial Release build, its own
dam-break case at the same a/l0, fixed dt = 2e-4 s): docs/performance.md,
"Against the peer (item 5)", gives its build, its settings and the
interleaved runs of both codes on one machine.

    bench/peer_dam_break_2d.py --mps build/bin/mps --threads 1 2 --repeats 3 \\
        --json docs/data/peer_dam_break_2d.json
"""
import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

A = 0.05715  # column width of the dam-break cases (m)
G = 9.81


def run_once(mps, case, threads, out_dir, a_over_l0, t_end, frames):
    cmd = [
        mps, "run", case, "--threads", str(threads), "--out", out_dir,
        "--set", f"simulation.particle_spacing={A / a_over_l0!r}",
        "--set", f"simulation.end_time={t_end!r}",
        "--set", f"simulation.output_interval={t_end / frames!r}",
    ]
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    # CPU seconds of the run (user + system, all threads): on a machine
    # shared with other jobs the wall time also counts the waits for a core.
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout[-4000:])
        raise SystemExit(f"peer_dam_break_2d: {' '.join(cmd)} exited with {proc.returncode}")
    with open(os.path.join(out_dir, "summary.json")) as f:
        s = json.load(f)
    return {
        "threads": threads,
        "process_wall_seconds": wall,
        "process_cpu_seconds": cpu,
        "wall_seconds": s["wall_seconds"],
        "steps": s["steps"],
        "particles": s["particles"]["total"],
        "fluid_particles": s["particles"]["fluid"],
        "simulated_seconds": s["simulated_time"]["duration"],
        "particle_steps_per_second": s["particle_steps_per_second"],
        "wall_seconds_per_simulated_second": s["wall_seconds_per_simulated_second"],
        "ppe_iterations_per_step": s["ppe"]["iterations_per_step"],
    }


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--mps", default=os.path.join(here, "..", "build", "bin", "mps"))
    ap.add_argument("--case", default=os.path.join(here, "..", "cases", "dam_break_2d.toml"))
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--a-over-l0", type=float, default=50)
    ap.add_argument("--T-end", type=float, default=3.0, help="end of the run in T = t sqrt(2g/a)")
    ap.add_argument("--frames", type=int, default=10, help="frames written over the run")
    ap.add_argument("--json", help="write the runs and medians here")
    args = ap.parse_args()

    t_end = args.T_end / math.sqrt(2 * G / A)
    runs = []
    with tempfile.TemporaryDirectory(prefix="peer_dam_break_2d.") as tmp:
        for r in range(args.repeats):
            for th in args.threads:  # interleaved: 1, 2, 1, 2, ...
                out = os.path.join(tmp, f"r{r}-t{th}")
                res = run_once(args.mps, args.case, th, out, args.a_over_l0, t_end, args.frames)
                res["repeat"] = r
                runs.append(res)
                print(f"threads {th} repeat {r}: {res['wall_seconds']:.2f} s wall, "
                      f"{res['process_cpu_seconds']:.2f} s CPU, "
                      f"{res['steps']} steps, {res['particles']} particles, "
                      f"{res['particle_steps_per_second']:.3g} particle-steps/s, "
                      f"{res['wall_seconds_per_simulated_second']:.1f} wall s per simulated s",
                      flush=True)
    summary = {}
    for th in args.threads:
        mine = [r for r in runs if r["threads"] == th]
        summary[str(th)] = {
            k: {"median": statistics.median(r[k] for r in mine),
                "min": min(r[k] for r in mine), "max": max(r[k] for r in mine)}
            for k in ("wall_seconds", "process_cpu_seconds", "particle_steps_per_second",
                      "wall_seconds_per_simulated_second")
        }
        m = summary[str(th)]
        print(f"threads {th}: wall {m['wall_seconds']['median']:.2f} s "
              f"[{m['wall_seconds']['min']:.2f}-{m['wall_seconds']['max']:.2f}], "
              f"CPU {m['process_cpu_seconds']['median']:.2f} s, "
              f"{m['particle_steps_per_second']['median']:.3g} particle-steps/s, "
              f"{m['wall_seconds_per_simulated_second']['median']:.1f} wall s per simulated s")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"case": os.path.basename(args.case), "a_over_l0": args.a_over_l0,
                       "T_end": args.T_end, "t_end_seconds": t_end, "frames": args.frames,
                       "mps": os.path.abspath(args.mps), "runs": runs, "medians": summary},
                      f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    main()
