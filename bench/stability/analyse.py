"""The stability matrix of bench/stability/run.sh as markdown (the table of docs/results/stability.md).

usage: etc/python bench/stability/analyse.py [--pictures] [--csv]   (STAB_WORK: the runs, default bench/stability/runs)

With --csv the rows are comma-separated values (the same columns), the format of
docs/results/stability/matrix.csv; bench/results/renderTables.py writes the page's table from it.

Per case and model: survived or failed (with the time reached and the solver's message), the
volume error max |sum m/rho / V0 - 1| over the run and the mass change (conservation function
object), the energy-balance residual |Q_N - Q_N,residual| / E_ref at the end (energy function
object: the explicit numerical dissipation against the residual of the balance), the pressure
noise RMS(p - <p>) / p_ref with <p> the kernel-weighted linear least-squares fit over the fluid
neighbours at the particle (last written state), the particle disorder std(d_nn) / dx and min(d_nn) / dx
(nearest-neighbour distance, last written state), the steps and the wall time.
With --pictures: a PNG of the last state of every run of the cases in PICTURE_CASES and of every
failed run, coloured by pressure, in docs/results/stability/.
"""
import csv
import math
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "etc", "plot"))
import sphCase  # noqa: E402

WORK = os.environ.get("STAB_WORK", os.path.join(HERE, "runs"))
OUT = os.path.join(ROOT, "docs", "results", "stability")
MODELS = ["standardSPH", "deltaSPH", "riemannSPH", "rhodSPH", "deltaStarSPH"]
CASES = ["hydrostatic100k", "damBreak", "damBreakInviscid", "damBreakStiff", "rotatingPatch",
         "ellipticDropA0x3", "heave2g", "heaveInviscid", "heaveCoarse", "heaveFine"]
PICTURE_CASES = ["hydrostatic100k", "rotatingPatch"]   # and every failed run
HDX = 2.0


def read_info(case, name):
    out = {}
    path = os.path.join(case, name)
    if os.path.isfile(path):
        for line in open(path):
            if "=" in line:
                k, v = line.strip().split("=", 1)
                out[k] = v
    return out


def wendland_c2(r, h, dim):
    q = r / h
    sigma = 7.0 / (4.0 * math.pi * h * h) if dim == 2 else 21.0 / (16.0 * math.pi * h ** 3)
    w = np.where(q < 2.0, (1.0 - q / 2.0) ** 4 * (2.0 * q + 1.0), 0.0)
    return sigma * w


