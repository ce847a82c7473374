#!/usr/bin/env python3
"""kondo2007 surface tension against theory, from mps output directories.

    /usr/bin/python3 python/validate_surface_tension.py [--run] [--out output/st]

With --run the cases are run first (build/bin/mps or $MPS); otherwise the
output directories under --out must exist. Prints the numbers and writes PNG
plots into docs/img/:
- laplace_drop_2d / _3d: time-averaged pressure of particles with r < R/2
  against the Laplace jump (d - 1) sigma / R, R the volume-equivalent radius;
- oscillating_drop_2d / _3d: rms(x) - rms(y) against time; period against
  Rayleigh-Lamb (2D: omega^2 = 6 sigma/(rho R^3), 3D: 8 sigma/(rho R^3));
- square_drop_2d: r_max / r_min of the outline (outermost particle of 32 sectors);
- sessile_drop_2d at 60 and 120 degrees: circle fitted to the free surface,
  contact angle at the wall y = 0.
"""
import argparse
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mps_post as mp  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SRC = mp.SOURCE_DIR
IMG = os.path.join(SRC, "docs", "img")
RHO, SIGMA, L0 = 1000.0, 0.0728, 0.001


def run(case, out, sets=()):
    exe = os.environ.get("MPS", os.path.join(SRC, "build", "bin", "mps"))
    cmd = [exe, "run", os.path.join(SRC, "cases", case + ".toml"), "--out", out]
    for s in sets:
        cmd += ["--set", s]
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def load(directory, dim):
    out = []
    for t, path in mp.frames(directory):
        f = mp.read_frame(path)
        fluid = f["kind"] == mp.FLUID
        out.append((t, f["points"][fluid, :dim], f["pressure"][fluid], f["free_surface"][fluid]))
    return out


def volume_radius(dim, n):
    return L0 * (np.sqrt(n / np.pi) if dim == 2 else np.cbrt(3 * n / (4 * np.pi)))


def laplace(directory, dim):
    fr = load(directory, dim)
    r_eff = volume_radius(dim, len(fr[0][2]))
    theory = (dim - 1) * SIGMA / r_eff
    t = np.array([f[0] for f in fr])
    p_in = []
    for _, x, p, _ in fr:
        r = np.linalg.norm(x - x.mean(0), axis=1)
        p_in.append(p[r < 0.5 * r_eff].mean())
    p_in = np.array(p_in)
    late = t >= t[-1] / 2
    mean = p_in[late].mean()
    print(f"laplace {dim}D: R = {r_eff / L0:.2f} l0, p(r < R/2) = {mean:.2f} +- "
          f"{p_in[late].std():.2f} Pa, Laplace (d-1) sigma/R = {theory:.2f} Pa, ratio {mean / theory:.2f}")
    plt.figure(figsize=(5, 3.5))
    plt.plot(t, p_in, label="mean p, r < R/2")
    plt.axhline(theory, color="k", ls="--", label="(d-1) sigma / R")
    plt.xlabel("t (s)")
    plt.ylabel("p (Pa)")
    plt.title(f"Resting drop {dim}D, R = {r_eff / L0:.1f} l0")
    plt.legend()
    plt.tight_layout()
    plt.savefig(os.path.join(IMG, f"st_laplace_{dim}d.png"), dpi=100)
    plt.close()
    return mean, theory


def first_min_period(t, s, t_theory):
    w = t_theory / 20
    sm = np.array([s[np.abs(t - ti) <= w / 2].mean() for ti in t])
    for i in range(1, len(sm) - 1):
        if sm[i] < 0.5 * sm[0] and sm[i] <= sm[i - 1] and sm[i] <= sm[i + 1]:
            return 2 * t[i], sm
    return float("nan"), sm


def oscillation(directory, dim, r):
    fr = load(directory, dim)
    t = np.array([f[0] for f in fr])
    s = np.array([x[:, 0].std() - x[:, 1].std() for _, x, _, _ in fr])
    omega2 = (6 if dim == 2 else 8) * SIGMA / (RHO * r ** 3)
    t_th = 2 * np.pi / np.sqrt(omega2)
    t_meas, sm = first_min_period(t, s, t_th)
    print(f"oscillation {dim}D: R = {r / L0:.1f} l0, period {t_meas:.4f} s, Rayleigh-Lamb "
          f"{t_th:.4f} s, ratio {t_meas / t_th:.3f}")
    plt.figure(figsize=(5, 3.5))
    plt.plot(t, s * 1e3, lw=0.8, label="rms(x) - rms(y)")
    plt.plot(t, sm * 1e3, label="smoothed")
    plt.plot(t, s[0] * 1e3 * np.cos(2 * np.pi * t / t_th), "k--", lw=0.8, label="Rayleigh-Lamb")
    plt.xlabel("t (s)")
    plt.ylabel("mm")
    plt.title(f"Mode-2 drop {dim}D, R = {r / L0:.0f} l0")
    plt.legend()
    plt.tight_layout()
    plt.savefig(os.path.join(IMG, f"st_oscillation_{dim}d.png"), dpi=100)
    plt.close()
    return t_meas, t_th


