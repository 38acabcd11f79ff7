#!/usr/bin/env python3
"""Free-surface detection against the geometric boundary (bench/validation/freeSurface.sh).

    etc/python bench/validation/freeSurface.py [FOLDER]     (default $VAL_WORK/freeSurface)

Prints a markdown table; the flags are the `freeSurface` dataset that freeSurfaceExtract wrote
into the last time folder of each case.
- Tanks: the reference surface layer is, per column of width dx (x, and z in 3D), the fluid
  particles less than dx/2 below the column's highest one. "Inside" flags are the others, with
  their depth below the column top in dx.
- Drops: the reference is the outer shell of the initial lattice (a particle with fewer than 2D
  lattice neighbours at distance dx at t = 0), followed by particle id; an inside flag is given
  its ring number (the shell is ring 1, its lattice neighbours ring 2, ...). With shifting the
  particles move relative to the material, so the rings are approximate there. The depth columns
  use the depth below the column top (tanks) or below the initial circle / sphere, (R - |r0|)/dx
  (drops): the deepest flagged particle and the shallowest unflagged one.
"""
import os
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree

HERE = os.path.dirname(os.path.abspath(__file__))
WORK = os.environ.get("VAL_WORK", os.path.join(HERE, "runs"))


def times(case):
    ts = [d for d in os.listdir(case) if d.replace(".", "", 1).isdigit() and os.path.isfile(os.path.join(case, d, "particles.h5"))]
    return sorted(ts, key=float)


def load(case, t):
    with h5py.File(os.path.join(case, t, "particles.h5"), "r") as f:
        fluid = f["kind"][:] == 0
        out = {k: f[k][:][fluid] for k in ("id", "position") if k in f}
        out["flag"] = f["freeSurface"][:][fluid] > 0.5 if "freeSurface" in f else None
    return out


def spacing(case, t):
    """dx of the state (the particles.h5 attribute: -set overrides are not in the dictionary)."""
    with h5py.File(os.path.join(case, t, "particles.h5"), "r") as f:
        return float(f.attrs["dx"])


def tank(case, dx, s):
    x = s["position"]
    dim = x.shape[1]
    up = 1
    lateral = [a for a in range(dim) if a != up]
    keys = [tuple(k) for k in np.floor(x[:, lateral] / dx).astype(int)]
    top = {}
    for k, y in zip(keys, x[:, up]):
        top[k] = max(top.get(k, -1e30), y)
    depth = np.array([(top[k] - y) / dx for k, y in zip(keys, x[:, up])])
    ref = depth < 0.5
    return ref, depth


def drop(case, dx, s0, s):
    x0 = s0["position"]
    dim = x0.shape[1]
    tree = cKDTree(x0)
    pairs = tree.query_pairs(1.01 * dx, output_type="ndarray")
    count = np.bincount(pairs.ravel(), minlength=len(x0))
    ring = np.where(count < 2 * dim, 1, 0)
    adjacency = [[] for _ in range(len(x0))]
    for a, b in pairs:
        adjacency[a].append(b)
        adjacency[b].append(a)
    frontier = list(np.nonzero(ring == 1)[0])
    level = 1
    while frontier:
        level += 1
        nxt = []
        for a in frontier:
            for b in adjacency[a]:
                if ring[b] == 0:
                    ring[b] = level
                    nxt.append(b)
        frontier = nxt
    byId = dict(zip(s0["id"], ring))
    r = np.array([byId[i] for i in s["id"]])
    # depth below the initial circle / sphere: (R - |r0|) / dx, R the largest |r0| (the centre is 0)
    radius = np.linalg.norm(x0, axis=1)
    depthById = dict(zip(s0["id"], (radius.max() - radius) / dx))
    return r == 1, r, np.array([depthById[i] for i in s["id"]])


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(WORK, "freeSurface")
    rows = []
    for name in sorted(os.listdir(folder)):
        case = os.path.join(folder, name)
        ts = times(case) if os.path.isdir(case) else []
        if len(ts) < 2:
            continue
        dx = spacing(case, ts[-1])
        s = load(case, ts[-1])
        if s["flag"] is None:
            rows.append([name, ts[-1], "no flags (freeSurfaceExtract not run)"] + [""] * 7)
            continue
        if name.startswith("tank"):
            ref, depth = tank(case, dx, s)
            where = lambda m: "%.2f dx deep" % depth[m].max() if m.any() else "-"
        else:
            ref, ring, depth = drop(case, dx, load(case, ts[0]), s)
            where = lambda m: "ring %d" % ring[m].max() if m.any() else "-"
        flag = s["flag"]
        found = flag & ref
        inside = flag & ~ref
        rows.append([name, ts[-1], str(len(flag)), str(ref.sum()), "%d (%.1f %%)" % (found.sum(), 100.0 * found.sum() / max(ref.sum(), 1)),
                     str((ref & ~flag).sum()), str(inside.sum()), where(inside),
                     "%.2f" % depth[flag].max() if flag.any() else "-",
                     "%.2f" % depth[~flag].min() if (~flag).any() else "-"])
    head = ["case", "time", "fluid particles", "reference surface particles", "found", "missed", "flagged inside",
            "deepest inside flag", "deepest flag [dx]", "shallowest unflagged [dx]"]
    print("| " + " | ".join(head) + " |")
    print("| " + " | ".join("---" for _ in head) + " |")
    for r in rows:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    main()
