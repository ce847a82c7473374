#!/usr/bin/python3
"""Compares the last frames of two runs particle by particle (matched by id).

usage: compare_runs.py REFERENCE_DIR RUN_DIR --l0 L0 --pos-tol T --p-tol T [--json FILE]

Fails (exit 1) unless both hold the same set of ids, every position agrees
within pos-tol * l0 and every pressure within p-tol * max |p| of the
reference. Prints the largest differences either way.
"""
import argparse
import json
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import meshio
import numpy as np


def last_frame(run_dir):
    pvd = ET.parse(Path(run_dir) / "particles.pvd").getroot()
    sets = pvd.find("Collection").findall("DataSet")
    last = max(sets, key=lambda d: float(d.get("timestep")))
    mesh = meshio.read(Path(run_dir) / last.get("file"))
    ids = np.asarray(mesh.point_data["id"]).astype(np.int64).ravel()
    order = np.argsort(ids)
    return (float(last.get("timestep")), ids[order], mesh.points[order],
            np.asarray(mesh.point_data["pressure"]).ravel()[order],
            np.asarray(mesh.point_data["velocity"])[order])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("reference")
    ap.add_argument("run")
    ap.add_argument("--l0", type=float, required=True)
    ap.add_argument("--pos-tol", type=float, required=True)
    ap.add_argument("--p-tol", type=float, required=True)
    ap.add_argument("--json")
    a = ap.parse_args()
    t0, id0, x0, p0, u0 = last_frame(a.reference)
    t1, id1, x1, p1, u1 = last_frame(a.run)
    ok = True
    report = {"reference": a.reference, "run": a.run, "time": t1,
              "particles": [int(id0.size), int(id1.size)]}
    # dt follows the largest speed, which differs in the last digits: 1e-9 t.
    if abs(t0 - t1) > 1e-9 * max(abs(t0), 1e-30) or id0.size != id1.size or not np.array_equal(id0, id1):
        print(f"FAIL: frames differ: t = {t0} / {t1}, {id0.size} / {id1.size} particles, "
              f"{np.setdiff1d(id0, id1).size} ids missing, {np.setdiff1d(id1, id0).size} extra")
        return 1
    dx = float(np.max(np.linalg.norm(x1 - x0, axis=1))) / a.l0
    pscale = float(np.max(np.abs(p0)))
    dp = float(np.max(np.abs(p1 - p0))) / pscale if pscale > 0 else 0.0
    du = float(np.max(np.linalg.norm(u1 - u0, axis=1)))
    report.update({"max_dx_over_l0": dx, "max_dp_over_pmax": dp, "max_du": du,
                   "p_max": pscale, "bit_identical": bool(dx == 0 and dp == 0)})
    print(f"{a.run} vs {a.reference} at t = {t1:.6f} s, {id1.size} particles: "
          f"max |dx| = {dx:.3e} l0, max |dp| = {dp:.3e} max|p| ({pscale:.1f} Pa), "
          f"max |du| = {du:.3e} m/s")
    if dx > a.pos_tol:
        print(f"FAIL: positions differ by {dx:.3e} l0 > {a.pos_tol}")
        ok = False
    if dp > a.p_tol:
        print(f"FAIL: pressures differ by {dp:.3e} max|p| > {a.p_tol}")
        ok = False
    if a.json:
        Path(a.json).write_text(json.dumps(report, indent=1))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
