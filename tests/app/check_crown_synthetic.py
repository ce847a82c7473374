"""python/crown.py on a synthetic crown of known size (docs/milk_crown.md, "Crown measurements").

usage: check_crown_synthetic.py WORK_DIR

Builds, on the solver's Cartesian lattice (points (k + 1/2) l0), a pool below y_s, a drop
column (r < R, excluded by definition) and a cylindrical crown wall R_in <= r <= R_out from
y_s up to y_s + H_c, around an axis off the lattice's origin; writes it as an output
directory (particles.pvd, one VTU written by meshio, case_resolved.toml) and runs the
crown.py command line on it, then measure_frame on a quarter of the same particles.

Tolerances, from the lattice: the outermost lattice point of a sector lies within
sqrt(2)/2 l0 (half a cell's diagonal in x-z) inside R_out once the sector is wider than a
cell, so |r_b - R_out| <= l0; the top layer lies within l0 below y_s + H_c, so
0 <= H_c - h_c <= l0; the wall's lattice points span (R_out - R_in) less at most
2 * sqrt(2)/2 l0, so w is within [(R_out - R_in)/l0 + 1 - 1.5, (R_out - R_in)/l0 + 1].

A ring of drops fallen back on the film 7 l0 outside the wall, 3 l0 high, is in the base
band of every sector: the base radius must stay the wall's (the outermost run with at least half the particles of the largest).
With --base-band LO HI (units of D) the l0 band written out gives the same base radius, and
a band 5-9 l0 up the wall the same outer face within l0; a band above the crown, none.

Droplets (python/fluid_clusters.py, link 1.5 l0), placed 10 l0 above the pool outside the
wall where no other measure looks: a ball of lattice points, a single particle, a pair 1.2 l0
apart (one droplet), a pair 1.6 l0 apart (two), and a particle 1.4 l0 off the wall's outer
face (joined to the crown: not a droplet), and a patch of four fluid particles 1 l0 above
the wall layer beyond the pool's edge, 2.5 l0 from the pool (liquid on a wall: not a
droplet). Counts are exact: no distance is within 0.1 l0
of the link. Of the five only the ball has 2^3 particles or more: one resolved droplet.
"""
import os
import shutil
import subprocess
import sys

import meshio
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PYTHON = os.path.join(HERE, "..", "..", "python")
sys.path.insert(0, PYTHON)
import crown  # noqa: E402

L0 = 0.05
YS = 1.0                    # pool surface
AXIS = (0.013, -0.021)      # off the lattice origin
R = 0.6                     # drop radius (column excluded)
R_IN, R_OUT, H_C = 1.2, 1.4, 0.9


def lattice(lo, hi):
    ax = [np.arange(lo[d] + 0.5 * L0, hi[d], L0) for d in range(3)]
    g = np.meshgrid(*ax, indexing="ij")
    return np.stack([c.ravel() for c in g], axis=1)


def droplets():
    """The droplet particles and the number of droplets they make (module docstring)."""
    up = YS + 10 * L0
    ball = lattice((1.7, up, -0.2), (1.9, up + 0.2, 0.0))
    ball = ball[np.linalg.norm(ball - ball.mean(axis=0), axis=1) <= 0.1]
    single = np.array([[-1.8, up, 0.0]])
    near_pair = np.array([[0.0, up, 1.8], [0.0, up + 1.2 * L0, 1.8]])
    far_pair = np.array([[0.0, up, -1.8], [0.0, up + 1.6 * L0, -1.8]])
    return np.vstack([ball, single, near_pair, far_pair]), 5


def synthetic():
    pts = lattice((-2.0, YS - 0.2, -2.0), (2.0, YS + H_C, 2.0))
    r = np.hypot(pts[:, 0] - AXIS[0], pts[:, 2] - AXIS[1])
    pool = pts[:, 1] < YS
    column = (r < R) & (pts[:, 1] < YS + 2 * R)
    wall = (r >= R_IN) & (r <= R_OUT)
    # Drops fallen back on the film outside the crown: a ring 1.72 <= r <= 1.78 (7 l0 out),
    # 3 l0 high from the film, in every sector; joined to the pool, not droplets.
    fallen = (r >= 1.72) & (r <= 1.78) & (pts[:, 1] < YS + 3 * L0)
    fluid = pts[pool | column | wall | fallen]
    # A particle 1.4 l0 outside the outermost wall point on the +x side: part of the crown.
    face = fluid[(np.abs(fluid[:, 2] - 0.025) < 1e-9) & (np.abs(fluid[:, 1] - (YS + 10.5 * L0))
                                                          < 1e-9)]
    joined = face[np.argmax(face[:, 0])] + np.array([1.4 * L0, 0.0, 0.0])
    fluid = np.vstack([fluid, joined, droplets()[0]])
    walls = lattice((-2.2, YS - 0.3, -2.2), (2.2, YS - 0.2, 2.2))   # a wall layer below
    on_wall = np.array([[x, YS - 0.225 + L0, z] for x in (2.1, 2.15) for z in (0.0, 0.05)])
    fluid = np.vstack([fluid, on_wall])
    points = np.vstack([fluid, walls])
    kind = np.concatenate([np.zeros(len(fluid), np.int32), np.ones(len(walls), np.int32)])
    return points, kind


