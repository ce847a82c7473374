#!/usr/bin/python3
"""Parameter study of beta and gamma of the kondo_koshizuka2011 source term.

For every (beta, gamma) of the grid it runs the 2D hydrostatic tank and the 2D
dam break with the mps binary and reports:
  * hydrostatic: max relative error of the time-averaged p(depth) below 3 l0
    and the pressure scatter (std of p within a row / rho g depth);
  * dam break: max |Z_sim - Z_exp| against Martin & Moyce for T <= 3.
The standard source term (gamma_r = 0.2) is run as the reference.

Usage: study_kondo_koshizuka.py --mps build/release/bin/mps --out /tmp/kk_study
           [--jobs 2] [--json FILE] [--markdown FILE]
"""
import argparse
import concurrent.futures as cf
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hydrostatic  # noqa: E402
import mps_post  # noqa: E402
import validate_dam_break  # noqa: E402

BETAS = [0.8, 0.9, 0.95, 1.0]
GAMMAS = [0.001, 0.01, 0.05, 0.2, 1.0]
HYDRO_END, HYDRO_AVG_FROM = 2.0, 1.0


def run(mps, case, out, sets):
    cmd = [mps, "run", os.path.join(mps_post.SOURCE_DIR, "cases", case), "--out", out,
           "--threads", "1"]
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode


def study_point(mps, root, label, sets):
    hd = os.path.join(root, f"hydro_{label}")
    dd = os.path.join(root, f"dam_{label}")
    rc_h = run(mps, "hydrostatic_2d.toml", hd,
               sets + [f"simulation.end_time={HYDRO_END}", "simulation.output_interval=0.02"])
    rc_d = run(mps, "dam_break_2d.toml", dd, sets)
    res = {"label": label, "sets": sets, "hydro_rc": rc_h, "dam_rc": rc_d}
    if rc_h == 0:
        prof = hydrostatic.profile(hd, HYDRO_AVG_FROM)
        res["hydro_max_error"] = hydrostatic.max_relative_error(prof)
        res["hydro_scatter"] = hydrostatic.relative_scatter(prof)
    if rc_d == 0:
        hist, _ = validate_dam_break.front_history(dd, 0.05715, 9.81)
        exp = mps_post.reference_csv("martin_moyce_1952_surge_front.csv")
        dz = validate_dam_break.compare(hist, exp, 3.0)
        res["dam_max_abs_dZ"] = float(abs(dz).max())
    return res


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mps", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--json")
    p.add_argument("--markdown")
    a = p.parse_args()
    points = [("standard", ["scheme.source_term=standard"])]
    for b in BETAS:
        for g in GAMMAS:
            if g > b:
                continue  # beta - gamma is the damping weight: keep it >= 0
            points.append((f"b{b}_g{g}", ["scheme.source_term=kondo_koshizuka2011",
                                          f"scheme.kk_beta={b}", f"scheme.kk_gamma={g}"]))
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        results = list(ex.map(lambda pt: study_point(a.mps, a.out, *pt), points))
    lines = ["| source term | beta | gamma | hydrostatic max error (depth > 3 l0) | "
             "pressure scatter | dam break max abs dZ (T <= 3) |", "|---|---|---|---|---|---|"]
    for r, (label, sets) in zip(results, points):
        b = next((s.split("=")[1] for s in sets if "kk_beta" in s), "-")
        g = next((s.split("=")[1] for s in sets if "kk_gamma" in s), "-")
        name = "standard (gamma_r 0.2)" if label == "standard" else "kondo_koshizuka2011"
        f = lambda k: (f"{r[k]:.3f}" if k in r else "diverged")  # noqa: E731
        lines.append(f"| {name} | {b} | {g} | {f('hydro_max_error')} | {f('hydro_scatter')} | "
                     f"{f('dam_max_abs_dZ')} |")
    table = "\n".join(lines)
    print(table)
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(results, fh, indent=2)
    if a.markdown:
        with open(a.markdown, "w") as fh:
            fh.write(table + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
