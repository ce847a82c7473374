#!/usr/bin/python3
"""Plots of fuerstenau2020's validation for docs/validation.md.

  plot_fuerstenau2020.py curvature DATA.txt OUT.png
      the median and interquartile range of kappa R / (d - 1) against R / l0,
      from the lines that mps_curvature_gates and mps_curvature_tests print
      (docs/data/fuerstenau2020_curvature.txt);
  plot_fuerstenau2020.py oscillation RUN_DIR OUT.png
      rms(x) - rms(y) of the fluid against time for a run of
      cases/oscillating_drop_2d_fuerstenau2020.toml, with the Rayleigh-Lamb
      period T = 2 pi / sqrt(6 sigma / (rho R^3)) marked;
  plot_fuerstenau2020.py contact OUT_DIR OUT.png
      the last frame of each sessile_<angle> run that
      python/validate_contact_angle.py wrote into OUT_DIR (2D), fluid and walls,
      with a line through the outermost fluid particles' foot at the input angle.
"""
import glob
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402

LINE = re.compile(r"(\d)D (concentric|lattice) R = (\d+) l0, jitter ([\d.]+) l0, kernel ([\d.]+) l0: "
                  r"\d+ surface particles, kappa R/\(d-1\) median ([\d.]+), IQR ([\d.]+)")


def curvature(data, out):
    rows = [LINE.match(l) for l in open(data)]
    rows = [m for m in rows if m]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, scaled in zip(axes, (False, True)):
        for dim, kind, marker in (("2", "concentric", "o"), ("3", "concentric", "s"), ("3", "lattice", "^")):
            for jitter, colour in (("0.00", "k"), ("0.05", "tab:blue"), ("0.10", "tab:red")):
                pts = []
                for m in rows:
                    r, h = int(m[3]), float(m[5])
                    want = 3.2 * (r / 10) ** (2 / 3) if scaled else 3.2
                    if m[1] == dim and m[2] == kind and m[4] == jitter and abs(h - want) < 0.01:
                        pts.append((r, float(m[6]), float(m[7])))
                if not pts:
                    continue
                pts.sort()
                r, med, iqr = map(np.array, zip(*pts))
                ax.errorbar(r * (1 + 0.03 * (int(dim) - 2)), med, yerr=iqr / 2, marker=marker, color=colour,
                            capsize=3, label=f"{dim}D {kind}, jitter {jitter} l0")
        ax.axhspan(0.95, 1.05, color="0.9", zorder=0)
        ax.set_xscale("log")
        ax.set_xticks([10, 20, 40])
        ax.set_xticklabels(["10", "20", "40"])
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_xlabel("R / l0")
        ax.set_title("kernel 3.2 (R / 10 l0)^(2/3) l0 (the gates)" if scaled else "kernel 3.2 l0 (default)")
    axes[0].set_ylabel("median of kappa R / (d - 1), bars: IQR / 2")
    axes[0].set_ylim(0.5, 1.5)
    axes[1].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def oscillation(run, out):
    import meshio
    files = sorted(glob.glob(run + "/particles_*.vtu"))
    case = open(run + "/case_resolved.toml").read()
    dt_out = float(re.search(r"output_interval = ([\d.e+-]+)", case)[1])
    rho = float(re.search(r"density = ([\d.e+-]+)", case)[1])
    sigma = float(re.search(r"surface_tension = ([\d.e+-]+)", case)[1])
    t, a = [], []
    for k, f in enumerate(files):
        m = meshio.read(f)
        x = m.points[m.point_data["kind"] == 0][:, :2]
        x = x - x.mean(0)
        s = np.sqrt((x ** 2).mean(0))
        t.append(k * dt_out)
        a.append((s[0] - s[1]) * 1e3)
        if k == 0:
            radius = np.sqrt(len(x) / np.pi) * float(re.search(r"particle_spacing = ([\d.e+-]+)", case)[1])
    period = 2 * np.pi / np.sqrt(6 * sigma / (rho * radius ** 3))
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, a, "k-", lw=1, label="mps, fuerstenau2020")
    for k in range(1, int(t[-1] / period) + 1):
        ax.axvline(k * period, color="tab:red", lw=0.8, ls="--", label="Rayleigh-Lamb periods" if k == 1 else None)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("rms(x) - rms(y) (mm)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def contact(out_dir, out):
    import meshio
    runs = sorted(glob.glob(out_dir + "/sessile_*"), key=lambda d: float(d.split("_")[-1]))
    fig, axes = plt.subplots(1, len(runs), figsize=(4 * len(runs), 2.6), sharey=True)
    for ax, run in zip(np.atleast_1d(axes), runs):
        theta = float(run.split("_")[-1])
        m = meshio.read(sorted(glob.glob(run + "/particles_*.vtu"))[-1])
        kind = m.point_data["kind"]
        x = m.points[:, :2] * 1e3
        ax.plot(*x[kind != 0].T, ".", color="0.6", ms=2)
        f = x[kind == 0]
        ax.plot(*f.T, ".", color="tab:blue", ms=2)
        foot = f[f[:, 1] < f[:, 1].min() + 0.6]
        for side, sign in ((foot[:, 0].max(), -1), (foot[:, 0].min(), 1)):
            d = 6 * np.array([sign * np.cos(np.radians(theta)), np.sin(np.radians(theta))])
            ax.plot([side, side + d[0]], [f[:, 1].min(), f[:, 1].min() + d[1]], "r-", lw=1)
        ax.set_title(f"input {theta:.0f} deg")
        ax.set_aspect("equal")
        ax.set_xlim(f[:, 0].mean() - 20, f[:, 0].mean() + 20)
        ax.set_ylim(x[:, 1].min(), f[:, 1].max() + 3)
        ax.set_xlabel("x (mm)")
    np.atleast_1d(axes)[0].set_ylabel("y (mm)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    {"curvature": curvature, "oscillation": oscillation, "contact": contact}[sys.argv[1]](sys.argv[2], sys.argv[3])
