"""Crown measurements of a drop-impact run (cases/milk_crown_*.toml): rim radius, base radius
and crown height against time after impact, as CSV and a plot.

usage: /usr/bin/python3 python/crown.py RUN_DIR [RUN_DIR ...] [--labels A B ...]
           [--t-impact T] [--surface Y] [--sectors N] [--plot OUT.png] [--fit TMIN TMAX]

Definitions (y vertical, see docs/milk_crown.md):
- surface y_s: the undisturbed pool (film) surface = top of the fluid boxes of
  case_resolved.toml (override: --surface);
- impact axis: the vertical line through the drop's centre (first frame: the mean x, z of the
  fluid above y_s); drop radius R and diameter D = 2R from case_resolved.toml's fluid_sphere;
- impact time: when the drop's lowest point (centre - R) reaches y_s in free fall from the
  first frame's position and velocity (override: --t-impact);
- crown particles: fluid with y > y_s + l0, at horizontal distance r > R from the axis (the
  drop's own column is excluded: a metre-scale drop takes D/V = 0.36 s to sink);
- crown height h_c = max (y - y_s) over the crown particles;
- rim radius r_rim: in each of N azimuthal sectors, the mean r of the 3 highest crown
  particles; r_rim = the median over the sectors that have crown particles;
- base radius r_base: in each sector, the largest r of the crown particles within 3 l0 above
  y_s; r_base = the median over the sectors.
Writes RUN_DIR/crown.csv; with --fit, fits r/D = C sqrt(t V / D) (r = r_base) over
TMIN <= t* = t V / D <= TMAX and prints C (and the exponent of a free power law).
"""
import argparse
import os
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mps_post  # noqa: E402


def case_of(run):
    with open(os.path.join(run, "case_resolved.toml"), "rb") as f:
        return tomllib.load(f)


def measure(run, t_impact=None, surface=None, sectors=36):
    case = case_of(run)
    l0 = case["simulation"]["particle_spacing"]
    g = -case["physics"]["gravity"][1]
    if surface is None:
        surface = max(b["max"][1] for b in case["geometry"]["fluid_box"])
    sphere = case["geometry"]["fluid_sphere"][0]
    R = sphere["radius"]
    frames = mps_post.frames(run)
    first = mps_post.read_frame(frames[0][1])
    fl = first["kind"] == 0
    drop = fl & (first["points"][:, 1] > surface + 0.5 * l0)
    cx, cz = first["points"][drop, 0].mean(), first["points"][drop, 2].mean()
    if t_impact is None:
        # free fall of the nominal sphere from the first frame's state
        yb = first["points"][drop, 1].mean() - R - surface  # centre of mass - R
        v = -first["velocity"][drop, 1].mean()
        t_impact = frames[0][0] + (-v + np.sqrt(v * v + 2 * g * max(yb, 0.0))) / g
    V = -sphere["velocity"][1] + g * max(0.0, t_impact - case["simulation"]["start_time"])
    rows = []
    for t, path in frames:
        f = mps_post.read_frame(path)
        p = f["points"][f["kind"] == 0]
        x, y, z = p[:, 0] - cx, p[:, 1] - surface, p[:, 2] - cz
        r = np.hypot(x, z)
        crown = (y > l0) & (r > R)
        h = float(y[crown].max()) if crown.any() else 0.0
        phi = np.floor((np.arctan2(z, x) + np.pi) / (2 * np.pi) * sectors).astype(int) % sectors
        rim, base = [], []
        for s in range(sectors):
            m = crown & (phi == s)
            if m.sum() >= 3:
                top = np.argsort(y[m])[-3:]
                rim.append(r[m][top].mean())
            b = m & (y < 3 * l0)
            if b.any():
                base.append(r[b].max())
        rows.append((t, t - t_impact, float(np.median(rim)) if rim else np.nan,
                     float(np.median(base)) if base else np.nan, h, int(crown.sum()), len(rim)))
    header = "time,time_after_impact,rim_radius,base_radius,crown_height,crown_particles,sectors"
    np.savetxt(os.path.join(run, "crown.csv"), np.array(rows), delimiter=",", header=header,
               comments="", fmt="%.6g")
    return np.array(rows), dict(t_impact=t_impact, V=V, D=2 * R, l0=l0, surface=surface)


