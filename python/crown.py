"""Crown measurements of a drop-impact run: crown height, rim radius, base radius and crown
wall thickness against time after impact, as CSV, a printed table, fits and a plot.

usage: /usr/bin/python3 python/crown.py RUN_DIR [RUN_DIR ...] [--labels A B ...]
           [--t-impact T] [--surface Y] [--axis X Z] [--radius R] [--sectors N]
           [--plot OUT.png] [--fit TMIN TMAX] [--lab-plot OUT.png] [--droplet-plot OUT.png]
           [--base-band LO HI]

RUN_DIR is any output directory of `mps run` (particles.pvd, the VTU frames with the `kind`
field, case_resolved.toml). Every quantity the case does not give can be passed instead.
Definitions (y vertical; docs/milk_crown.md "Crown measurements" has the same list):
- surface y_s: the undisturbed pool (film) surface = the highest top of the fluid boxes of
  case_resolved.toml (override: --surface);
- impact axis: the vertical line x = x_c, z = z_c through the centre of the case's first
  fluid_sphere (override: --axis X Z); drop radius R and D = 2 R from that sphere (--radius);
- impact time t_i: when the drop's lowest point reaches y_s in free fall from the first
  frame's drop state: centroid height minus R, mean vertical velocity, the case's gravity
  (override: --t-impact); impact speed V = the sphere's speed + g (t_i - start_time);
- crown particles: fluid with y > y_s + l0 at horizontal distance r > R from the axis (the
  drop's own column is excluded: a metre-scale drop takes D/V = 0.36 s to sink);
- crown height h_c = max (y - y_s) over the crown particles (detached drops included);
- azimuthal sectors: N equal sectors around the axis; a sector counts for a measure when it
  has the particles that measure needs (so a quarter domain uses its own N/4 sectors);
- rim radius r_rim: the median over sectors of the mean r of the sector's 3 highest crown
  particles (sectors with >= 3 crown particles);
- base radius r_b: the median over sectors of the outer foot of the crown wall: of the
  sector's fluid particles with l0 < y - y_s < 3 l0 (the base band; with --base-band LO HI,
  LO D < y - y_s < HI D instead, a band that does not shrink with l0) at r > R, split into
  radial runs
  where two successive radii are more than 2 l0 apart, the largest r of the outermost run
  with at least half the particles of the largest run (so that drops fallen back on the film
  outside the crown, a smaller run further out, are not the base);
- wall thickness w (in particles): in each sector, the crown particles with y - y_s in
  [2 l0, 4 l0] (just above the base band) and r from 6 l0 inside to 2 l0 outside r_b;
  w = (max r - min r) / l0 + 1 of those; the median over sectors;
- fluid particles: the count of kind 0 in the frame (with the constant particle volume l0^D
  this is the fluid volume in units of l0^D);
- droplets: the fluid clusters other than the largest one (the pool with its crown) that
  touch no wall particle, two fluid particles being in one cluster when a chain of particles
  closer than 1.5 l0 joins them, a cluster touching a wall when one of its particles is
  closer than 1.5 l0 to a wall or dummy particle (python/fluid_clusters.py: liquid left on
  a wall is not a droplet); before impact the drop itself is one; droplet particles:
  the fluid particles in them; resolved droplets: those of at least 2^d particles (d the
  dimension: a droplet two particles across; a smaller one is spray of single particles,
  below what the method resolves as a body of liquid). In a symmetry-plane run these count
  the computed part only.
Writes RUN_DIR/crown.csv. With --fit TMIN TMAX, over TMIN <= t* = (t - t_i) V / D <= TMAX:
r_b/D = C sqrt(t*) (one parameter, least squares), and r_b/D = C (t* - t0*)^n (three
parameters, scipy curve_fit). --lab-plot draws r_b/D against t* with the Yarin & Weiss (1995)
law (2 / (3 H))^(1/4) sqrt(t*) (H = film depth / D) and the measured band 1.0 <= C <= 1.3.
--droplet-plot draws the droplets and their particles against t* (splash or not).
"""
import argparse
import os
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fluid_clusters  # noqa: E402
import mps_post  # noqa: E402

COLUMNS = ("time", "time_after_impact", "rim_radius", "base_radius", "crown_height",
           "wall_thickness", "crown_particles", "sectors", "fluid_particles", "droplets",
           "droplet_particles", "resolved_droplets")
DROPLET_LINK = 1.5   # l0: links lattice neighbours (1, sqrt(2) l0), not across an empty site


