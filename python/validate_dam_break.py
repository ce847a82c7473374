#!/usr/bin/python3
"""Dam-break surge front against Martin & Moyce (1952).

Usage: validate_dam_break.py RUN_DIR [RUN_DIR ...] [--a 0.05715] [--tmax 3.0]
                             [--png FILE] [--json FILE] [--max-abs-dz D]
The front is the right-most fluid particle plus half a spacing (a particle
stands for a cell of width l0), Z = x/a, T = t sqrt(2g/a). Prints the largest
|Z_sim - Z_exp| over the experimental points with T <= tmax for each run.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mps_post  # noqa: E402


def front_history(run_dir, a, g):
    l0 = None
    with open(os.path.join(run_dir, "case_resolved.toml")) as f:
        for line in f:
            if line.strip().startswith("particle_spacing"):
                l0 = float(line.split("=")[1].split("#")[0])
    out = []
    for t, path in mps_post.frames(run_dir):
        d = mps_post.read_frame(path)
        x = d["points"][d["kind"] == mps_post.FLUID]
        out.append((t * np.sqrt(2 * g / a), (x[:, 0].max() + 0.5 * l0) / a))
    return np.array(out), l0


def compare(history, exp, tmax):
    sel = exp["T"] <= tmax
    z = np.interp(exp["T"][sel], history[:, 0], history[:, 1])
    return z - exp["Z"][sel]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="+")
    p.add_argument("--a", type=float, default=0.05715)
    p.add_argument("--g", type=float, default=9.81)
    p.add_argument("--tmax", type=float, default=3.0)
    p.add_argument("--png")
    p.add_argument("--json")
    p.add_argument("--max-abs-dz", type=float,
                   help="exit with 1 when a run's max |dZ| exceeds this")
    args = p.parse_args()
    ok = True
    exp = mps_post.reference_csv("martin_moyce_1952_surge_front.csv")
    report = {}
    curves = {}
    for run in args.runs:
        hist, l0 = front_history(run, args.a, args.g)
        dz = compare(hist, exp, args.tmax)
        label = f"{os.path.basename(os.path.normpath(run))} (a/l0 = {args.a / l0:.0f})"
        report[run] = {"l0": l0, "max_abs_dZ": float(np.abs(dz).max()),
                       "mean_dZ": float(dz.mean()), "dZ": dz.tolist()}
        curves[label] = hist
        print(f"{label}: max |dZ| = {np.abs(dz).max():.3f}, mean dZ = {dz.mean():+.3f} (T <= {args.tmax})")
        if args.max_abs_dz is not None and np.abs(dz).max() > args.max_abs_dz:
            ok = False
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=2)
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.2))
        ax.plot(exp["T"], exp["Z"], "ko", label="Martin & Moyce 1952")
        for label, h in curves.items():
            ax.plot(h[:, 0], h[:, 1], "-", label=label)
        ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
        ax.set_ylabel(r"$Z = x/a$")
        ax.set_xlim(0, 3.5)
        ax.set_ylim(1, 5)
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