def write_run(d, points, kind):
    os.makedirs(d)
    vel = np.zeros_like(points)
    vel[:, 1] = -1.0
    meshio.write(os.path.join(d, "particles_000000.vtu"),
                 meshio.Mesh(points, [("vertex", np.arange(len(points)).reshape(-1, 1))],
                             point_data={"kind": kind, "velocity": vel}))
    with open(os.path.join(d, "particles.pvd"), "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n'
                '<DataSet timestep="0.25" group="" part="0" file="particles_000000.vtu"/>\n'
                '</Collection>\n</VTKFile>\n')
    with open(os.path.join(d, "case_resolved.toml"), "w") as f:
        f.write(f"[simulation]\nparticle_spacing = {L0}\nstart_time = 0.0\n\n"
                "[physics]\ngravity = [0.0, -9.81, 0.0]\n\n"
                f"[[geometry.fluid_box]]\nmin = [-2.0, {YS - 0.2}, -2.0]\nmax = [2.0, {YS}, 2.0]\n\n"
                f"[[geometry.fluid_sphere]]\ncenter = [{AXIS[0]}, {YS + R}, {AXIS[1]}]\n"
                f"radius = {R}\nvelocity = [0.0, -1.0, 0.0]\n")


def base_with_band(run, lo, hi):
    """The base radius crown.py's command line gives with --base-band LO HI (units of D)."""
    r = subprocess.run([sys.executable, os.path.join(PYTHON, "crown.py"), run,
                        "--base-band", str(lo), str(hi)], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("crown.py --base-band failed: " + r.stderr)
    rows = np.loadtxt(os.path.join(run, "crown.csv"), delimiter=",", skiprows=1, ndmin=2)
    return dict(zip(crown.COLUMNS, rows[0]))["base_radius"]


def check(name, m, failures):
    w_nom = (R_OUT - R_IN) / L0 + 1
    tests = [
        ("base radius", abs(m["base_radius"] - R_OUT) <= L0, m["base_radius"], R_OUT),
        ("crown height", 0 <= H_C - m["crown_height"] <= L0, m["crown_height"], H_C),
        ("rim radius", R_IN <= m["rim_radius"] <= R_OUT, m["rim_radius"], (R_IN, R_OUT)),
        ("wall thickness", w_nom - 1.5 <= m["wall_thickness"] <= w_nom, m["wall_thickness"],
         w_nom),
    ]
    for what, ok, got, want in tests:
        print(f"{name}: {what} = {got:.4f} (expected {want}) {'ok' if ok else 'FAIL'}")
        if not ok:
            failures.append(f"{name}: {what}")


def main():
    work = sys.argv[1]
    shutil.rmtree(work, ignore_errors=True)
    points, kind = synthetic()
    run = os.path.join(work, "run")
    write_run(run, points, kind)
    failures = []

    # The command line on the output directory, as a user runs it.
    r = subprocess.run([sys.executable, os.path.join(PYTHON, "crown.py"), run],
                       capture_output=True, text=True)
    print(r.stdout, r.stderr)
    if r.returncode != 0:
        sys.exit("crown.py failed")
    rows = np.loadtxt(os.path.join(run, "crown.csv"), delimiter=",", skiprows=1, ndmin=2)
    m = dict(zip(crown.COLUMNS, rows[0]))
    check("full (crown.py)", m, failures)
    if int(m["fluid_particles"]) != int((kind == 0).sum()):
        failures.append("fluid count")
    drop_points, drop_count = droplets()
    print(f"droplets = {int(m['droplets'])} of {int(m['droplet_particles'])} particles "
          f"(expected {drop_count} of {len(drop_points)})")
    if (int(m["droplets"]), int(m["droplet_particles"])) != (drop_count, len(drop_points)):
        failures.append("droplets")
    if int(m["resolved_droplets"]) != 1:
        failures.append(f"resolved droplets {int(m['resolved_droplets'])}, expected 1")

    # A quarter of the same crown (x >= x_c, z >= z_c): the same measures from its sectors.
    q = (points[:, 0] >= AXIS[0]) & (points[:, 2] >= AXIS[1])
    mq = crown.measure_frame(points[q], kind[q], AXIS, YS, L0, R)
    check("quarter", mq, failures)

    # --base-band in units of D: the l0 band written out gives the same base; a band up the
    # wall, 5-9 l0 above the film (above the fallen drops), finds the same outer face; a band
    # above the crown's top holds no particle: no base radius (NaN).
    D = 2 * R
    for lo, hi, want in [(1, 3, "the default band's"), (5, 9, "the wall's face"),
                         (20, 24, "none")]:
        rb = base_with_band(run, lo * L0 / D, hi * L0 / D)
        if want == "none":
            ok = np.isnan(rb)
        else:
            ok = abs(rb - R_OUT) <= L0 and (lo > 1 or rb == m["base_radius"])
        print(f"--base-band {lo}-{hi} l0: base radius = {rb:.4f} (expected {want}) "
              f"{'ok' if ok else 'FAIL'}")
        if not ok:
            failures.append(f"--base-band {lo}-{hi} l0")
    if failures:
        sys.exit("FAILED: " + ", ".join(failures))
    print("all crown measures within the lattice tolerances")


if __name__ == "__main__":
    main()
