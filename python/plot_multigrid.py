#!/usr/bin/python3
"""Jacobi- against multigrid-preconditioned CG on the 3D dam break (mps_bench JSON).

Usage: python/plot_multigrid.py BENCH.json [--out docs/img/multigrid_scaling.png]

BENCH.json is written by `mps_bench --mg-sizes --preconditioner both --json BENCH.json`.
Left: CG iterations per step against the number of particles, with the slopes of
a power-law fit; right: the PPE's time per step (setup: assembly + multigrid
hierarchy; solve: CG with the preconditioner) and the whole step.
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json_file")
    ap.add_argument("--out", default="docs/img/multigrid_scaling.png")
    args = ap.parse_args()
    with open(args.json_file) as f:
        doc = json.load(f)
    runs = [r for r in doc["runs"] if r.get("ok")]
    series = {}
    for r in runs:
        series.setdefault(r["preconditioner"], []).append(r)
    fig, (ax_it, ax_t) = plt.subplots(1, 2, figsize=(11, 4.4))
    styles = {"jacobi": ("tab:blue", "o"), "multigrid": ("tab:red", "s")}
    for name, rs in sorted(series.items()):
        rs.sort(key=lambda r: r["particles"])
        n = np.array([r["particles"] for r in rs])
        it = np.array([r["ppe_iterations_per_step"] for r in rs])
        setup = np.array([r["ppe_setup_seconds_per_step"] for r in rs])
        solve = np.array([r["pcg_seconds_per_step"] for r in rs])
        step = np.array([r["seconds_per_step"] for r in rs])
        color, marker = styles.get(name, ("k", "x"))
        slope = np.polyfit(np.log(n), np.log(it), 1)[0] if len(n) > 1 else float("nan")
        ax_it.loglog(n, it, marker=marker, color=color, label=f"{name} (~N^{slope:.2f})")
        ax_t.loglog(n, solve, marker=marker, color=color, label=f"{name}: PPE solve")
        ax_t.loglog(n, setup, marker=marker, color=color, ls="--", mfc="none",
                    label=f"{name}: PPE setup")
        ax_t.loglog(n, step, marker=marker, color=color, ls=":", alpha=0.6,
                    label=f"{name}: whole step")
    ax_it.set_xlabel("particles (fluid + wall + dummy)")
    ax_it.set_ylabel("CG iterations per step (tol 1e-8)")
    ax_it.set_title("3D dam break: CG iterations")
    ax_it.grid(True, which="both", alpha=0.3)
    ax_it.legend()
    ax_t.set_xlabel("particles (fluid + wall + dummy)")
    ax_t.set_ylabel("seconds per step")
    ax_t.set_title(f"time per step ({doc.get('threads', '?')} thread(s), {doc.get('backend', '?')})")
    ax_t.grid(True, which="both", alpha=0.3)
    ax_t.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
