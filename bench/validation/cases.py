"""Analysis of the classic validation cases: Taylor-Green vortex, rotating square patch, elliptic
drop and standing wave (bench/validation/{taylorGreen,patch,drop,standingWave}.sh).

usage: etc/python bench/validation/analyse.py [taylorGreen] [patch] [drop] [standingWave]
   or: etc/python bench/validation/cases.py   [taylorGreen] [patch] [drop] [standingWave]
Environment: VAL_WORK (the runs, default bench/validation/runs-cases), VAL_OUT (PNG folder,
default docs/results: the figures go to <VAL_OUT>/<study>/), VAL_CSV (as analyse.py: the main table of
each study also as <VAL_CSV>/<study>/<table>.csv). Prints the markdown tables of
docs/results/{taylorGreen,rotatingPatch,ellipticDrop,standingWave}.md; a case that is
missing, unfinished or failed gets a row saying so, never numbers.
"""
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import ndimage  # noqa: E402
from scipy.spatial import cKDTree  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import analyse as base  # noqa: E402  (case_info, not_done, table, sphCase)

sphCase = base.sphCase
ROOT = base.ROOT
WORK = os.environ.get("VAL_WORK", os.path.join(HERE, "runs-cases"))
OUT = base.OUT
REF = os.path.join(ROOT, "etc", "reference")   # published reference data
MODELS = ["standardSPH", "deltaSPH", "riemannSPH", "rhodSPH", "deltaStarSPH"]
COLOURS = {"standardSPH": "tab:red", "deltaSPH": "tab:blue", "riemannSPH": "tab:green", "rhodSPH": "tab:purple",
           "deltaStarSPH": "tab:orange"}
table = base.table
figure = base.figure
save = base.save


def info(study, model, n):
    return base.case_info(os.path.join(WORK, study, "%s-N%d" % (model, n)))


def last_folder(case):
    f = sphCase.time_folders(case)
    return f[-1] if f else (None, None)


def fluid(data):
    k = data["kind"] == 0
    return {key: (v[k] if isinstance(v, np.ndarray) and v.shape[:1] == k.shape else v) for key, v in data.items()}


def wendland2d(r, h):
    """Wendland C2 in 2D, support 2h (libsph/kernel/wendlandC2.hpp)."""
    q = r / h
    w = np.where(q < 2.0, (1 - 0.5 * q) ** 4 * (2 * q + 1), 0.0)
    return w * 7.0 / (4.0 * math.pi * h * h)


def order(e1, e2, n1, n2):
    if not (e1 > 0 and e2 > 0):
        return ""
    return "%.2f" % (math.log(e1 / e2) / math.log(n2 / n1))


def resolutions(study, default):
    root = os.path.join(WORK, study)
    found = set()
    if os.path.isdir(root):
        for name in os.listdir(root):
            if "-N" in name:
                try:
                    found.add(int(name.rsplit("-N", 1)[1]))
                except ValueError:
                    pass
    return sorted(found) or default


# ------------------------------------------------------------------------------------ Taylor-Green
def tg_errors(d, t, Re=100.0, U=1.0):
    x, y = d["position"][:, 0], d["position"][:, 1]
    u, v = d["velocity"][:, 0], d["velocity"][:, 1]
    e = U * math.exp(-8 * math.pi ** 2 / Re * t)
    ue = -e * np.cos(2 * math.pi * x) * np.sin(2 * math.pi * y)
    ve = e * np.sin(2 * math.pi * x) * np.cos(2 * math.pi * y)
    vmag, vmag_e = np.hypot(u, v), np.hypot(ue, ve)
    l1 = np.mean(np.abs(vmag - vmag_e)) / np.mean(np.abs(vmag_e))          # PySPH's L1
    l2 = math.sqrt(np.sum((u - ue) ** 2 + (v - ve) ** 2) / np.sum(ue ** 2 + ve ** 2))
    return l1, l2, vmag.max(), e


