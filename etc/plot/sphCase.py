"""Reading sphFoam case output from Python: time folders, particle files, function-object .dat files."""
import os

import numpy as np


def time_folders(case):
    """Numeric sub-folders of a case holding particles.h5, sorted by time: [(time, path)]."""
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        path = os.path.join(case, name)
        if os.path.isfile(os.path.join(path, "particles.h5")):
            out.append((t, path))
    return sorted(out)


def read_particles(folder):
    """The datasets of <folder>/particles.h5 as a dict of numpy arrays (plus the attributes)."""
    import h5py
    with h5py.File(os.path.join(folder, "particles.h5"), "r") as f:
        data = {name: f[name][()] for name in f.keys()}
        data.update({name: f.attrs[name] for name in f.attrs.keys()})
    return data


def read_dat(path):
    """A function-object file: '# time a b ...' header, whitespace columns -> dict name -> array."""
    with open(path) as f:
        header = None
        for line in f:
            if line.startswith("#"):
                header = line[1:].split()
            else:
                break
    values = np.loadtxt(path, comments="#", ndmin=2)
    return {name: values[:, k] for k, name in enumerate(header)}


def latest_dat(case, name):
    """postProcessing/<name>/<latest start time>/<name>.dat (restarted runs write several)."""
    root = os.path.join(case, "postProcessing", name)
    starts = sorted(os.listdir(root), key=float)
    parts = [read_dat(os.path.join(root, s, name + ".dat")) for s in starts]
    merged = {}
    for key in parts[0]:
        merged[key] = np.concatenate([p[key] for p in parts if key in p])
    return merged


def read_reference(path):
    """A reference CSV of etc/reference (comment lines '#', one header row)."""
    rows = [l for l in open(path) if not l.startswith("#")]
    names = rows[0].strip().split(",")
    values = np.array([[float(v) for v in r.strip().split(",")] for r in rows[1:] if r.strip()])
    return names, values


def kernel_pairs(x, h):
    """The ordered pairs (i, j), i != j, closer than the Wendland C2 support 2h, both ways, of the 2D
    positions x (N x 2), with r_ij = x_i - x_j, W_ij and the gradient factor F (grad_i W_ij = F r_ij),
    as libsph/kernel/wendlandC2.hpp: W = alpha (1 - q/2)^4 (2q + 1), alpha = 7 / (4 pi h^2)."""
    from scipy.spatial import cKDTree
    pairs = cKDTree(x).query_pairs(2.0 * h, output_type="ndarray")
    i = np.concatenate([pairs[:, 0], pairs[:, 1]])
    j = np.concatenate([pairs[:, 1], pairs[:, 0]])
    rij = x[i] - x[j]
    q = np.linalg.norm(rij, axis=1) / h
    alpha = 7.0 / (4.0 * np.pi * h * h)
    return i, j, rij, alpha * (1.0 - 0.5 * q) ** 4 * (2.0 * q + 1.0), -5.0 * alpha / (h * h) * (1.0 - 0.5 * q) ** 3


def run_summaries(case):
    """sphFoam's run summaries, one per run segment, by start time: the JSON objects of
    postProcessing/solverPerformance/<startTime>/runSummary.json (docs/case-format.md)."""
    import json
    root = os.path.join(case, "postProcessing", "solverPerformance")
    if not os.path.isdir(root):
        return []
    out = []
    for start in sorted(os.listdir(root), key=float):
        path = os.path.join(root, start, "runSummary.json")
        if os.path.isfile(path):
            with open(path) as f:
                out.append(json.load(f))
    return out


def run_summary(case):
    """The latest run segment's summary (a dict), or None when sphFoam has not run."""
    runs = run_summaries(case)
    return runs[-1] if runs else None
