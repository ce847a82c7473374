#!/usr/bin/python3
"""Reads an mps output file with independent readers and prints a JSON summary
that the C++ tests compare against what they wrote.

    read_vtu.py FILE.vtu OUT.json   # meshio: points, point arrays, cells, field data
    read_vtu.py --pvd FILE.pvd OUT.json   # xml.etree: the DataSet entries

Run with Debian's /usr/bin/python3, which has python3-meshio and numpy.
"""
import json
import sys


def read_vtu(path):
    import meshio
    import numpy as np

    mesh = meshio.read(path)
    cells = {}
    for block in mesh.cells:
        cells[block.type] = cells.get(block.type, 0) + len(block.data)
        if block.type == "vertex":
            # one vertex cell per particle, in order
            assert np.array_equal(block.data[:, 0], np.arange(len(block.data))), "connectivity"
    return {
        "num_points": int(mesh.points.shape[0]),
        "point_components": int(mesh.points.shape[1]),
        "points": mesh.points.tolist(),
        "point_data": {k: np.asarray(v).tolist() for k, v in mesh.point_data.items()},
        "point_dtypes": {k: str(np.asarray(v).dtype) for k, v in mesh.point_data.items()},
        "cells": cells,
        "field_data": {k: np.asarray(v).ravel().tolist() for k, v in mesh.field_data.items()},
    }


def read_pvd(path):
    import xml.etree.ElementTree as ET

    root = ET.parse(path).getroot()
    assert root.tag == "VTKFile" and root.get("type") == "Collection", root.tag
    return {
        "entries": [
            {"timestep": float(d.get("timestep")), "file": d.get("file")}
            for d in root.iter("DataSet")
        ]
    }


def main(argv):
    if len(argv) == 4 and argv[1] == "--pvd":
        summary, out = read_pvd(argv[2]), argv[3]
    elif len(argv) == 3:
        summary, out = read_vtu(argv[1]), argv[2]
    else:
        print(__doc__, file=sys.stderr)
        return 2
    with open(out, "w") as f:
        json.dump(summary, f)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