def fit(rows, info, tmin, tmax):
    D, V = info["D"], info["V"]
    ts = rows[:, 1] * V / D
    rd = rows[:, 3] / D
    m = (ts >= tmin) & (ts <= tmax) & np.isfinite(rd)
    if m.sum() < 3:
        return None
    C = float(np.sum(rd[m] * np.sqrt(ts[m])) / np.sum(ts[m]))
    n, lnc = np.polyfit(np.log(ts[m]), np.log(rd[m]), 1)
    return dict(C=C, exponent=float(n), prefactor=float(np.exp(lnc)), points=int(m.sum()))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--labels", nargs="*")
    ap.add_argument("--t-impact", type=float)
    ap.add_argument("--surface", type=float)
    ap.add_argument("--sectors", type=int, default=36)
    ap.add_argument("--plot")
    ap.add_argument("--fit", nargs=2, type=float, metavar=("TMIN", "TMAX"))
    a = ap.parse_args()
    labels = a.labels or [os.path.basename(os.path.normpath(r)) for r in a.runs]
    results = []
    for run, label in zip(a.runs, labels):
        rows, info = measure(run, a.t_impact, a.surface, a.sectors)
        results.append((label, rows, info))
        print(f"{label}: t_impact = {info['t_impact']:.5f} s, V = {info['V']:.3f} m/s, "
              f"D = {info['D']:.4g} m, l0 = {info['l0']:.4g} m -> {run}/crown.csv")
        for r in rows:
            if r[1] >= -1e-9:
                print(f"  t - t_impact = {r[1]:8.4f} s: rim r = {r[2]:.4g} m, base r = {r[3]:.4g} m, "
                      f"height = {r[4]:.4g} m ({int(r[5])} crown particles)")
        if a.fit:
            fr = fit(rows, info, *a.fit)
            if fr:
                print(f"  fit r_base/D = C sqrt(tV/D) over t* in [{a.fit[0]}, {a.fit[1]}]: "
                      f"C = {fr['C']:.3f}; free power law {fr['prefactor']:.3f} t*^{fr['exponent']:.3f} "
                      f"({fr['points']} frames)")
                info["fit"] = fr
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        for label, rows, info in results:
            m = rows[:, 1] >= -1e-9
            l, = ax[0].plot(rows[m, 1], rows[m, 2], "o-", ms=3, label=f"{label}: rim")
            ax[0].plot(rows[m, 1], rows[m, 3], "s--", ms=3, color=l.get_color(),
                       label=f"{label}: base")
            ax[1].plot(rows[m, 1], rows[m, 4], "o-", ms=3, label=label)
            if "fit" in info:
                D, V = info["D"], info["V"]
                tt = np.linspace(0, rows[m, 1].max(), 100)
                ax[0].plot(tt, info["fit"]["C"] * D * np.sqrt(tt * V / D), "k:",
                           label=f"C sqrt(tV/D) D, C = {info['fit']['C']:.2f}")
                ax[0].plot(tt, 1.1 * D * np.sqrt(tt * V / D), color="0.6", lw=1,
                           label="Josserand & Zaleski C = 1.1")
        ax[0].set_xlabel("time after impact (s)")
        ax[0].set_ylabel("crown radius (m)")
        ax[1].set_xlabel("time after impact (s)")
        ax[1].set_ylabel("crown height above the surface (m)")
        for x in ax:
            x.grid(alpha=0.3)
            x.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        print(f"plot: {a.plot}")


if __name__ == "__main__":
    main()
