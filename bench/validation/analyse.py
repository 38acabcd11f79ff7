"""Analysis of the validation runs of bench/validation/{hydrostatic,damBreak}.sh.

usage: etc/python bench/validation/analyse.py [hydrostatic] [buchner] [front]   (default: all three)
       etc/python bench/validation/analyse.py taylorGreen | patch | drop | standingWave   (cases.py;
       their runs default to bench/validation/runs-cases)
Environment: VAL_WORK (the runs, default bench/validation/runs), VAL_OUT (PNG folder, default docs/results:
the figures go to <VAL_OUT>/<study>/), VAL_MODELS (the models, default "standardSPH deltaSPH"), VAL_CSV (a
folder, e.g. docs/results: each main table is also written as <VAL_CSV>/<study>/<table>.csv, the CSVs that
bench/results/renderTables.py turns into the tables of docs/results/<study>.md).

Reads the cases under $VAL_WORK (default bench/validation/runs), prints markdown tables (the ones
of docs/results/hydrostatic.md and damBreak.md) and writes PNGs into docs/results/<study>/. A case that is missing, unfinished
or failed gets a row saying so, never numbers.
"""
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "etc", "plot"))
import compactPng  # noqa: E402
import sphCase  # noqa: E402

WORK = os.environ.get("VAL_WORK", os.path.join(HERE, "runs"))
OUT = os.environ.get("VAL_OUT", os.path.join(ROOT, "docs", "results"))
CSV_DIR = os.environ.get("VAL_CSV")
REF = os.path.join(ROOT, "etc", "reference")
# VAL_MODELS: the models of the tables (default the two of the solver issue), e.g.
# VAL_MODELS="riemannSPH rhodSPH deltaStarSPH"
MODELS = os.environ.get("VAL_MODELS", "standardSPH deltaSPH").split()
COLOURS = {"standardSPH": "tab:red", "deltaSPH": "tab:blue", "riemannSPH": "tab:green", "rhodSPH": "tab:purple",
           "deltaStarSPH": "tab:orange"}
MARKERS = ["o", "s", "^", "D"]


# ----------------------------------------------------------------------------- case bookkeeping
def read_props(case):
    """rho0, |g|, c0 from constant/physicalProperties (simple 'key value;' lines)."""
    text = open(os.path.join(case, "constant", "physicalProperties")).read()
    text = re.sub(r"//.*", "", text)
    rho0 = float(re.search(r"\brho0\s+([^;]+);", text).group(1))
    c0 = float(re.search(r"\bc0\s+([^;]+);", text).group(1))
    g = [float(v) for v in re.search(r"\bg\s+\(([^)]*)\)", text).group(1).split()]
    log = os.path.join(case, "log.sphFoam")   # the sound speed of the run (-set c0=... overrides the file)
    if os.path.isfile(log):
        m = re.search(r"c0 = ([0-9.eE+-]+) m/s", open(log).readline())
        if m:
            c0 = float(m.group(1))
    return rho0, math.sqrt(sum(v * v for v in g)), c0


def case_info(case):
    """Particles, steps, wall time and run.info of one case; status 'done', 'running', 'failed' or 'missing'."""
    info = {"case": case, "status": "missing"}
    if not os.path.isdir(case):
        return info
    try:
        setup = open(os.path.join(case, "log.caseSetup")).read()
        info["fluid"] = int(re.search(r"fluid particles\s+(\d+)", setup).group(1))
        info["walls"] = int(re.search(r"wall particles\s+(\d+)", setup).group(1))
        info["dx"] = float(re.search(r"\n\s*dx\s+([0-9.eE+-]+)", setup).group(1))
    except (OSError, AttributeError):
        return info
    run = {}
    if os.path.isfile(os.path.join(case, "run.info")):
        for line in open(os.path.join(case, "run.info")):
            if "=" in line:
                k, v = line.strip().split("=", 1)
                run[k] = v
    info["run"] = run
    log = os.path.join(case, "log.sphFoam")
    lines = open(log).read().splitlines() if os.path.isfile(log) else []
    summary = sphCase.run_summary(case)   # sphFoam's runSummary.json
    if summary and summary["status"] == "finished":
        info.update(status="done", steps=summary["steps"], wall=summary["wallTime"],
                    us=summary["usPerParticlePerStage"] or 0.0)
    elif (summary and summary["status"] == "failed") or run.get("failed") or any("error" in l for l in lines[-3:]):
        info.update(status="failed", message=lines[-1] if lines else "")
    else:
        info["status"] = "running"
    info["threads"] = run.get("threads", "?")
    return info


