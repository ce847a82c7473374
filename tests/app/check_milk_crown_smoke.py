"""Smoke test of the paper's milk-crown case (cases/milk_crown_paper.toml) at a coarse spacing.

usage: check_milk_crown_smoke.py MPS_BINARY CASE.toml WORK_DIR

Runs 3 steps at l0 = 1/6 m and checks: the run completed, the fluid count is the lattice
count of the pool and the drop (docs/milk_crown.md), no particle was lost (stats.csv and the
last frame), and every field of the last frame is finite.
"""
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import mps_post  # noqa: E402
import numpy as np  # noqa: E402

L0 = 1.0 / 6.0


def sphere_count(q):
    """Lattice points k (integer vector) with |k| < q (the builder's rule)."""
    m = math.ceil(q)
    return sum(1 for x in range(-m, m + 1) for y in range(-m, m + 1) for z in range(-m, m + 1)
               if x * x + y * y + z * z < q * q)


def main():
    mps, case, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    cmd = [mps, "run", case, "--out", work, "--threads", "2",
           "--set", f"simulation.particle_spacing={L0!r}", "--set", "simulation.max_steps=3"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    s = json.load(open(os.path.join(work, "summary.json")))
    pool = round(5.0 / L0) * round(0.5 / L0) * round(5.0 / L0)
    drop = sphere_count(0.7865 / L0 - 1e-9)
    fluid = pool + drop
    failures = []
    if s["status"] != "completed" or s["steps"] != 3:
        failures.append(f"status {s['status']}, steps {s['steps']}")
    if s["particles"]["fluid"] != fluid:
        failures.append(f"fluid particles {s['particles']['fluid']}, expected {pool} + {drop}")
    st = mps_post.stats(work)
    if not np.all(st["particles"] == s["particles"]["total"]):
        failures.append(f"particles lost: {st['particles']} of {s['particles']['total']}")
    t, path = mps_post.frames(work)[-1]
    f = mps_post.read_frame(path)
    if len(f["points"]) != s["particles"]["total"] or np.sum(f["kind"] == 0) != fluid:
        failures.append(f"last frame ({path}) has {len(f['points'])} points, "
                        f"{np.sum(f['kind'] == 0)} fluid")
    for name, v in f.items():
        if not np.all(np.isfinite(v)):
            failures.append(f"{name} is not finite everywhere in {path}")
    if failures:
        print("FAIL:", *failures, sep="\n  ")
        return 1
    print(f"ok: {fluid} fluid ({pool} pool + {drop} drop), {s['particles']['total']} in all, "
          f"3 steps, last frame t = {t}, every field finite")
    return 0


if __name__ == "__main__":
    sys.exit(main())
