#!/usr/bin/python3
"""The figures of python/pressure_noise_gates.py on an output of the open MPS
code MPS-Basic (334886f; its vtu/ directory), for issue #17's comparison.

    /usr/bin/python3 python/peer_pressure_noise.py OUT/vtu --width A [--gravity G]
        [--from T0] [--to T1] [--wall-offset D] [--json FILE]

MPS-Basic writes per particle its type (0 ghost, 1 fluid, 2 wall, 3 dummy),
the pressure after its clamp of negative solutions, and the boundary
condition (3 = inner, the PPE's unknowns; 1 = free surface). The frames are
mapped onto the fields python/pressure_noise.py reads (kind, free_surface,
pressure, points, id: MPS-Basic keeps the particle order) and measured by
the same function, over T0 <= T <= T1 (T = t sqrt(2 g / A)), with the
bottom-corner box A/2 x A/2 measured from the wall's face.

--wall-offset D: the distance from the first fluid particle to the wall's
face, in m (MPS-Basic's generator puts the first fluid particle one l0 from
the first wall particle, so the face is l0/2 before it: D = l0/2; 0 puts
the box's corner at the first particle, as a box from x = 0 does).
"""
import argparse
import glob
import math
import os
import sys

import meshio
import numpy as np

import mps_post
import pressure_noise

PEER_FLUID, PEER_WALL, PEER_DUMMY = 1, 2, 3
PEER_INNER = 3


def peer_frame(path, offset):
    m = meshio.read(path)
    kind_peer = np.asarray(m.point_data["Particle Type"]).ravel()
    kind = np.full(kind_peer.shape, mps_post.DUMMY)
    kind[kind_peer == PEER_FLUID] = mps_post.FLUID
    kind[kind_peer == PEER_WALL] = mps_post.WALL
    bc = np.asarray(m.point_data["Boundary Condition"]).ravel()
    pts = np.array(m.points, dtype=float)
    pts[:, :2] += offset   # the wall's face at the origin
    return float(np.asarray(m.field_data["Time"]).ravel()[0]), {
        "kind": kind,
        "free_surface": (bc != PEER_INNER).astype(int),
        "pressure": np.asarray(m.point_data["Pressure"]).ravel(),
        "points": pts,
        "id": np.arange(len(kind)),
    }


def load(vtu_dir, t0, t1, offset):
    out = []
    for path in sorted(glob.glob(os.path.join(vtu_dir, "output_*.vtu"))):
        t, f = peer_frame(path, offset)
        if t0 - 1e-9 <= t <= t1 + 1e-9:
            out.append((t, f))
    return sorted(out, key=lambda x: x[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("vtu_dir")
    ap.add_argument("--width", type=float, required=True, help="column width a (m)")
    ap.add_argument("--gravity", type=float, default=9.8)
    ap.add_argument("--density", type=float, default=1000.0)
    ap.add_argument("--from", dest="T0", type=float, default=1.24)
    ap.add_argument("--to", dest="T1", type=float, default=1.5)
    ap.add_argument("--wall-offset", type=float, default=0.0)
    ap.add_argument("--json")
    a = ap.parse_args()
    scale = math.sqrt(2 * a.gravity / a.width)
    frames = load(a.vtu_dir, a.T0 / scale, a.T1 / scale, a.wall_offset)
    if len(frames) < 3:
        sys.exit(f"peer_pressure_noise.py: {a.vtu_dir}: fewer than 3 frames in the window")
    r = pressure_noise.measure(frames, a.density, a.gravity, 2 * a.width,
                               (a.width / 2, a.width / 2))
    dts = np.diff([t for t, _ in frames])
    r["mean_frame_interval"] = float(dts.mean())
    pressure_noise.report(r, a.json)


if __name__ == "__main__":
    main()