BASE_GAP = 2.0       # l0: a radial gap wider than this separates two runs of the base band


def base_foot(radii, gap):
    """The largest radius of the outermost run with at least half the members of the largest
    run, radii split into runs where two successive sorted radii are more than gap apart."""
    rs = np.sort(radii)
    cuts = np.flatnonzero(np.diff(rs) > gap) + 1
    runs = np.split(rs, cuts)
    most = max(len(r) for r in runs)
    return float([r for r in runs if 2 * len(r) >= most][-1][-1])


def measure_frame(points, kind, axis, surface, l0, R, sectors=36, min_droplet=8,
                  base_band=None):
    """The crown measures of one frame (module docstring): dict of crown_height, rim_radius,
    base_radius, wall_thickness (particles), crown_particles, sectors (with a rim),
    fluid_particles, droplets, droplet_particles, resolved_droplets (of >= min_droplet
    particles). Radii are NaN where no sector qualifies. base_band: (lo, hi) heights above
    y_s in metres of the base band; None: (l0, 3 l0)."""
    band_lo, band_hi = base_band if base_band is not None else (l0, 3 * l0)
    points, kind = np.asarray(points), np.asarray(kind)
    p = points[kind == mps_post.FLUID]
    x, y, z = p[:, 0] - axis[0], p[:, 1] - surface, p[:, 2] - axis[1]
    r = np.hypot(x, z)
    crown = (y > l0) & (r > R)
    h = float(y[crown].max()) if crown.any() else 0.0
    phi = np.floor((np.arctan2(z, x) + np.pi) / (2 * np.pi) * sectors).astype(int) % sectors
    rim, base, wall = [], [], []
    for s in range(sectors):
        m = crown & (phi == s)
        if m.sum() >= 3:
            top = np.argsort(y[m])[-3:]
            rim.append(r[m][top].mean())
        b = (phi == s) & (r > R) & (y > band_lo) & (y < band_hi)
        if not b.any():
            continue
        rb = base_foot(r[b], BASE_GAP * l0)
        base.append(rb)
        w = m & (y >= 2 * l0) & (y <= 4 * l0) & (r > rb - 6 * l0) & (r <= rb + 2 * l0)
        if w.any():
            wall.append((r[w].max() - r[w].min()) / l0 + 1)
    med = lambda v: float(np.median(v)) if v else float("nan")  # noqa: E731
    drops = fluid_clusters.detached(p, DROPLET_LINK * l0, walls=points[kind != mps_post.FLUID])
    return dict(crown_height=h, rim_radius=med(rim), base_radius=med(base),
                wall_thickness=med(wall), crown_particles=int(crown.sum()), sectors=len(rim),
                fluid_particles=int(len(p)), droplets=len(drops),
                droplet_particles=int(drops.sum()),
                resolved_droplets=int((drops >= min_droplet).sum()))


def case_of(run):
    path = os.path.join(run, "case_resolved.toml")
    if not os.path.exists(path):
        return {}
    with open(path, "rb") as f:
        return tomllib.load(f)


def geometry(run, surface=None, axis=None, radius=None):
    """surface, axis, R, l0, g, the sphere's vertical speed, start time and the film depth,
    from case_resolved.toml unless given."""
    case = case_of(run)
    sim = case.get("simulation", {})
    geo = case.get("geometry", {})
    sphere = (geo.get("fluid_sphere") or [{}])[0]
    boxes = geo.get("fluid_box") or []
    if surface is None:
        if not boxes:
            sys.exit(f"{run}: no fluid_box in case_resolved.toml: pass --surface")
        surface = max(b["max"][1] for b in boxes)
    if axis is None:
        if "center" not in sphere:
            sys.exit(f"{run}: no fluid_sphere in case_resolved.toml: pass --axis X Z")
        axis = (sphere["center"][0], sphere["center"][2])
    if radius is None:
        if "radius" not in sphere:
            sys.exit(f"{run}: no fluid_sphere in case_resolved.toml: pass --radius")
        radius = sphere["radius"]
    if "particle_spacing" not in sim:
        sys.exit(f"{run}: no simulation.particle_spacing in case_resolved.toml")
    depth = max(b["max"][1] - b["min"][1] for b in boxes) if boxes else float("nan")
    return dict(surface=surface, axis=axis, R=radius, l0=sim["particle_spacing"],
                dim=sim.get("dimension", 3),
                g=-case.get("physics", {}).get("gravity", [0, -9.81, 0])[1],
                v0=-sphere.get("velocity", [0, 0, 0])[1], start=sim.get("start_time", 0.0),
                depth=depth)