def taylorGreen():
    res = resolutions("taylorGreen", [50, 100])
    shown = 100 if 100 in res else res[-1]   # the resolution of the particle picture
    rows, hist, pts, err, snaps = [], {}, {}, {}, {}
    for model in MODELS:
        for n in res:
            i = info("taylorGreen", model, n)
            if i["status"] != "done":
                rows.append([model, "%d^2" % n, "", "", base.not_done(i), "", "", "", "", ""])
                continue
            t, folder = last_folder(i["case"])
            d = fluid(sphCase.read_particles(folder))
            l1, l2, vmax, ve = tg_errors(d, t)
            if n == shown:
                snaps[model] = (t, d)
            err[(model, n)] = (l1, l2, abs(vmax / ve - 1))
            hist[(model, n)] = [(tt, tg_errors(fluid(sphCase.read_particles(f)), tt)) for tt, f in
                                sphCase.time_folders(i["case"])]
            pts.setdefault(model, []).append((i["wall"], l1, "%d^2" % n))
            rows.append([model, "%d^2" % n, i["steps"], "%.0f" % i["wall"], "%.4f" % l1, "%.4f" % l2,
                         "%.4f" % vmax, "%+.2f %%" % (100 * (vmax / ve - 1)), "", "t = %g" % t])
    # orders of convergence between successive resolutions
    for r in rows:
        model, n = r[0], int(r[1].split("^")[0])
        k = res.index(n)
        if k > 0 and (model, n) in err and (model, res[k - 1]) in err:
            a, b = err[(model, res[k - 1])], err[(model, n)]
            r[8] = "L1 %s, L2 %s" % (order(a[0], b[0], res[k - 1], n), order(a[1], b[1], res[k - 1], n))
    print("\n### Taylor-Green vortex, Re 100, t = 1 (|u|max exact 0.4540 U)\n")
    print("L1 = mean(abs(abs(v) - abs(v_exact))) / mean(abs(v_exact)) (PySPH's); L2 = sqrt(sum |u - u_e|^2 / "
          "sum |u_e|^2); both at the particle positions. Order: log(e_coarse/e_fine)/log 2.\n")
    print(table(["model", "resolution", "steps", "wall time [s]", "L1", "L2", "max abs(v)", "max abs(v) vs exact",
                 "order (from the coarser)", "time"], rows, "taylorGreen/errors.csv"))
    print("\nPeers (reference README, 100^2, 2 threads): PySPH EDAC-TVF L1 = 0.015 in 112 s, max|v| within 0.4 %; "
          "PySPH delta-SPH without shifting L1 = 0.44 in 177 s.")
    if not hist:
        return
    os.makedirs(OUT, exist_ok=True)
    fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
    styles = {50: ":", 100: "-", 200: "--"}
    tt = np.linspace(0, 1, 101)
    axs[0].plot(tt, np.exp(-8 * math.pi ** 2 / 100 * tt), "k-", lw=2, alpha=0.3, label="exact")
    for (model, n), h in sorted(hist.items()):
        ts = [a for a, _ in h]
        axs[0].plot(ts, [e[2] for _, e in h], styles.get(n, "-"), color=COLOURS[model], label="%s %d^2" % (model, n))
        axs[1].plot(ts, [e[0] for _, e in h], styles.get(n, "-"), color=COLOURS[model])
    axs[0].set_xlabel("t U / L"); axs[0].set_ylabel("max |v| / U"); axs[0].legend(fontsize=6)
    axs[1].set_xlabel("t U / L"); axs[1].set_ylabel("L1 (PySPH)"); axs[1].set_yscale("log"); axs[1].set_ylim(1e-3, 1.5)
    axs[1].axhline(0.015, color="k", lw=0.5, ls="--"); axs[1].text(0.02, 0.016, "PySPH EDAC-TVF 100^2", fontsize=6)
    for model, p in pts.items():
        p = sorted(p)
        axs[2].plot([a[0] for a in p], [a[1] for a in p], "o-", color=COLOURS[model], label=model)
        for w, e, lab in p:
            axs[2].annotate(lab, (w, e), fontsize=6, xytext=(3, 3), textcoords="offset points")
    axs[2].plot([112], [0.015], "k*", ms=9, label="PySPH EDAC-TVF (2 threads)")
    axs[2].plot([177], [0.44], "kx", ms=8, label="PySPH delta-SPH (2 threads)")
    axs[2].set_xscale("log"); axs[2].set_yscale("log"); axs[2].set_xlabel("wall time [s] (1 thread)")
    axs[2].set_ylabel("L1 at t = 1"); axs[2].legend(fontsize=6)
    for a in axs:
        a.grid(True, lw=0.3)
    fig.tight_layout()
    path = figure("taylorGreen", "taylorGreen.png")
    save(fig, path, dpi=100)
    if snaps:
        tg_particles(snaps, shown)


def tg_particles(snaps, n):
    """The particles at the last time, coloured by the error of their speed, one panel per model."""
    models = [m for m in MODELS if m in snaps]
    fig, axs = plt.subplots(1, len(models), figsize=(2.9 * len(models), 3.3), squeeze=False)
    for ax, model in zip(axs[0], models):
        t, d = snaps[model]
        x, y = d["position"][:, 0], d["position"][:, 1]
        e = math.exp(-8 * math.pi ** 2 / 100.0 * t)
        exact = e * np.hypot(np.cos(2 * math.pi * x) * np.sin(2 * math.pi * y),
                             np.sin(2 * math.pi * x) * np.cos(2 * math.pi * y))
        err = (np.hypot(d["velocity"][:, 0], d["velocity"][:, 1]) - exact) / e
        sc = ax.scatter(x, y, c=err, s=(160.0 / n) ** 2, cmap="coolwarm", vmin=-0.1, vmax=0.1, linewidths=0)
        ax.set_title("%s, t = %g" % (model, t), fontsize=8)
        ax.set_aspect("equal"); ax.set_xlim(0, 1); ax.set_ylim(0, 1)
        ax.set_xticks([]); ax.set_yticks([])
    fig.colorbar(sc, ax=axs[0].tolist(), shrink=0.8, label="(|v| - |v exact|) / max |v exact|")
    save(fig, figure("taylorGreen", "taylorGreen_particles.png"), dpi=90)