def field_measures(folder, dx, pref):
    """Pressure noise and disorder of the fluid particles of one written state."""
    from scipy.spatial import cKDTree
    d = sphCase.read_particles(folder)
    fluid = d["kind"] == 0
    x = d["position"][fluid]
    p = d["pressure"][fluid]
    vol = d["mass"][fluid] / d["density"][fluid]
    dim = x.shape[1]
    h = HDX * dx
    tree = cKDTree(x)
    dist, _ = tree.query(x, k=2)
    dnn = dist[:, 1] / dx
    # <p>_i: the kernel-weighted least-squares linear fit of p over i's fluid neighbours, taken
    # at x_i (first-order consistent: a linear field, hydrostatic included, has no noise, also
    # next to the free surface, where a plain Shepard average is biased by the gradient)
    pairs = tree.query_pairs(2.0 * h, output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    rij = x[j] - x[i]
    w = wendland_c2(np.linalg.norm(rij, axis=1), h, dim)
    w0 = wendland_c2(np.zeros(1), h, dim)[0]
    n = len(p)
    M = np.zeros((n, dim + 1, dim + 1))
    b = np.zeros((n, dim + 1))
    M[:, 0, 0] = w0 * vol
    b[:, 0] = w0 * vol * p
    for a, r, pk, vk in ((i, rij, p[j], vol[j]), (j, -rij, p[i], vol[i])):
        basis = np.concatenate([np.ones((len(a), 1)), r], axis=1)
        wk = (w * vk)[:, None]
        np.add.at(M, a, wk[:, :, None] * basis[:, :, None] * basis[:, None, :])
        np.add.at(b, a, wk * pk[:, None] * basis)
    # a particle with too few neighbours for a plane (isolated, or in a thin jet) keeps its Shepard mean
    det = np.linalg.det(M[:, 1:, 1:] / (M[:, :1, :1] * h * h))
    good = det > 1e-3
    fit = b[:, 0] / M[:, 0, 0]
    fit[good] = np.linalg.solve(M[good], b[good][:, :, None])[:, 0, 0]
    noise = math.sqrt(np.mean((p - fit) ** 2)) / pref
    return noise, float(np.std(dnn)), float(np.min(dnn)), int(fluid.sum())


def status(case):
    log = os.path.join(case, "log.sphFoam")
    if not os.path.isfile(log):
        return {"status": "not run"}
    lines = open(log).read().splitlines()
    summary = sphCase.run_summary(case)   # sphFoam's runSummary.json
    if summary and summary["status"] == "finished":
        return {"status": "survived", "steps": summary["steps"], "wall": summary["wallTime"]}
    errors = [l for l in lines if "error" in l.lower()]
    if errors:
        steps = [int(s) for s in re.findall(r"step (\d+)", "\n".join(lines))]
        return {"status": "failed", "message": errors[-1], "steps": max(steps) if steps else 0}
    return {"status": "running / killed"}


def analyse(case):
    info = read_info(case, "case.info")
    row = status(case)
    folders = sphCase.time_folders(case) if os.path.isdir(case) else []
    if not folders or not info:
        return row
    dx, pref, eref = float(info["dx"]), float(info["pref"]), float(info["Eref"])
    row["tEnd"] = folders[-1][0]
    try:
        row["noise"], row["disorder"], row["dmin"], row["fluid"] = field_measures(folders[-1][1], dx, pref)
    except (OSError, KeyError, ValueError) as e:
        row["fieldError"] = str(e)
    try:
        c = sphCase.latest_dat(case, "conservation")
        row["volumeError"] = float(np.max(np.abs(c["volumeError"])))
        row["massError"] = float(np.max(np.abs(c["massError"])))
    except (OSError, KeyError, ValueError, IndexError):
        pass
    try:
        e = sphCase.latest_dat(case, "energy")
        row["residual"] = float(abs(e["QN"][-1] - e["QNresidual"][-1])) / eref
        row["QNres"] = float(-e["QNresidual"][-1]) / eref
        row["guard"] = float(-e["QN_guard"][-1]) / eref if "QN_guard" in e else 0.0
    except (OSError, KeyError, ValueError, IndexError):
        pass
    return row


def g(v, digits=2):
    return "-" if v is None else "%.*g" % (digits, v)


def cell(row):
    if row["status"] == "survived":
        return "survived"
    if row["status"] == "failed":
        msg = row["message"].split("error: ")[-1]
        return "**failed** at t = %s: %s" % (g(row.get("tEnd"), 4), msg[:140].replace("|", "/"))
    return row["status"]


COLUMNS = ["case", "model", "result", "steps", "wall [s]", "max abs volume error", "mass change",
           "energy residual / E_ref", "-Q_N,res / E_ref", "guard / E_ref", "p noise / p_ref", "std d_nn / dx",
           "min d_nn / dx"]


def main():
    pictures = "--pictures" in sys.argv
    out = csv.writer(sys.stdout) if "--csv" in sys.argv else None
    if out:
        out.writerow(COLUMNS)
    else:
        print("| " + " | ".join(COLUMNS) + " |")
        print("|" + "---|" * len(COLUMNS))
    for name in CASES:
        for model in MODELS:
            case = os.path.join(WORK, name, model)
            if not os.path.isdir(case):
                continue
            r = analyse(case)
            row = [name, model, cell(r), r.get("steps", "-"), g(r.get("wall"), 3), g(r.get("volumeError")),
                   g(r.get("massError")), g(r.get("residual")), g(r.get("QNres")), g(r.get("guard")),
                   g(r.get("noise")), g(r.get("disorder")), g(r.get("dmin"))]
            if out:
                out.writerow(row)
            else:
                print("| " + " | ".join(str(c) for c in row) + " |")
            if pictures and (name in PICTURE_CASES or r["status"] == "failed"):
                picture(case, name, model)


def picture(case, name, model):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    folders = sphCase.time_folders(case)
    if not folders:
        return
    t, folder = folders[-1]
    d = sphCase.read_particles(folder)
    fluid = d["kind"] == 0
    x = d["position"]
    os.makedirs(OUT, exist_ok=True)
    fig, ax = plt.subplots(figsize=(4.5, 4.0))
    ax.scatter(x[~fluid, 0], x[~fluid, 1], s=1, c="0.7", lw=0)
    sc = ax.scatter(x[fluid, 0], x[fluid, 1], s=2, c=d["pressure"][fluid], cmap="viridis", lw=0)
    fig.colorbar(sc, ax=ax, label="p [Pa]")
    ax.set_aspect("equal")
    ax.set_title("%s, %s, t = %g s" % (name, model, t), fontsize=9)
    fig.tight_layout()
    path = os.path.join(OUT, "%s-%s.png" % (name, model))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("wrote", os.path.relpath(path, ROOT), file=sys.stderr)


if __name__ == "__main__":
    main()