def square(directory):
    fr = load(directory, 2)
    t, q = [], []
    for ti, x, _, _ in fr:
        d = x - x.mean(0)
        r = np.linalg.norm(d, axis=1)
        k = ((np.arctan2(d[:, 1], d[:, 0]) + np.pi) / (2 * np.pi) * 32).astype(int) % 32
        rout = np.array([r[k == i].max() for i in range(32) if np.any(k == i)])  # outline
        t.append(ti)
        q.append(rout.max() / rout.min())
    print(f"square drop: r_max/r_min {q[0]:.3f} at t = 0, {np.mean(q[len(q) // 2:]):.3f} "
          f"(mean over t > {t[len(t) // 2]:.2f} s)")
    plt.figure(figsize=(5, 3.5))
    plt.plot(t, q)
    plt.xlabel("t (s)")
    plt.ylabel("outline r_max / r_min")
    plt.title("Square drop 2D (24 l0)")
    plt.tight_layout()
    plt.savefig(os.path.join(IMG, "st_square_2d.png"), dpi=100)
    plt.close()


def contact_angle(directory, theta_in, ax):
    fr = load(directory, 2)
    late = fr[len(fr) // 2:]
    angles = []
    for _, x, _, fs in late:
        sx = x[(fs > 0) & (x[:, 1] > 1.5 * L0)]  # the free surface, off the wall layer
        # algebraic circle fit: x^2 + y^2 + D x + E y + F = 0
        a = np.c_[sx[:, 0], sx[:, 1], np.ones(len(sx))]
        b = -(sx[:, 0] ** 2 + sx[:, 1] ** 2)
        dd, ee, ff = np.linalg.lstsq(a, b, rcond=None)[0]
        xc, yc = -dd / 2, -ee / 2
        rc = np.sqrt(xc ** 2 + yc ** 2 - ff)
        angles.append(np.degrees(np.arccos(np.clip((0.0 - yc) / rc, -1, 1))))
    theta = np.mean(angles)
    print(f"sessile drop: input contact angle {theta_in:.0f} deg, measured {theta:.1f} +- "
          f"{np.std(angles):.1f} deg")
    _, x, _, fs = fr[-1]
    ax.scatter(x[:, 0] * 1e3, x[:, 1] * 1e3, s=2, c=fs, cmap="coolwarm")
    ax.set_aspect("equal")
    ax.set_title(f"input {theta_in:.0f} deg, measured {theta:.0f} deg")
    return theta


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", action="store_true")
    ap.add_argument("--out", default=os.path.join(SRC, "output", "st"))
    a = ap.parse_args()
    os.makedirs(IMG, exist_ok=True)
    d = lambda n: os.path.join(a.out, n)  # noqa: E731
    if a.run:
        for c in ("laplace_drop_2d", "laplace_drop_3d", "oscillating_drop_2d",
                  "oscillating_drop_3d", "square_drop_2d"):
            run(c, d(c))
        for th in (60, 120):
            run("sessile_drop_2d", d(f"sessile_drop_2d_{th}"), [f"scheme.contact_angle={th}"])
    laplace(d("laplace_drop_2d"), 2)
    laplace(d("laplace_drop_3d"), 3)
    oscillation(d("oscillating_drop_2d"), 2, 0.012)
    oscillation(d("oscillating_drop_3d"), 3, 0.010)
    square(d("square_drop_2d"))
    fig, axs = plt.subplots(1, 2, figsize=(9, 3))
    for ax, th in zip(axs, (60, 120)):
        contact_angle(d(f"sessile_drop_2d_{th}"), th, ax)
    fig.tight_layout()
    fig.savefig(os.path.join(IMG, "st_sessile_2d.png"), dpi=100)


if __name__ == "__main__":
    main()