# ------------------------------------------------------------------------------------ geometry tools
def colour_grid(pos, vol, h, spacing, margin):
    """Colour C = sum W V on a grid over the bounding box + margin: (X, Y, C)."""
    lo, hi = pos.min(axis=0) - margin, pos.max(axis=0) + margin
    xs = np.arange(lo[0], hi[0] + spacing, spacing)
    ys = np.arange(lo[1], hi[1] + spacing, spacing)
    X, Y = np.meshgrid(xs, ys)
    g = np.column_stack([X.ravel(), Y.ravel()])
    tp, tg = cKDTree(pos), cKDTree(g)
    sd = tg.sparse_distance_matrix(tp, 2 * h, output_type="coo_matrix")
    C = np.bincount(sd.row, weights=wendland2d(sd.data, h) * vol[sd.col], minlength=len(g))
    # the pairs at distance exactly 0 are dropped by sparse_distance_matrix: add them
    dz, iz = tp.query(g, k=1)
    z = dz == 0.0
    C[z] += wendland2d(np.zeros(z.sum()), h) * vol[iz[z]]
    return X, Y, C.reshape(X.shape)


def contour_stats(X, Y, C):
    """Length and enclosed area (holes negative) of the C = 0.5 contour; the segments too."""
    fig, ax = plt.subplots()
    cs = ax.contour(X, Y, C, levels=[0.5])
    segs = cs.allsegs[0]
    plt.close(fig)
    length = area = 0.0
    for s in segs:
        if len(s) < 2:
            continue
        length += np.sum(np.hypot(*np.diff(s, axis=0).T))
        x, y = s[:, 0], s[:, 1]
        area += 0.5 * (np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
    return length, abs(area), segs


def disorder(pos, vol, dx, h):
    """Nearest-neighbour statistics, kernel sum in the interior (>= 2h from the 0.5 contour), voids."""
    tree = cKDTree(pos)
    dnn = tree.query(pos, k=2)[0][:, 1] / dx
    X, Y, C = colour_grid(pos, vol, h, dx / 2, 3 * h)
    length, area, segs = contour_stats(X, Y, C)
    pts = np.concatenate([s for s in segs if len(s)]) if segs else np.zeros((0, 2))
    dsurf = cKDTree(pts).query(pos, k=1)[0] if len(pts) else np.full(len(pos), np.inf)
    inner = dsurf > 2 * h
    sd = tree.sparse_distance_matrix(tree, 2 * h, output_type="coo_matrix")
    gamma = np.bincount(sd.row, weights=wendland2d(sd.data, h) * vol[sd.col], minlength=len(pos))
    gamma += wendland2d(np.zeros(1), h)[0] * vol   # self (distance 0 dropped)
    # voids: connected sets of grid points (spacing dx/3) with no particle centre within dx, not
    # connected to the outside of the fluid's bounding box
    lo, hi = pos.min(axis=0) - 2 * dx, pos.max(axis=0) + 2 * dx
    s = dx / 3
    gx, gy = np.meshgrid(np.arange(lo[0], hi[0], s), np.arange(lo[1], hi[1], s))
    dn = tree.query(np.column_stack([gx.ravel(), gy.ravel()]), k=1, distance_upper_bound=1.01 * dx)[0].reshape(gx.shape)
    lab, nlab = ndimage.label(dn > dx)
    border = set(np.unique(np.concatenate([lab[0], lab[-1], lab[:, 0], lab[:, -1]])))
    sizes = ndimage.sum(np.ones_like(lab), lab, index=np.arange(1, nlab + 1)) * s * s / dx ** 2
    voids = [sz for k, sz in enumerate(sizes, start=1) if k not in border]
    return {"nnStd": float(np.std(dnn)), "nnMin": float(dnn.min()), "nnMean": float(np.mean(dnn)),
            "gammaStd": float(np.std(gamma[inner])) if inner.any() else float("nan"),
            "gammaMin": float(gamma[inner].min()) if inner.any() else float("nan"), "inner": int(inner.sum()),
            "perimeter": length, "area": area, "voidArea": float(sum(voids)), "voids": len(voids),
            "largestVoid": float(max(voids)) if voids else 0.0}


# ------------------------------------------------------------------------------------ rotating patch
def patch():
    res = resolutions("patch", [40])
    rows, hist, snaps = [], {}, {}
    for n in res:
        for model in MODELS:
            i = info("patch", model, n)
            if i["status"] not in ("done", "failed"):
                rows.append([model, n, "", "", base.not_done(i)] + [""] * 8)
                continue
            dx, h = i["dx"], 2 * i["dx"]
            hs = []
            for t, f in sphCase.time_folders(i["case"]):
                d = fluid(sphCase.read_particles(f))
                m = disorder(d["position"], d["mass"] / d["density"], dx, h)
                m["pmin"], m["pmax"] = float(d["pressure"].min()), float(d["pressure"].max())
                hs.append((t, m))
                snaps[(model, n, t)] = d
            hist[(model, n)] = hs
            e = sphCase.latest_dat(i["case"], "energy")
            end = hs[-1][0]
            picked = []   # omega t = 3, one full turn (2 pi), the end; each written time once
            for tw in (3.0, 2 * math.pi, end):
                k = min(range(len(hs)), key=lambda j: abs(hs[j][0] - tw))
                if k not in picked:
                    picked.append(k)
            for k in picked:
                t, m = hs[k]
                ek = np.interp(t, e["time"], e["EK"]) / e["EK"][0]
                de = (np.interp(t, e["time"], e["Etotal"]) - e["Etotal"][0]) / e["EK"][0]
                status = "%.0f" % i["wall"] if i["status"] == "done" else "failed: %s" % base.not_done(i)
                rows.append([model, n, i.get("steps", ""), status, "%.2f" % t, "%.3f" % m["nnStd"], "%.2f" % m["nnMin"],
                             "%.4f (%d)" % (m["gammaStd"], m["inner"]) if m["inner"] else "no particle >= 2h inside",
                             "%d / %.1f / %.1f" % (m["voids"], m["voidArea"], m["largestVoid"]),
                             "%.2f" % (m["perimeter"] / 4.0), "%.3f" % m["area"],
                             "%.3f / %.3f" % (m["pmin"], m["pmax"]), "%.3f" % ek, "%+.4f" % de])
    print("\n### Rotating square patch, L = 1, omega = 1, inviscid, c0 = 10 omega L\n")
    print("At omega t = 3, after one full turn (the written time nearest 2 pi) and at the end (t = 0: lattice, std d_nn = std Gamma = 0, no voids): nearest-neighbour distance std and min (in dx); std of the kernel sum "
          "Gamma = sum_j W_ij V_j over particles >= 2h inside the C = 0.5 contour; voids = connected regions "
          "(not open to the outside) where no particle centre lies within dx of a point: count / total area / "
          "largest, in dx^2; perimeter = length of the C = 0.5 contour (holes included) / 4L; area inside it / L^2; "
          "E = EK + EC (inviscid, no gravity: conserved by the exact flow).\n")
    print(table(["model", "L/dx", "steps", "wall time [s]", "omega t", "std d_nn/dx", "min d_nn/dx",
                 "std Gamma (inner particles)", "voids: n / area / largest [dx^2]", "perimeter / 4L", "area / L^2",
                 "p min / max [rho omega^2 L^2]", "EK / EK(0)", "(E - E(0)) / EK(0)"], rows,
                "rotatingPatch/disorder.csv"))
    if not hist:
        return
    os.makedirs(OUT, exist_ok=True)
    fig, axs = plt.subplots(1, 4, figsize=(15, 3.6))
    for (model, n), hs in sorted(hist.items()):
        ts = [t for t, _ in hs]
        ls = ["-", "--", ":"][min(res.index(n), 2)]   # coarse to fine
        axs[0].plot(ts, [m["nnStd"] for _, m in hs], ls, color=COLOURS[model], label="%s L/dx=%d" % (model, n))
        axs[1].plot(ts, [m["gammaStd"] for _, m in hs], ls, color=COLOURS[model])
        axs[2].plot(ts, [m["voidArea"] for _, m in hs], ls, color=COLOURS[model])
        axs[3].plot(ts, [m["perimeter"] / 4 for _, m in hs], ls, color=COLOURS[model])
    for a, lab in zip(axs, ["std d_nn / dx", "std Gamma (inner)", "void area / dx^2", "perimeter / 4L"]):
        a.set_xlabel("omega t"); a.set_ylabel(lab); a.grid(True, lw=0.3)
    axs[0].legend(fontsize=6)
    fig.tight_layout()
    path = figure("rotatingPatch", "patch_disorder.png")
    save(fig, path, dpi=100)
    n = max(res)   # the pictures: the finest resolution
    times = sorted({t for (m, nn, t) in snaps if nn == n})
    pick = lambda w: min(times, key=lambda x: abs(x - w))   # noqa: E731
    panels = [(pick(1.5), None), (pick(3.0), None), (pick(3.0), 1.0), (pick(6.5), None)]
    if times[-1] != panels[-1][0]:   # a run past one turn: its end too
        panels.append((times[-1], None))
    models = [m for m in MODELS if (m, n) in hist]
    fig, axs = plt.subplots(len(models), len(panels), figsize=(3.0 * len(panels), 3.0 * len(models)), squeeze=False)
    sc = None
    for r, model in enumerate(models):
        for c, (t, zoom) in enumerate(panels):
            ax = axs[r][c]
            d = snaps.get((model, n, t))
            if d is None:
                ax.text(0.5, 0.5, "no data (failed earlier)", transform=ax.transAxes, ha="center", fontsize=8)
            else:
                sc = ax.scatter(d["position"][:, 0], d["position"][:, 1], c=d["pressure"], s=1.5 if zoom else 0.5,
                                cmap="viridis", vmin=-0.15, vmax=0.05, lw=0)
            ext = zoom or max(1.3, max(np.abs(snaps[(m, n, t)]["position"]).max() for m in models
                                       if (m, n, t) in snaps))
            ax.set_aspect("equal"); ax.set_xlim(-ext, ext); ax.set_ylim(-ext, ext)
            ax.set_xticks([]); ax.set_yticks([])
            ax.set_title("%s, omega t = %.2f%s" % (model, t, " (core)" if zoom else ""), fontsize=8)
    if sc is not None:
        fig.colorbar(sc, ax=axs, shrink=0.6, label="p / (rho omega^2 L^2)")
    path = figure("rotatingPatch", "patch_particles.png")
    save(fig, path, dpi=90)


# ------------------------------------------------------------------------------------ elliptic drop
def ellipse_distance(x, y, a, b, n=4000):
    """Distance of points to the ellipse x^2/a^2 + y^2/b^2 = 1 (sampled), negative inside."""
    th = np.linspace(0, 2 * math.pi, n, endpoint=False)
    e = np.column_stack([a * np.cos(th), b * np.sin(th)])
    d = cKDTree(e).query(np.column_stack([x, y]), k=1)[0]
    inside = (x / a) ** 2 + (y / b) ** 2 < 1
    return np.where(inside, -d, d)


def drop_rings(d0, dx):
    """{id: ring} of the initial lattice: 1 = a 4-neighbour missing, 2 = a 4-neighbour in ring 1."""
    ij = np.rint((d0["position"] - d0["position"].min(axis=0)) / dx).astype(int)
    occupied = {tuple(v): int(k) for v, k in zip(ij, d0["id"])}
    nb = ((1, 0), (-1, 0), (0, 1), (0, -1))
    ring = {}
    for (a, b), k in occupied.items():
        if any((a + p, b + q) not in occupied for p, q in nb):
            ring[k] = 1
    for (a, b), k in occupied.items():
        if k not in ring and any(occupied.get((a + p, b + q)) in ring and ring[occupied[(a + p, b + q)]] == 1
                                 for p, q in nb):
            ring[k] = 2
    return ring


def drop():
    res = resolutions("drop", [40])
    names, ref = sphCase.read_reference(os.path.join(REF, "elliptic_drop_semi_axes.csv"))
    aref, bref = np.interp(0.76, ref[:, 0], ref[:, 1]), np.interp(0.76, ref[:, 0], ref[:, 2])
    pref = np.interp(0.76, ref[:, 0], ref[:, 4]) * 1.0 * 100.0 ** 2   # centre pressure, rho0 = 1, A0 = 100, R = 1
    rows, srows, curves, errors = [], [], {}, {}
    for n in res:
        for model in MODELS:
            i = info("drop", model, n)
            if i["status"] != "done":
                rows.append([model, n, "", "", base.not_done(i)] + [""] * 10)
                continue
            dx = i["dx"]
            cur = []
            for t, f in sphCase.time_folders(i["case"]):
                d = fluid(sphCase.read_particles(f))
                x, y = d["position"][:, 0], d["position"][:, 1]
                w = d["mass"] / d["density"]
                am = 2 * math.sqrt(np.sum(w * x ** 2) / np.sum(w))   # uniform ellipse: <x^2> = a^2/4
                bm = 2 * math.sqrt(np.sum(w * y ** 2) / np.sum(w))
                cur.append((100 * t, am, bm, np.abs(x).max() + dx / 2, np.abs(y).max() + dx / 2, d, f))
            curves[(model, n)] = cur
            tau, am, bm, ae, be, d, f = cur[-1]
            rmsp = math.sqrt(np.mean((d["pressure"] - pref * np.maximum(0.0, 1 - (x / aref) ** 2 - (y / bref) ** 2)) ** 2)) / pref
            errors[(model, n)] = (i["wall"], abs(bm / bref - 1), abs(am / aref - 1), rmsp)
            rows.append([model, n, i["fluid"], i["steps"], "%.1f" % i["wall"], "%.3f" % tau,
                         "%.4f (%+.2f %%)" % (bm, 100 * (bm / bref - 1)), "%.4f (%+.2f %%)" % (am, 100 * (am / aref - 1)),
                         "%.4f (%+.2f %%)" % (be, 100 * (be / bref - 1)), "%.4f (%+.2f %%)" % (ae, 100 * (ae / aref - 1)),
                         "%+.2f %%" % (100 * (np.abs(d["position"][:, 1]).max() / bref - 1)),
                         "%.4f" % (am * bm), "%.3g" % (np.abs(d["pressure"]).max()),
                         "%.3f" % (np.mean(d["pressure"][np.hypot(x / aref, y / bref) < 0.1]) / pref),
                         "%.3f" % rmsp])
            # free-surface check. The flow is affine, so the lattice deforms with it and the outer
            # shell of the initial lattice circle stays the outer shell (ring 1: a particle with one of
            # its four lattice neighbours missing at t = 0; ring 2: the next one in).
            ring = drop_rings(cur[0][5], dx)
            ids = d["id"]
            depth = ellipse_distance(d["position"][:, 0], d["position"][:, 1], am, bm) / dx   # < 0 inside
            r = np.array([ring.get(int(k), 3) for k in ids])
            for src, path in (("solver", os.path.join(f, "particles.h5")),
                              ("freeSurfaceExtract", os.path.join(i["case"], "fse", os.path.basename(f), "particles.h5"))):
                if not os.path.isfile(path):
                    srows.append([model, n, src, "no file"] + [""] * 6)
                    continue
                dd = sphCase.read_particles(os.path.dirname(path))
                if "freeSurface" not in dd:
                    srows.append([model, n, src, "no freeSurface field (the model does not detect it)"] + [""] * 6)
                    continue
                fd = fluid(dd)
                order_ = np.argsort(fd["id"])
                fs = fd["freeSurface"][order_][np.searchsorted(fd["id"][order_], ids)].astype(bool)
                srows.append([model, n, src, int(fs.sum()), int((r == 1).sum()),
                              "%d (%.1f %%)" % ((r == 1).sum() - (fs & (r == 1)).sum(),
                                                100 * (1 - (fs & (r == 1)).sum() / max(1, (r == 1).sum()))),
                              "%d" % (fs & (r == 2)).sum(), "%d" % (fs & (r >= 3)).sum(),
                              "%.2f" % -depth[fs].min() if fs.any() else "", "%d" % (~fs & (depth > -0.5)).sum()])

    print("\n### Elliptic drop, R = 1, A0 = 100, c0 = 1400, tau = A0 t = 0.76 (exact b/R = %.4f, a/R = %.4f)\n"
          % (bref, aref))
    print("Moments: a = 2 sqrt(<x^2>), b = 2 sqrt(<y^2>) (volume-weighted; exact for a uniform ellipse); extent: "
          "max |y| + dx/2 and max |x| + dx/2; 'centre' = max |y| of the particle centres (no dx/2). Exact pressure "
          "p = p_c (1 - x^2/a^2 - y^2/b^2), p_c = %.0f Pa at tau = 0.76; 'p centre' = mean over the particles "
          "with (x/a)^2 + (y/b)^2 < 0.01.\n" % pref)
    print(table(["model", "R/dx", "particles", "steps", "wall time [s]", "tau", "b/R moments (err)",
                 "a/R moments (err)", "b/R extent (err)", "a/R extent (err)", "b centre err", "a b (area/pi)", "max abs(p) [Pa]",
                 "p centre / exact", "RMS (p - p_exact) / p_c"], rows, "ellipticDrop/axes.csv"))
    print("\nPeer (reference README): PySPH WCSPH, Gaussian kernel h = 1.3 dx, dx = 0.025, 5 025 particles, 15 s "
          "(2 threads): semi-major axis -1.03 %.")
    print("\nFree-surface particles at tau = 0.76 against the outer shell of the initial lattice circle, followed "
          "by id (the flow is affine: ring 1 = a particle with one of its 4 lattice neighbours missing at t = 0, "
          "ring 2 = the next ring in, deeper = the rest; with shifting the particles move relative to the "
          "material and the rings are only approximate), and the distance to the moments ellipse. "
          "'solver' = the flags the solver wrote (last RK stage), 'freeSurfaceExtract' = detection at the stored "
          "positions.\n")
    print(table(["model", "R/dx", "source", "flagged", "outer shell (ring 1)", "ring 1 not flagged (missed)",
                 "flagged in ring 2", "flagged deeper (false)",
                 "deepest flagged [dx inside the moments ellipse]", "not flagged, < 0.5 dx inside"], srows))
    if not curves:
        return
    os.makedirs(OUT, exist_ok=True)
    fig, axs = plt.subplots(1, 3, figsize=(15, 4), gridspec_kw={"width_ratios": [3, 1.2, 3]})
    # compressible energy against the exact field's, EC = pi a b p_c^2 / (6 rho c0^2) (ab = R^2 = 1)
    # the time histories at one resolution (40, PySPH's, when it was run); all of them in the next figure
    nplot = 40 if 40 in res else res[-1]
    curves = {k: v for k, v in curves.items() if k[1] == nplot}
    for (model, n) in sorted(curves):
        e = sphCase.latest_dat(os.path.join(WORK, "drop", "%s-N%d" % (model, n)), "energy")
        pc = np.interp(100 * e["time"], ref[:, 0], ref[:, 4]) * 1e4
        axs[2].plot(100 * e["time"], e["EC"] / (math.pi * pc ** 2 / (6 * 1400.0 ** 2)), "-", color=COLOURS[model],
                    label=model)
    axs[2].axhline(1, color="k", lw=0.5); axs[2].set_yscale("log"); axs[2].set_xlabel("tau = A0 t")
    axs[2].set_ylabel("EC / EC of the exact pressure field"); axs[2].legend(fontsize=7); axs[2].grid(True, lw=0.3)
    axs[0].plot(ref[:, 0], ref[:, 2], "k-", lw=2, alpha=0.3, label="exact b/R")
    axs[0].plot(ref[:, 0], ref[:, 1], "k--", lw=2, alpha=0.3, label="exact a/R")
    for (model, n), cur in sorted(curves.items()):
        axs[0].plot([c[0] for c in cur], [c[2] for c in cur], "o-", ms=3, color=COLOURS[model], label=model)
        axs[0].plot([c[0] for c in cur], [c[1] for c in cur], "s--", ms=3, color=COLOURS[model])
    axs[0].set_xlim(0, 0.8); axs[0].set_ylim(0.4, 2.1); axs[0].set_xlabel("tau = A0 t"); axs[0].set_ylabel("semi-axes / R (moments)")
    axs[0].legend(fontsize=7); axs[0].grid(True, lw=0.3)
    model = "deltaStarSPH" if ("deltaStarSPH", nplot) in curves else sorted(curves)[0][0]
    cur = curves[(model, nplot)]
    d = cur[-1][5]
    fs = d.get("freeSurface")
    ax = axs[1]
    ax.scatter(d["position"][:, 0], d["position"][:, 1], s=1, c="0.7", lw=0)
    if fs is not None:
        k = fs.astype(bool)
        ax.scatter(d["position"][k, 0], d["position"][k, 1], s=3, c="tab:red", lw=0, label="freeSurface (solver)")
    th = np.linspace(0, 2 * math.pi, 400)
    ax.plot(cur[-1][1] * np.cos(th), cur[-1][2] * np.sin(th), "k-", lw=0.5, label="fitted ellipse")
    ax.set_aspect("equal"); ax.set_title("%s, tau = %.2f" % (model, cur[-1][0]), fontsize=8); ax.legend(fontsize=6)
    fig.tight_layout()
    path = figure("ellipticDrop", "drop_semi_axes.png")
    save(fig, path, dpi=100)
    # error against wall time, every resolution (label: R/dx)
    fig, axs = plt.subplots(1, 3, figsize=(15, 4))
    for model in MODELS:
        pts = sorted((n, v) for (m, n), v in errors.items() if m == model)
        if not pts:
            continue
        for k, (ax, label) in enumerate(zip(axs, ("|b/b_exact - 1| (moments)", "|a/a_exact - 1| (moments)",
                                                  "RMS (p - p_exact) / p_c"))):
            ax.loglog([v[0] for _, v in pts], [max(v[k + 1], 1e-6) for _, v in pts], "o-", color=COLOURS[model],
                      label=model)
            for n, v in pts:
                ax.annotate("%d" % n, (v[0], max(v[k + 1], 1e-6)), fontsize=6, xytext=(3, 3),
                            textcoords="offset points")
            ax.set_xlabel("wall time [s] (one thread)"); ax.set_ylabel(label); ax.grid(True, which="both", lw=0.3)
    axs[0].legend(fontsize=7)
    fig.suptitle("Elliptic drop at tau = 0.76: error against wall time (labels: R/dx)", fontsize=9)
    fig.tight_layout()
    path = figure("ellipticDrop", "drop_error_walltime.png")
    save(fig, path, dpi=100)


# ------------------------------------------------------------------------------------ standing wave
def standingWave():
    res = resolutions("standingWave", [25, 50])
    k, H, g, nu = math.pi, 1.0, 1.0, 0.004
    omega = math.sqrt(g * k * math.tanh(k * H))
    visc = 4 * nu * k ** 2
    rows, curves, costs = [], {}, {}
    for n in res:
        for model in MODELS:
            i = info("standingWave", model, n)
            if i["status"] != "done":
                rows.append([model, n, "", "", base.not_done(i)] + [""] * 10)
                continue
            e = sphCase.latest_dat(i["case"], "energy")
            t, EK = e["time"], e["EK"]
            # kinetic-energy peaks: the t = 0 value and the local maxima after it (every T/2)
            pk = [0] + [j for j in range(1, len(EK) - 1) if EK[j] >= EK[j - 1] and EK[j] > EK[j + 1]
                        and EK[j] > 0.1 * EK[0]]
            fit_all = np.polyfit(t[pk], np.log(EK[pk]), 1) if len(pk) >= 3 else [float("nan")]
            fit_later = np.polyfit(t[pk[1:]], np.log(EK[pk[1:]]), 1) if len(pk) >= 3 else [float("nan")]
            period = 2 * np.mean(np.diff(t[pk])) if len(pk) >= 2 else float("nan")
            curves[(model, n)] = (t, EK / EK[0])
            # the model's own viscous dissipation against the theory's on the measured EK
            # (linear wave: dE/dt = -4 nu k^2 E with E = 2 <EK>)
            qv = e["QV"][-1] / (-8 * nu * k ** 2 * np.trapz(EK, t))
            costs[(model, n)] = (i["wall"], abs(-fit_all[0] - qv * visc))
            rows.append([model, n, "%d + %d" % (i["fluid"], i["walls"]), i["steps"], "%.0f" % i["wall"],
                         "%.2f" % t[-1], "%.4f" % -fit_all[0], "%+.4f" % (-fit_all[0] - visc), "%.4f" % -fit_later[0],
                         "%+.4f" % (-fit_later[0] - visc), "%.3f (%d peaks)" % (period / (2 * math.pi / omega), len(pk)),
                         "%.3f" % (EK[pk[-1]] / EK[0]), "%.3f" % qv, "%+.4f" % (-fit_all[0] - qv * visc),
                         "%.2f" % (e["QN"][-1] / e["QV"][-1])])
    print("\n### Standing wave, lambda 2, H 1, g 1, eps 0.1, Re 250, c0 = 10 sqrt(gH), t <= 10\n")
    print("Viscous energy decay rate 4 nu k^2 = %.4f 1/s; T = 2 pi / omega = %.3f s. Rates [1/s] are "
          "least-squares fits of ln EK over the kinetic-energy peaks (every T/2, EK sampled every 0.01 s): "
          "'all' includes EK(0), 'after t = 0' starts at the first peak after it. Numerical = fitted - viscous "
          "(negative: the model dissipates less than the viscous theory). QV, QN: the energy function object's "
          "viscous and numerical dissipation at the end (QN includes the settling of the column, not only the wave). "
          "'Net of the model's viscous term' = rate (all peaks) - (QV ratio) x 4 nu k^2: what the wave loses beyond "
          "what the model's own viscous force takes.\n"
          % (visc, 2 * math.pi / omega))
    print(table(["model", "H/dx", "particles (fluid + wall)", "steps", "wall time [s]", "end time", "rate, all peaks",
                 "numerical (all)", "rate, peaks after t = 0", "numerical (after t = 0)", "period / T_linear",
                 "last peak EK / EK(0)", "QV / (-8 nu k^2 int EK dt)", "numerical, net of the model's viscous term",
                 "QN / QV"], rows, "standingWave/decay.csv"))
    if not curves:
        return
    os.makedirs(OUT, exist_ok=True)
    fig, ax = plt.subplots(figsize=(7, 4))
    tt = np.linspace(0, 10, 200)
    ax.plot(tt, np.exp(-visc * tt), "k-", lw=2, alpha=0.3, label="exp(-4 nu k^2 t)")
    for (model, n), (t, ek) in sorted(curves.items()):
        ls = "-" if n == res[-1] else ":"
        ax.plot(t, ek, ls, color=COLOURS[model], lw=0.8, label="%s H/dx=%d" % (model, n))
    ax.set_yscale("log"); ax.set_ylim(1e-3, 1.5); ax.set_xlabel("t [s]"); ax.set_ylabel("EK / EK(0)")
    ax.grid(True, lw=0.3); ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    path = figure("standingWave", "standingWave_energy.png")
    save(fig, path, dpi=100)
    # the numerical dissipation (net of the model's viscous term) against wall time (labels: H/dx)
    fig, ax = plt.subplots(figsize=(6, 4))
    for model in MODELS:
        pts = sorted((n, v) for (m, n), v in costs.items() if m == model)
        if not pts:
            continue
        ax.loglog([v[0] for _, v in pts], [max(v[1], 1e-6) for _, v in pts], "o-", color=COLOURS[model], label=model)
        for n, v in pts:
            ax.annotate("%d" % n, (v[0], max(v[1], 1e-6)), fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("wall time [s] (one thread)"); ax.set_ylabel("|numerical decay rate, net of viscous| [1/s]")
    ax.grid(True, which="both", lw=0.3); ax.legend(fontsize=7)
    fig.tight_layout()
    path = figure("standingWave", "standingWave_error_walltime.png")
    save(fig, path, dpi=100)


STUDIES = {"taylorGreen": taylorGreen, "patch": patch, "drop": drop, "standingWave": standingWave}

if __name__ == "__main__":
    for s in sys.argv[1:] or list(STUDIES):
        STUDIES[s]()