def impact_time(first, t0, geo):
    """Free fall of the drop (fluid above y_s + l0/2) from the first frame's state."""
    fl = first["kind"] == mps_post.FLUID
    drop = fl & (first["points"][:, 1] > geo["surface"] + 0.5 * geo["l0"])
    yb = first["points"][drop, 1].mean() - geo["R"] - geo["surface"]
    v = -first["velocity"][drop, 1].mean()
    g = geo["g"]
    return t0 + (-v + np.sqrt(v * v + 2 * g * max(yb, 0.0))) / g


def measure(run, t_impact=None, surface=None, sectors=36, axis=None, radius=None,
            base_band=None):
    """base_band: (LO, HI) in units of D (--base-band), or None (the l0 band)."""
    geo = geometry(run, surface, axis, radius)
    band = None if base_band is None else (base_band[0] * 2 * geo["R"],
                                           base_band[1] * 2 * geo["R"])
    frames = mps_post.frames(run)
    if t_impact is None:
        t_impact = impact_time(mps_post.read_frame(frames[0][1]), frames[0][0], geo)
    V = geo["v0"] + geo["g"] * max(0.0, t_impact - geo["start"])
    rows = []
    for t, path in frames:
        f = mps_post.read_frame(path)
        m = measure_frame(f["points"], f["kind"], geo["axis"], geo["surface"], geo["l0"],
                          geo["R"], sectors, min_droplet=2 ** geo["dim"], base_band=band)
        rows.append([t, t - t_impact] + [m[c] for c in COLUMNS[2:]])
    rows = np.array(rows, dtype=float)
    np.savetxt(os.path.join(run, "crown.csv"), rows, delimiter=",", header=",".join(COLUMNS),
               comments="", fmt="%.6g")
    return rows, dict(geo, t_impact=t_impact, V=V, D=2 * geo["R"], H=geo["depth"] / (2 * geo["R"]))


def fit(rows, info, tmin, tmax):
    """Fits of r_b/D against t* over [tmin, tmax] (module docstring); None if < 4 frames."""
    D, V = info["D"], info["V"]
    ts = rows[:, 1] * V / D
    rd = rows[:, 3] / D
    m = (ts >= tmin) & (ts <= tmax) & np.isfinite(rd)
    if m.sum() < 4:
        return None
    C = float(np.sum(rd[m] * np.sqrt(ts[m])) / np.sum(ts[m]))
    out = dict(C_sqrt=C, points=int(m.sum()), tmin=tmin, tmax=tmax)
    from scipy.optimize import curve_fit

    def law(t, c, t0, n):
        return c * np.clip(t - t0, 1e-12, None) ** n

    try:
        (c, t0, n), cov = curve_fit(law, ts[m], rd[m], p0=(C, 0.0, 0.5),
                                    bounds=([0.01, -5.0, 0.05], [10.0, 0.99 * ts[m].min(), 2.0]))
        err = np.sqrt(np.diag(cov))
        out.update(C=float(c), t0=float(t0), n=float(n), C_err=float(err[0]),
                   t0_err=float(err[1]), n_err=float(err[2]))
    except RuntimeError:
        pass
    return out


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save(fig, out):
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"plot: {out}")


def lab_plot(results, out):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    tmax = 0.0
    for label, rows, info in results:
        ts = rows[:, 1] * info["V"] / info["D"]
        m = ts >= 0
        tmax = max(tmax, ts[m].max())
        ax.plot(ts[m], rows[m, 3] / info["D"], "o", ms=3, label=label)
    tt = np.linspace(0, tmax, 200)
    ax.fill_between(tt, 1.0 * np.sqrt(tt), 1.3 * np.sqrt(tt), color="0.85",
                    label="measured band 1.0-1.3 sqrt(t*)")
    H = results[0][2]["H"]
    if np.isfinite(H):
        ax.plot(tt, (2 / (3 * H)) ** 0.25 * np.sqrt(tt), "k--",
                label=f"Yarin & Weiss (2/3H)^(1/4) sqrt(t*), H = {H:.2f}")
    ax.set_xlabel("t* = (t - t_impact) V / D")
    ax.set_ylabel("crown base radius r_b / D")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out)