def cases(study, res):
    return [(m, n, case_info(os.path.join(WORK, study, "%s-N%d" % (m, n)))) for n in res for m in MODELS]


def not_done(info):
    s = info["status"]
    if s == "failed":
        return "failed: " + info.get("message", "").split("error: ")[-1][:80]
    if s == "running":
        return "not finished (killed or still running)"
    return "not run"


def fmt(v, digits=3):
    return "%.*g" % (digits, v)


def pct(v, digits=3):
    return "%.*g %%" % (digits, 100 * v)


def figure(study, name):
    """The path of a figure: <VAL_OUT>/<study>/<name>."""
    folder = os.path.join(OUT, study)
    os.makedirs(folder, exist_ok=True)
    return os.path.join(folder, name)


def save(fig, path, dpi=100):
    """Writes the figure, closes it, and fits it under the 40 KB of a docs file (compactPng)."""
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    compactPng.fit(path)
    print("wrote", os.path.relpath(path, ROOT))


def table(header, rows, csv_name=None):
    """A markdown table; with VAL_CSV set and a csv_name ("study/table.csv") also that CSV."""
    if CSV_DIR and csv_name:
        import csv
        path = os.path.join(CSV_DIR, csv_name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            w.writerows([[str(c) for c in r] for r in rows])
        print("wrote", os.path.relpath(path, ROOT), file=sys.stderr)
    out = ["| " + " | ".join(header) + " |", "|" + "|".join(" --- " for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def cost_plot(path, title, ylabel, points):
    """Log-log error against wall time: points = {model: [(wall, error, label)]}."""
    fig, ax = plt.subplots(figsize=(5.2, 3.8))
    for model in MODELS:
        pts = sorted(points.get(model, []))
        if not pts:
            continue
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", color=COLOURS[model], lw=1, label=model)
        for k, (w, e, lab) in enumerate(pts):
            ax.plot(w, e, MARKERS[k % len(MARKERS)], color=COLOURS[model], ms=6)
            ax.annotate(lab, (w, e), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time [s] (2 threads, shared machine)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, path, dpi=100)


# ----------------------------------------------------------------------------- hydrostatic
def hydrostatic_end(case, dx, H=1.0):
    """RMS, mean and bottom-row (y < dx) mean of (p - rho0 g (H - y)) / rho0 g H at the last time."""
    rho0, g, c0 = read_props(case)
    t, folder = sphCase.time_folders(case)[-1]
    d = sphCase.read_particles(folder)
    fl = d["kind"] == 0
    y, p = d["position"][fl, 1], d["pressure"][fl]
    e = (p - rho0 * g * (H - y)) / (rho0 * g * H)
    return c0, t, math.sqrt(np.mean(e * e)), float(np.mean(e)), float(np.mean(e[y < dx]))


def hydrostatic():
    res = [20, 40, 80]
    H = 1.0
    rows, hist_rows, env_rows, points, histories = [], [], [], {}, {}
    diag = []
    root = os.path.join(WORK, "hydrostatic")
    for name in sorted(os.listdir(root)) if os.path.isdir(root) else []:
        m = re.match(r"(\w+)-N(\d+)-c0([0-9.]+)$", name)
        if not m:
            continue
        info = case_info(os.path.join(root, name))
        if info["status"] != "done":
            diag.append([m.group(1), m.group(2), m.group(3), "", "", "", not_done(info), "", ""])
            continue
        c0, t, rms, mean, bottom = hydrostatic_end(info["case"], info["dx"], H)
        diag.append([m.group(1), m.group(2), "%g" % c0, "%.4g" % (9.81 * H / c0 ** 2), info["steps"],
                     "%.0f" % info["wall"], pct(rms), pct(mean), pct(bottom)])
        base = case_info(os.path.join(root, "%s-N%s" % (m.group(1), m.group(2))))
        if base["status"] == "done":
            c0, t, rms, mean, bottom = hydrostatic_end(base["case"], base["dx"], H)
            diag.append([m.group(1), m.group(2), "%g" % c0, "%.4g" % (9.81 * H / c0 ** 2), base["steps"],
                         "%.0f" % base["wall"], pct(rms), pct(mean), pct(bottom)])
    for model, N, info in cases("hydrostatic", res):
        if info["status"] != "done":
            rows.append([model, N, "", "", "", "", not_done(info), "", "", "", "", ""])
            continue
        case = info["case"]
        rho0, g, c0 = read_props(case)
        hist = []
        for t, folder in sphCase.time_folders(case):
            d = sphCase.read_particles(folder)
            fl = d["kind"] == 0
            y, p = d["position"][fl, 1], d["pressure"][fl]
            e = (p - rho0 * g * (H - y)) / (rho0 * g * H)
            u = d["velocity"][fl]
            m = d["mass"][fl]
            ek = 0.5 * np.sum(m * np.sum(u * u, axis=1))
            ep = np.sum(m) * g * H / 2
            hist.append(dict(t=t, step=int(d["step"]), rms=math.sqrt(np.mean(e * e)), mean=float(np.mean(e)),
                             ek=ek, ekn=ek / ep, umax=float(np.sqrt(np.max(np.sum(u * u, axis=1)))) / math.sqrt(g * H),
                             ytop=float(y.max()), bottom=float(np.mean(e[y < info["dx"]]))))
        # error profile at the end: mean over each lattice row (bins of dx in y)
        rows_y = np.floor(y / info["dx"]).astype(int)
        ks = np.unique(rows_y)
        hist[-1]["profile"] = (np.array([y[rows_y == k].mean() for k in ks]),
                               np.array([e[rows_y == k].mean() for k in ks]))
        last = hist[-1]
        # The vertical acoustic mode (period ~ 4H/c0) seen in the per-step fluid momentum of the
        # conservation function object: envelope max |P_y| over each tenth of the run / (M sqrt(gH)).
        cons = sphCase.latest_dat(case, "conservation")
        tc, py = cons["time"], cons["momentum_y"]
        mass = float(cons["mass"][0])
        edges = np.linspace(0.0, tc[-1], 11)
        env = [float(np.abs(py[(tc >= lo) & (tc <= hi)]).max()) / (mass * math.sqrt(g * H))
               for lo, hi in zip(edges[:-1], edges[1:])]
        last["envelope"] = env
        histories[(model, N)] = hist
        rows.append([model, N, "%d + %d" % (info["fluid"], info["walls"]), info["steps"], "%.0f" % info["wall"],
                     info["threads"], pct(last["rms"]), pct(last["mean"]),
                     "%.2g-%.2g %%" % (100 * min(h["rms"] for h in hist[6:]), 100 * max(h["rms"] for h in hist[6:])),
                     "%.3g" % last["ek"], "%.2e" % last["ekn"], "%.2e" % last["umax"]])
        points.setdefault(model, []).append((info["wall"], last["rms"], "H/dx=%d" % N))
        hist_rows.append([model, N] + [pct(h["rms"], 2) for h in hist[1:]])
        env_rows.append([model, N, "%.3g" % (tc[-1] * math.sqrt(g / H))] + ["%.1e" % v for v in env])
    print("\n### Hydrostatic tank: errors at the last time (>= 20 000 steps)\n")
    print(table(["model", "H/dx", "particles (fluid + wall)", "steps", "wall time [s]", "threads",
                 "RMS (p - rho0 g (H-y)) / rho0 g H", "mean error", "RMS range, written times 6/10-10/10",
                 "EK [J/m]", "EK / (M g H/2)",
                 "max abs(u) / sqrt(gH)"], rows, "hydrostatic/end.csv"))
    if hist_rows:
        n = max(len(r) for r in hist_rows) - 2
        print("\n### Hydrostatic tank: RMS error at each written time (k/10 of the run)\n")
        print(table(["model", "H/dx"] + ["%d/10" % (k + 1) for k in range(n)], hist_rows, "hydrostatic/history.csv"))
        print("\n### Hydrostatic tank: vertical acoustic mode, max abs(P_y) / (M sqrt(gH)) over each tenth of the run\n")
        print(table(["model", "H/dx", "run length t sqrt(g/H)"] + ["%d/10" % (k + 1) for k in range(10)], env_rows,
                    "hydrostatic/acoustic.csv"))
        print("\nbottom row (y < dx) mean error and top particle centre at the end:")
        for (model, N), hist in histories.items():
            print("  %-12s H/dx=%-3d bottom-row mean error %s, top centre y = %.4f m (initial %.4f)"
                  % (model, N, pct(hist[-1]["bottom"]), hist[-1]["ytop"], hist[0]["ytop"]))
    if diag:
        print("\n### Hydrostatic tank, diagnostic: the same 20 000 steps with another sound speed\n")
        print(table(["model", "H/dx", "c0 [m/s]", "g H / c0^2", "steps", "wall time [s]", "RMS error", "mean error",
                     "bottom-row mean error"], diag))
    os.makedirs(OUT, exist_ok=True)
    cost_plot(figure("hydrostatic", "hydrostatic_error_walltime.png"),
              "Hydrostatic tank, >= 20 000 steps", r"RMS $(p - \rho_0 g (H-y))/\rho_0 g H$", points)
    if histories:
        fig, axes = plt.subplots(2, len(MODELS), figsize=(4.25 * len(MODELS), 6), sharex=True, sharey="row", squeeze=False)
        for (model, N), hist in histories.items():
            k = res.index(N)
            ts = [h["t"] * math.sqrt(9.81 / H) for h in hist]
            axes[0, MODELS.index(model)].plot(ts[1:], [h["rms"] for h in hist[1:]],
                                              MARKERS[k] + "-", ms=4, lw=1, label="H/dx = %d" % N)
            tm = np.linspace(0, ts[-1], 11)
            axes[1, MODELS.index(model)].plot(0.5 * (tm[1:] + tm[:-1]), hist[-1]["envelope"],
                                              MARKERS[k] + "-", ms=4, lw=1, label="H/dx = %d" % N)
        for j, model in enumerate(MODELS):
            axes[0, j].set_title(model, fontsize=9)
            for ax in axes[:, j]:
                ax.set_yscale("log")
                ax.grid(True, which="both", lw=0.3)
                ax.legend(fontsize=7)
            axes[1, j].set_xlabel(r"$t\sqrt{g/H}$")
        axes[0, 0].set_ylabel("RMS pressure error / rho0 g H")
        axes[1, 0].set_ylabel("max |P_y| / (M sqrt(gH)) per tenth")
        fig.tight_layout()
        path = figure("hydrostatic", "hydrostatic_error_history.png")
        save(fig, path, dpi=100)
        fig, ax = plt.subplots(figsize=(5, 4))
        for (model, N), hist in sorted(histories.items(), key=lambda kv: (kv[0][0], kv[0][1])):
            yy, ee = hist[-1]["profile"]
            ax.plot(100 * ee, yy / H, {20: ":", 40: "--", 80: "-"}.get(N, "-"), color=COLOURS[model], lw=1.2,
                    label="%s H/dx=%d" % (model, N))
        ax.axvline(0, color="k", lw=0.5)
        ax.set_xlabel("row-mean (p - rho0 g (H - y)) / rho0 g H [%] at the end")
        ax.set_ylabel("y / H")
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        path = figure("hydrostatic", "hydrostatic_error_profile.png")
        save(fig, path, dpi=100)


# ----------------------------------------------------------------------------- Buchner wall pressure
def moving_average(t, f, width):
    """Centred running mean over [t - width/2, t + width/2] (time-weighted, trapezoidal; the
    window is cut at the ends of the record)."""
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(t))])
    lo = np.clip(t - width / 2, t[0], t[-1])
    hi = np.clip(t + width / 2, t[0], t[-1])
    return (np.interp(hi, t, cum) - np.interp(lo, t, cum)) / np.maximum(hi - lo, 1e-300)


