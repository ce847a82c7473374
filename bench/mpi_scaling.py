#!/usr/bin/python3
"""Strong and weak scaling of an MPI run, and a projection to more ranks.

Runs the 3D dam break with `mpirun -np P mps run` for each P of --ranks
(strong: one fixed resolution; weak: the tank a*P deep, so that the
particles per rank stay fixed), reads each run's summary.json (wall time,
PPE iterations, particles owned and ghosts per rank, bytes and messages
sent per rank and step) and writes them as JSON.

The projection to 8, 64 and 512 ranks uses only measured per-rank figures
and a stated network model (docs/distributed.md):
  t_step(P) = t_particle * N/P * (1 + f_search * ghosts / (N/P))
              (compute, measured on 1 rank; f_search: its neighbour-search share)
            + our halo: messages * latency + bytes / bandwidth   (measured per ghost)
            + the PPE's halo: per CG iteration one SpMV exchange and a V-cycle
              of 3 exchanges on each of L = log8(N/P / 500) levels, 8 bytes
              per ghost row, the coarser levels 1/8 the rows each
            + reductions: (2 per CG iteration + 12) * latency * log2(P)
with the ghosts per rank scaled like the surface of an ORB subdomain,
ghosts ~ g * (N/P)^((d-1)/d), g fitted to the largest measured P, and the
CG iterations per step of the largest measured P (BoomerAMG: about flat).

usage: bench/mpi_scaling.py --mps build/mpi/bin/mps [--ranks 1 2 4] [--json FILE]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
A = 0.05715  # Martin & Moyce's column width (m)


def run(mps, mpiexec, np_, out, spacing, depth_factor, steps):
    sets = [f"simulation.particle_spacing={spacing}", f"simulation.max_steps={steps}",
            "output.checkpoint_interval=0", "simulation.output_interval=10",
            "ppe.solver=petsc",  # on one rank too, so that every P solves alike
            f"geometry.fluid_box.0.max=[{A},{2 * A},{A * depth_factor}]",
            f"geometry.container.0.max=[{5 * A},{3 * A},{A * depth_factor}]"]
    cmd = [mps, "run", str(ROOT / "cases/dam_break_3d.toml"), "--out", str(out)]
    for s in sets:
        cmd += ["--set", s]
    if np_ > 1:
        cmd = [mpiexec, "--oversubscribe", "-np", str(np_)] + cmd
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    s = json.loads((Path(out) / "summary.json").read_text())
    kernels = {k["label"]: k["seconds"] for k in s["kernel_times"]}
    comm = sum(v for k, v in kernels.items() if k.startswith("mpi_"))
    d = s.get("distributed", {})
    n = s["particles"]["total"]
    return {
        "ranks": np_, "particles": n, "steps": s["steps"],
        "wall_seconds": s["wall_seconds"],
        "seconds_per_step": s["wall_seconds"] / max(s["steps"], 1),
        "ppe_iterations_per_step": s["ppe"]["iterations_per_step"],
        "ppe_seconds_per_step_rank0": kernels.get("ppe_petsc", 0.0) / max(s["steps"], 1),
        "comm_seconds_per_step_rank0": comm / max(s["steps"], 1),
        "search_fraction": sum(v for k, v in kernels.items() if k.startswith("neighbor_")) /
        max(sum(kernels.values()), 1e-30),
        "owned_mean": d.get("owned_mean", n), "owned_max": d.get("owned_max", n),
        "ghosts_mean": d.get("ghosts_mean", 0.0), "ghosts_max": d.get("ghosts_max", 0.0),
        "peers_max": d.get("peers_max", 0.0),
        "bytes_per_step_per_rank_mean": sum(d.get(k, 0.0) for k in (
            "migrate_bytes_per_step_mean", "ghost_bytes_per_step_mean",
            "refresh_bytes_per_step_mean")),
        "bytes_per_step_per_rank_max": sum(d.get(k, 0.0) for k in (
            "migrate_bytes_per_step_max", "ghost_bytes_per_step_max",
            "refresh_bytes_per_step_max")),
        "messages_per_step_per_rank_max": d.get("messages_per_step_max", 0.0),
        "rebalances": d.get("rebalances", 0.0),
    }


def project(base, top, model, targets, n_total_fn, dim=3):
    """Efficiency at each target rank count from the measured 1-rank cost
    per particle and the halo figures of the run `top` (largest P)."""
    t_particle = base["seconds_per_step"] / base["particles"]
    g = top["ghosts_max"] / (top["owned_max"] ** ((dim - 1) / dim))
    bytes_per_ghost = top["bytes_per_step_per_rank_max"] / max(top["ghosts_max"], 1)
    msgs_per_peer = top["messages_per_step_per_rank_max"] / max(top["peers_max"], 1)
    iters = top["ppe_iterations_per_step"]
    out = []
    for p in targets:
        n = n_total_fn(p)
        local = n / p
        ghosts = g * local ** ((dim - 1) / dim)
        peers = min(p - 1, 26)  # an ORB box in 3D touches at most ~26 others
        # The neighbour search also runs over the ghosts.
        t_comp = t_particle * local * (1 + base["search_fraction"] * ghosts / local)
        t_halo = peers * msgs_per_peer * model["latency_s"] + \
            ghosts * bytes_per_ghost / model["bandwidth_Bps"]
        levels = max(1.0, math.log(max(local / 500.0, 1.0), 8))
        ppe_msgs = iters * peers * (1 + 3 * levels)
        ppe_bytes = iters * ghosts * 8 * (1 + 3 * 8 / 7)
        t_ppe = ppe_msgs * model["latency_s"] + ppe_bytes / model["bandwidth_Bps"]
        t_red = (2 * iters + 12) * model["latency_s"] * math.log2(max(p, 2))
        t = t_comp + t_halo + t_ppe + t_red
        t1 = t_particle * n  # one rank: no ghosts
        out.append({"ranks": p, "particles": n, "particles_per_rank": local,
                    "ghosts_per_rank": ghosts,
                    "bytes_per_step_per_rank": ghosts * bytes_per_ghost + ppe_bytes,
                    "messages_per_step_per_rank": peers * msgs_per_peer + ppe_msgs,
                    "seconds_per_step": t, "compute_fraction": t_comp / t,
                    "efficiency": t1 / (p * t)})
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mps", required=True)
    ap.add_argument("--mpiexec", default="mpirun")
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--strong-spacing", type=float, default=A / 14)
    ap.add_argument("--weak-spacing", type=float, default=A / 10)
    ap.add_argument("--latency", type=float, default=2e-6, help="network latency (s)")
    ap.add_argument("--bandwidth", type=float, default=10e9, help="network bandwidth (B/s)")
    ap.add_argument("--json")
    a = ap.parse_args()
    model = {"latency_s": a.latency, "bandwidth_Bps": a.bandwidth}
    result = {"model": model, "strong": [], "weak": []}
    with tempfile.TemporaryDirectory() as tmp:
        for p in a.ranks:
            result["strong"].append(run(a.mps, a.mpiexec, p, Path(tmp) / f"s{p}",
                                        a.strong_spacing, 1, a.steps))
            result["weak"].append(run(a.mps, a.mpiexec, p, Path(tmp) / f"w{p}",
                                      a.weak_spacing, p, a.steps))
    for kind in ("strong", "weak"):
        rows = result[kind]
        base = rows[0]
        for r in rows:
            scale = r["particles"] / base["particles"]
            r["efficiency"] = base["seconds_per_step"] * scale / (r["ranks"] * r["seconds_per_step"])
        print(f"{kind} scaling (measured on this machine; timings mean little on 2 cores):")
        print(" ranks particles  s/step  PPE it/step  owned/rank  ghosts/rank  kB/step/rank  msgs/step")
        for r in rows:
            print(f" {r['ranks']:5d} {r['particles']:9d} {r['seconds_per_step']:7.3f} "
                  f"{r['ppe_iterations_per_step']:11.1f} {r['owned_max']:11.0f} "
                  f"{r['ghosts_max']:12.0f} {r['bytes_per_step_per_rank_max'] / 1e3:13.1f} "
                  f"{r['messages_per_step_per_rank_max']:10.1f}")
    top_s, top_w = result["strong"][-1], result["weak"][-1]
    if top_s["ranks"] > 1:
        n_strong = 64 * top_s["particles"]  # a problem big enough to spread over 512 ranks
        result["projection_strong"] = project(result["strong"][0], top_s, model, [8, 64, 512],
                                              lambda p: n_strong)
        per_rank = top_w["particles"] / top_w["ranks"]
        result["projection_weak"] = project(result["weak"][0], top_w, model, [8, 64, 512],
                                            lambda p: per_rank * p)
        for kind in ("projection_strong", "projection_weak"):
            print(f"{kind} (latency {a.latency:.0e} s, bandwidth {a.bandwidth:.0e} B/s):")
            for r in result[kind]:
                print(f"  {r['ranks']:4d} ranks: {r['particles_per_rank']:10.0f} particles/rank, "
                      f"{r['ghosts_per_rank']:8.0f} ghosts, "
                      f"{r['bytes_per_step_per_rank'] / 1e6:6.2f} MB and "
                      f"{r['messages_per_step_per_rank']:5.0f} messages/step, "
                      f"compute {100 * r['compute_fraction']:3.0f} %, "
                      f"efficiency {r['efficiency']:.2f}")
    if a.json:
        Path(a.json).write_text(json.dumps(result, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
