"""Connected fluid clusters of a particle frame: which particles belong to one body of liquid.

Two fluid particles are linked when they are closer than `link` (default 1.5 l0: the nearest
and the face-diagonal neighbours of a lattice, 1 and sqrt(2) l0, are linked; a particle one
empty lattice site away, 2 l0, is not). A cluster is a connected component of that graph.
The largest cluster of a drop-impact frame is the pool with its crown; every other cluster
that no wall particle touches (none closer than `link` to one of its particles) is a detached
body of liquid in the air: a drop before impact, a splashed droplet after it. A cluster that
touches a wall is liquid left on the wall (a piece of the film cut off by a dry patch).

numpy only: a uniform grid of cells of size `link` finds the candidate pairs, and a
pointer-jumping union of the pairs labels the components (Shiloach & Vishkin 1982).
"""
import itertools

import numpy as np


def linked_pairs(points, link):
    """Arrays (i, j), i != j, of every pair of points closer than link (both orders)."""
    p = np.asarray(points, dtype=float)
    n, dim = p.shape
    if n == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    cell = np.floor((p - p.min(axis=0)) / link).astype(np.int64) + 1   # a margin of one cell
    extent = cell.max(axis=0) + 2
    stride = np.cumprod(np.concatenate(([1], extent[:-1])))
    key = cell @ stride
    order = np.argsort(key, kind="stable")
    cells, first, count = np.unique(key[order], return_index=True, return_counts=True)
    link2 = link * link
    everyone = np.arange(n)
    out_i, out_j = [], []
    for offset in itertools.product((-1, 0, 1), repeat=dim):
        near = key + np.asarray(offset) @ stride
        at = np.minimum(np.searchsorted(cells, near), len(cells) - 1)
        found = cells[at] == near
        start, size = first[at], np.where(found, count[at], 0)
        for k in range(int(size.max())):
            sel = k < size
            i = everyone[sel]
            j = order[start[sel] + k]
            d = p[i] - p[j]
            close = (np.einsum("ij,ij->i", d, d) < link2) & (i != j)
            out_i.append(i[close])
            out_j.append(j[close])
    return np.concatenate(out_i), np.concatenate(out_j)


def cluster_labels(n, i, j):
    """Component label (its smallest member's index) of each of n nodes joined by edges (i, j)."""
    parent = np.arange(n)
    while True:
        ri, rj = parent[i], parent[j]
        differ = ri != rj
        if not differ.any():
            return parent
        lo, hi = np.minimum(ri, rj)[differ], np.maximum(ri, rj)[differ]
        np.minimum.at(parent, hi, lo)             # hook each larger root under a smaller one
        while True:                               # jump pointers to the roots
            up = parent[parent]
            if np.array_equal(up, parent):
                break
            parent = up


def clusters(points, link):
    """(labels, sizes): the component label of every point and the size of each label's
    component (sizes[label] for label in labels)."""
    n = len(points)
    labels = cluster_labels(n, *linked_pairs(points, link))
    sizes = np.bincount(labels, minlength=n)
    return labels, sizes


def touching(points, others, link):
    """Boolean per point: closer than link to one of others."""
    n = len(points)
    if n == 0 or len(others) == 0:
        return np.zeros(n, bool)
    i, j = linked_pairs(np.vstack([points, others]), link)
    hit = np.zeros(n, bool)
    hit[i[(i < n) & (j >= n)]] = True
    return hit


def detached(points, link, walls=None):
    """Sizes (particle counts, largest first) of every cluster but the largest that touches
    none of walls (module docstring)."""
    if len(points) == 0:
        return np.zeros(0, np.int64)
    labels, sizes = clusters(points, link)
    roots = np.unique(labels)
    largest = roots[np.argmax(sizes[roots])]
    keep = roots[roots != largest]
    if walls is not None and len(walls):
        wet = np.unique(labels[touching(points, walls, link)])
        keep = np.setdiff1d(keep, wet)
    return np.sort(sizes[keep])[::-1]