def penetration(info, xmax, ymin=0.0, xmin=0.0):
    """Fluid particles whose centre is beyond a wall face (inside the wall layers), per written time:
    [(t, count, deepest in dx)]; faces x = xmin, x = xmax, y = ymin (the tank top is never reached)."""
    out = []
    for t, folder in sphCase.time_folders(info["case"]):
        d = sphCase.read_particles(folder)
        fl = d["kind"] == 0
        x, y = d["position"][fl, 0], d["position"][fl, 1]
        depth = np.maximum.reduce([ymin - y, x - xmax, xmin - x])
        inside = depth > 0
        out.append((t, int(inside.sum()), float(depth.max()) / info["dx"] if inside.any() else 0.0))
    return out


def penetration_table(study, res, xmax, scale, label):
    rows = []
    for model, N, info in cases(study, res):
        if info["status"] not in ("done", "failed"):
            continue
        pen = penetration(info, xmax)
        first = [p for p in pen if p[1] > 0]
        worst = max(pen, key=lambda p: p[2])
        rows.append([model, N, info["status"], "%.2f" % (first[0][0] * scale) if first else "never",
                     max(p[1] for p in pen), "%.2f" % worst[2], "%.2f" % (worst[0] * scale), pen[-1][1]])
    print("\nFluid particles with their centre beyond a wall face (inside the wall layers), at the written times:\n")
    print(table(["model", label, "status", "first seen at " + ("t sqrt(g/H)" if study == "buchner" else "T"),
                 "max count", "deepest [dx]", "deepest at", "count at the end"], rows))


