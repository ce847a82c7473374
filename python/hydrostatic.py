"""Hydrostatic-tank analysis shared by the validation and parameter-study scripts."""
import numpy as np

import mps_post


def resolved_value(run_dir, key):
    """A scalar from case_resolved.toml (first occurrence of `key = value`)."""
    with open(f"{run_dir}/case_resolved.toml") as f:
        for line in f:
            s = line.split("#")[0].strip()
            if s.startswith(key + " ") or s.startswith(key + "="):
                return float(s.split("=")[1])
    raise KeyError(key)


def profile(run_dir, t_from, rho=None, g=9.81):
    """Time-averaged pressure against depth over the frames with t >= t_from.

    Depth is measured from the mean height of the top row's surface particles
    (the Dirichlet p = 0 particles) in each frame, binned by rows of height l0. Returns a dict with arrays
    depth, p_mean, p_theory (rho g depth), scatter (mean over frames of the
    standard deviation of p within a row), the number of fluid particles per
    frame and the bottom-row mean pressure of each frame (a pressure probe).
    """
    l0 = resolved_value(run_dir, "particle_spacing")
    rho = rho or resolved_value(run_dir, "density")
    sums, counts, scatter, fluid_counts, bottom = {}, {}, {}, [], []
    for t, path in mps_post.frames(run_dir):
        if t < t_from:
            continue
        d = mps_post.read_frame(path)
        fluid = d["kind"] == mps_post.FLUID
        y = d["points"][fluid, 1]
        p = d["pressure"][fluid]
        fluid_counts.append(int(fluid.sum()))
        # The free surface is the mean height of the surface particles of the
        # top layer (the highest particle alone is biased up by the surface's
        # roughness, which would shift every depth by a fraction of l0).
        surf = (d["free_surface"][fluid] == 1) & (y > y.max() - 1.5 * l0)
        depth = (y[surf].mean() if surf.any() else y.max()) - y
        row = np.floor(depth / l0 + 0.5).astype(int)
        # pressure probe: the mean over the bottom row of fluid particles
        bottom.append(p[y < y.min() + 0.5 * l0].mean())
        for r in np.unique(row):
            sel = row == r
            sums[r] = sums.get(r, 0.0) + p[sel].sum()
            counts[r] = counts.get(r, 0) + int(sel.sum())
            scatter.setdefault(r, []).append(p[sel].std())
    rows = sorted(counts)
    depth = np.array([r * l0 for r in rows])
    p_mean = np.array([sums[r] / counts[r] for r in rows])
    return {
        "l0": l0,
        "depth": depth,
        "p_mean": p_mean,
        "p_theory": rho * g * depth,
        "scatter": np.array([np.mean(scatter[r]) for r in rows]),
        "fluid_counts": np.array(fluid_counts),
        "bottom_probe": np.array(bottom),
    }


def max_relative_error(prof, min_depth_l0=3.0):
    sel = prof["depth"] > min_depth_l0 * prof["l0"] * (1 + 1e-9)
    return float(np.max(np.abs(prof["p_mean"][sel] - prof["p_theory"][sel]) / prof["p_theory"][sel]))


def probe_oscillation(prof):
    """Standard deviation over the frames of the bottom-row mean pressure, / its mean."""
    b = prof["bottom_probe"]
    return float(b.std() / b.mean())


def relative_scatter(prof, min_depth_l0=3.0):
    """Mean over rows deeper than min_depth of (std of p in the row) / (rho g depth)."""
    sel = prof["depth"] > min_depth_l0 * prof["l0"] * (1 + 1e-9)
    return float(np.mean(prof["scatter"][sel] / prof["p_theory"][sel]))