def droplet_plot(results, out):
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, rows, info in results:
        ts = rows[:, 1] * info["V"] / info["D"]
        m = ts >= 0
        l, = ax[0].plot(ts[m], rows[m, 9], "o-", ms=3, label=f"{label}: all")
        ax[0].plot(ts[m], rows[m, 11], "s--", ms=3, color=l.get_color(),
                   label=f"{label}: resolved (>= 2^d particles)")
        ax[1].plot(ts[m], rows[m, 10], "o-", ms=3, label=label)
    ax[0].set_ylabel("detached droplets (fluid clusters)")
    ax[1].set_ylabel("fluid particles in detached droplets")
    for x in ax:
        x.set_yscale("symlog", linthresh=1)
        x.set_xlabel("t* = (t - t_impact) V / D")
        x.grid(alpha=0.3)
        x.legend(fontsize=7)
    save(fig, out)


def time_plot(results, out):
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, rows, info in results:
        m = rows[:, 1] >= -1e-9
        l, = ax[0].plot(rows[m, 1], rows[m, 2], "o-", ms=3, label=f"{label}: rim")
        ax[0].plot(rows[m, 1], rows[m, 3], "s--", ms=3, color=l.get_color(),
                   label=f"{label}: base")
        ax[1].plot(rows[m, 1], rows[m, 4], "o-", ms=3, label=label)
    ax[0].set_xlabel("time after impact (s)")
    ax[0].set_ylabel("crown radius (m)")
    ax[1].set_xlabel("time after impact (s)")
    ax[1].set_ylabel("crown height above the surface (m)")
    for x in ax:
        x.grid(alpha=0.3)
        x.legend(fontsize=8)
    save(fig, out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--labels", nargs="*")
    ap.add_argument("--t-impact", type=float)
    ap.add_argument("--surface", type=float)
    ap.add_argument("--axis", nargs=2, type=float, metavar=("X", "Z"))
    ap.add_argument("--radius", type=float)
    ap.add_argument("--sectors", type=int, default=36)
    ap.add_argument("--plot")
    ap.add_argument("--lab-plot")
    ap.add_argument("--droplet-plot")
    ap.add_argument("--fit", nargs=2, type=float, metavar=("TMIN", "TMAX"))
    ap.add_argument("--base-band", nargs=2, type=float, metavar=("LO", "HI"),
                    help="the base band's heights above the film in units of D "
                         "(default: l0 to 3 l0)")
    a = ap.parse_args()
    labels = a.labels or [os.path.basename(os.path.normpath(r)) for r in a.runs]
    results = []
    for run, label in zip(a.runs, labels):
        rows, info = measure(run, a.t_impact, a.surface, a.sectors, a.axis, a.radius,
                             a.base_band)
        results.append((label, rows, info))
        print(f"{label}: t_impact = {info['t_impact']:.6g} s, V = {info['V']:.4g} m/s, "
              f"D = {info['D']:.4g} m, l0 = {info['l0']:.4g} m -> {run}/crown.csv")
        for r in rows:
            if r[1] >= -1e-9:
                print(f"  t - t_i = {r[1]:9.5g} s (t* = {r[1] * info['V'] / info['D']:6.3f}): "
                      f"rim r = {r[2]:.4g}, base r = {r[3]:.4g}, height = {r[4]:.4g} m, "
                      f"wall = {r[5]:.3g} particles ({int(r[6])} crown, {int(r[8])} fluid), "
                      f"{int(r[9])} droplets of {int(r[10])} particles, "
                      f"{int(r[11])} resolved")
        if a.fit:
            fr = fit(rows, info, *a.fit)
            if fr:
                line = (f"  fit over t* in [{fr['tmin']}, {fr['tmax']}] ({fr['points']} frames): "
                        f"r_b/D = {fr['C_sqrt']:.3f} sqrt(t*)")
                if "n" in fr:
                    line += (f"; r_b/D = C (t* - t0*)^n: C = {fr['C']:.3f} +- {fr['C_err']:.3f}, "
                             f"t0* = {fr['t0']:.3f} +- {fr['t0_err']:.3f}, "
                             f"n = {fr['n']:.3f} +- {fr['n_err']:.3f}")
                print(line)
                info["fit"] = fr
    if a.plot:
        time_plot(results, a.plot)
    if a.lab_plot:
        lab_plot(results, a.lab_plot)
    if a.droplet_plot:
        droplet_plot(results, a.droplet_plot)


if __name__ == "__main__":
    main()