def buchner():
    res = [25, 50, 100]
    H = 0.3
    _, ref = sphCase.read_reference(os.path.join(REF, "buchner_2002_wall_pressure_y0p2H.csv"))
    ref = ref[np.argsort(ref[:, 0], kind="stable")]   # the digitised points are not all in time order
    win = (ref[:, 0] >= 3.0) & (ref[:, 0] <= 7.5)
    rows, points, curves = [], {}, {}
    for model, N, info in cases("buchner", res):
        if info["status"] != "done":
            row = [model, N, "", "", "", "", not_done(info), "", "", "", "", ""]
            probe = os.path.join(info["case"], "postProcessing", "wallProbe")
            if info["status"] == "failed" and os.path.isdir(probe):
                # what the record holds up to the failure: impact time and peak only
                rho0, g, c0 = read_props(info["case"])
                d = sphCase.latest_dat(info["case"], "wallProbe")
                T = d["time"] * math.sqrt(g / H)
                P = d["p_0"] / (rho0 * g * H)
                above = np.nonzero(P > 0.1)[0]
                row = [model, N, "%d + %d" % (info["fluid"], info["walls"]), "", "", info["threads"],
                       ("%.2f" % T[above[0]]) if above.size else "",
                       "%.2f (until the failure)" % P.max(), "",
                       "failed at t sqrt(g/H) = %.2f: %s" % (T[-1], info.get("message", "").split("error: ")[-1][:60] + "..."),
                       "", ""]
                curves[(model, N)] = (T, P, moving_average(T, P, 0.1))
            rows.append(row)
            continue
        rho0, g, c0 = read_props(info["case"])
        d = sphCase.latest_dat(info["case"], "wallProbe")
        T = d["time"] * math.sqrt(g / H)
        P = d["p_0"] / (rho0 * g * H)
        T, idx = np.unique(T, return_index=True)
        P = P[idx]
        Ps = moving_average(T, P, 0.1)
        above = np.nonzero(P > 0.1)[0]
        impact = T[above[0]] if above.size else float("nan")
        mad_raw = float(np.mean(np.abs(np.interp(ref[win, 0], T, P) - ref[win, 1])))
        mad_s = float(np.mean(np.abs(np.interp(ref[win, 0], T, Ps) - ref[win, 1])))
        w = (T >= 3.0) & (T <= 7.5)
        noise = float(np.sqrt(np.mean((P[w] - Ps[w]) ** 2)))
        curves[(model, N)] = (T, P, Ps)
        rows.append([model, N, "%d + %d" % (info["fluid"], info["walls"]), info["steps"], "%.0f" % info["wall"],
                     info["threads"], "%.2f" % impact, "%.2f" % float(P.max()), "%.2f" % float(Ps.max()),
                     "%.3f" % mad_raw, "%.3f" % mad_s, "%.3f" % noise])
        points.setdefault(model, []).append((info["wall"], mad_s, "H/dx=%d" % N))
    print("\n### Dam break (Buchner 2002), wall pressure at y = 0.2H\n")
    late = np.nonzero((ref[:, 1] > 0.1) & (ref[:, 0] > 2.0))[0][0]
    print("Experiment (digitised points): first p/(rho g H) > 0.1 after the pre-impact scatter (+-0.16 for"
          " t sqrt(g/H) < 2.3) at t sqrt(g/H) = %.2f (previous point %.2f at %.2f); peak %.2f at %.2f\n"
          % (ref[late, 0], ref[late - 1, 1], ref[late - 1, 0], ref[:, 1].max(), ref[np.argmax(ref[:, 1]), 0]))
    print(table(["model", "H/dx", "particles (fluid + wall)", "steps", "wall time [s]", "threads",
                 "impact t sqrt(g/H)", "peak p/(rho g H) raw", "peak, smoothed 0.1", "mean abs diff raw",
                 "mean abs diff smoothed", "noise RMS (p - smoothed)"], rows, "damBreak/buchner.csv"))
    penetration_table("buchner", res, 1.61, math.sqrt(9.81 / H), "H/dx")
    os.makedirs(OUT, exist_ok=True)
    cost_plot(figure("damBreak", "buchner_error_walltime.png"),
              "Dam break wall pressure, 3 <= t sqrt(g/H) <= 7.5",
              "mean abs(p_sim - p_exp) / rho g H (smoothed 0.1)", points)
    fig, axes = plt.subplots(len(res), 1, figsize=(7, 2.3 * len(res)), sharex=True)
    for ax, N in zip(axes, res):
        ax.plot(ref[:, 0], ref[:, 1], "ko", ms=3, label="Buchner 2002", zorder=5)
        for model in MODELS:
            if (model, N) in curves:
                T, P, Ps = curves[(model, N)]
                # raw probe as its min-max envelope over bins of 0.02 in t sqrt(g/H) (small PNGs)
                b = np.floor(T / 0.02).astype(int)
                edges = np.nonzero(np.diff(b))[0] + 1
                lo = np.minimum.reduceat(P, np.r_[0, edges])
                hi = np.maximum.reduceat(P, np.r_[0, edges])
                tb = T[np.r_[0, edges]]
                ax.fill_between(tb, lo, hi, color=COLOURS[model], alpha=0.25, lw=0)
                ax.plot(T, Ps, "-", color=COLOURS[model], lw=1.2, label=model + " (smoothed 0.1)")
        ax.set_ylim(-0.5, 2.5)
        ax.set_xlim(0, 8)
        ax.axvspan(3, 7.5, color="0.9", zorder=0)
        ax.set_ylabel("p/(rho g H)")
        ax.set_title("H/dx = %d (shaded: raw probe, min-max over 0.02)" % N, fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
    axes[-1].set_xlabel(r"$t\sqrt{g/H}$")
    fig.tight_layout()
    fig.subplots_adjust(left=0.11)
    buchner_corner(res, H)
    path = figure("damBreak", "buchner_wall_pressure.png")
    save(fig, path, dpi=75)


def buchner_corner(res, H):
    """The downstream bottom corner of the finest failed run: the impact time and the last good state."""
    for model, N, info in reversed(cases("buchner", res)):
        if info["status"] != "failed":
            continue
        folders = sphCase.time_folders(info["case"])
        picks = [f for f in folders if abs(f[0] - 0.45) < 1e-9] + [folders[-1]]
        fig, axes = plt.subplots(1, len(picks), figsize=(4.2 * len(picks), 4), sharey=True)
        for ax, (t, folder) in zip(np.atleast_1d(axes), picks):
            d = sphCase.read_particles(folder)
            x, y = d["position"][:, 0], d["position"][:, 1]
            near = (x > 1.61 - 0.08) & (y < 0.05)
            wall, fl = near & (d["kind"] == 1), near & (d["kind"] == 0)
            ax.scatter(x[wall], y[wall], s=4, c="0.7", lw=0)
            sc = ax.scatter(x[fl], y[fl], s=6, c=d["pressure"][fl] / (1000 * 9.81 * H), cmap="coolwarm",
                            vmin=-5, vmax=5, lw=0)
            inside = fl & ((y < 0) | (x > 1.61))
            ax.plot(x[inside], y[inside], "kx", ms=4, mew=0.8, label="fluid centre inside the wall (%d)" % inside.sum())
            ax.legend(fontsize=7, loc="upper left")
            ax.axhline(0, color="k", lw=0.5)
            ax.axvline(1.61, color="k", lw=0.5)
            ax.set_aspect("equal")
            ax.set_title("%s H/dx=%d, t sqrt(g/H) = %.2f" % (model, N, t * math.sqrt(9.81 / H)), fontsize=8)
            ax.set_xlabel("x [m]")
        np.atleast_1d(axes)[0].set_ylabel("y [m] (grey: wall particles; lines: wall faces)")
        fig.colorbar(sc, ax=axes, shrink=0.8, label="fluid p / (rho g H)")
        path = figure("damBreak", "buchner_corner_%s_N%d.png" % (model, N))
        save(fig, path, dpi=90)
        return


# ----------------------------------------------------------------------------- Martin & Moyce front
def front():
    res = [25, 50, 100]
    a = 0.3
    refs = {}
    for name in ("a1p125in", "a2p25in"):
        _, r = sphCase.read_reference(os.path.join(REF, "martin_moyce_1952_front_%s.csv" % name))
        refs[name] = r
    rows, points, curves = [], {}, {}
    for model, N, info in cases("front", res):
        if info["status"] != "done":
            rows.append([model, N, "", "", "", "", not_done(info), "", "", ""])
            continue
        rho0, g, c0 = read_props(info["case"])
        d = sphCase.latest_dat(info["case"], "front")
        T = d["time"] * math.sqrt(2 * g / a)
        Z = (d["frontConnected"] + info["dx"] / 2) / a   # particle centre + dx/2
        curves[(model, N)] = (T, Z)
        errs = []
        for name, r in refs.items():
            sel = r[:, 0] <= 3.0
            diff = np.interp(r[sel, 0], T, Z) - r[sel, 1]
            errs.append((math.sqrt(np.mean(diff ** 2)), float(np.mean(diff))))
        z3 = float(np.interp(3.0, T, Z))
        rows.append([model, N, "%d + %d" % (info["fluid"], info["walls"]), info["steps"], "%.0f" % info["wall"],
                     info["threads"], "%.3f (%+.3f)" % errs[0], "%.3f (%+.3f)" % errs[1],
                     "%.3f" % math.sqrt((errs[0][0] ** 2 * 5 + errs[1][0] ** 2 * 4) / 9), "%.2f" % z3])
        points.setdefault(model, []).append((info["wall"], math.sqrt((errs[0][0] ** 2 * 5 + errs[1][0] ** 2 * 4) / 9),
                                             "2a/dx=%d" % N))
    print("\n### Dam-break front (Martin & Moyce 1952), T = t sqrt(2g/a) <= 3\n")
    print("Z_sim = (frontConnected + dx/2) / a; RMS (mean) of Z_sim - Z_exp over the experimental points with T <= 3"
          " (a = 1.125 in: %d points, a = 2.25 in: %d points; 'both' pools the two sets)\n"
          % tuple(int(np.sum(r[:, 0] <= 3.0)) for r in refs.values()))
    print(table(["model", "2a/dx", "particles (fluid + wall)", "steps", "wall time [s]", "threads",
                 "a = 1.125 in: RMS (mean)", "a = 2.25 in: RMS (mean)", "both: RMS", "Z_sim at T = 3"], rows,
                "damBreak/front.csv"))
    penetration_table("front", res, 2.4, math.sqrt(2 * 9.81 / a), "2a/dx")
    os.makedirs(OUT, exist_ok=True)
    cost_plot(figure("damBreak", "front_error_walltime.png"), "Dam-break front, T <= 3",
              "RMS Z_sim - Z_exp (both data sets)", points)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(refs["a1p125in"][:, 0], refs["a1p125in"][:, 1], "ko", ms=4, mfc="none", label="M&M a = 1.125 in")
    ax.plot(refs["a2p25in"][:, 0], refs["a2p25in"][:, 1], "ks", ms=4, mfc="none", label="M&M a = 2.25 in")
    styles = {25: ":", 50: "--", 100: "-"}
    for (model, N), (T, Z) in sorted(curves.items()):
        ax.plot(T, Z, styles.get(N, "-"), color=COLOURS[model], lw=1, label="%s 2a/dx=%d" % (model, N))
    ax.axvline(3.0, color="0.6", lw=0.5)
    ax.set_xlim(0, 3.6)
    ax.set_ylim(0.9, 5)
    ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x_{front}/a$")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = figure("damBreak", "front_position.png")
    save(fig, path, dpi=100)


if __name__ == "__main__":
    studies = sys.argv[1:] or ["hydrostatic", "buchner", "front"]
    for s in studies:
        if s in ("taylorGreen", "patch", "drop", "standingWave"):   # the classic cases: cases.py
            import cases  # noqa: E402
            cases.STUDIES[s]()
            continue
        {"hydrostatic": hydrostatic, "buchner": buchner, "front": front}[s]()
