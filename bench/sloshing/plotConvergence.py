#!/usr/bin/env python3
"""Convergence of the heave budget with resolution, per model, from summarise.py --csv rows or
from the study.csv of tutorials/heaveSloshing2D/Allstudy (its 2D rows; each model there runs at the
CFL of its closure, so a model is one series whatever its CFL).

    etc/python bench/sloshing/plotConvergence.py OUT.png CSV [CSV ...]

Three panels over the 2D runs of the CSV files (rows of one endTime; the first file's endTime is
taken when they differ): Qtotal/dE against N = H/dx, the enstrophy dissipation away from the walls
(Qomega - Qomega_wall)/dE against N, and Qtotal/dE against the sphFoam wall time. A run whose
closure gap |QN - QNresidual| exceeds 5 % of |Qtotal| is drawn hollow: its budget is not a
measurement at that time step. A later row of the same model, N and CFL replaces an earlier one;
rows at a CFL other than 1 are a series of their own ("<model>, CFL <cfl>"; a CSV without the cfl
column is CFL 1).
Also prints the drawn values as a Markdown table (Qtotal/dE; away-from-wall Qomega/dE; wall time)."""
import csv
import pathlib
import sys

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "etc" / "plot"))
import compactPng  # noqa: E402

if len(sys.argv) < 3:
    sys.exit(__doc__)
out = pathlib.Path(sys.argv[1])


def fromStudy(row):
    """An Allstudy study.csv row in summarise.py's names (None for a 3D row)."""
    if row["case"] != "2D":
        return None
    return dict(row, tutorial="heaveSloshing2D", endTime=row["t end [s]"], wallTime=row["wall time [s]"])


rows = {}
endTime = None
for name in sys.argv[2:]:
    with open(name, newline="") as f:
        for row in csv.DictReader(f):
            study = "case" in row
            row = fromStudy(row) if study else row
            if row is None or row["tutorial"] != "heaveSloshing2D":
                continue
            endTime = endTime or row["endTime"]
            if float(row["endTime"]) == float(endTime):
                cfl = row.get("cfl") or "1"
                series = row["model"] if study or cfl in ("1", "1.0") else f"{row['model']}, CFL {cfl}"
                rows[(series, float(row["N"]))] = row
if not rows:
    sys.exit(f"no 2D rows in {' '.join(sys.argv[2:])}")

order = ["standardSPH", "deltaSPH", "riemannSPH", "rhodSPH", "deltaStarSPH"]
def rank(series):
    """Models in the order of the source's Table I, a model's other CFL after it."""
    model = series.split(",")[0]
    return (order.index(model) if model in order else len(order), series)


models = sorted({m for m, _ in rows}, key=rank)
fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
for model in models:
    colour = f"C{rank(model)[0]}"   # a model's colour at every CFL
    runs = sorted((n, r) for (m, n), r in rows.items() if m == model)
    n = [n for n, _ in runs]
    qtotal = [float(r["Qtotal"]) for _, r in runs]
    bulk = [float(r["Qomega"]) - float(r["Qomega_wall"]) for _, r in runs]
    time = [float(r["wallTime"]) for _, r in runs]
    closed = [abs(float(r["gap"])) <= 0.05 * abs(float(r["Qtotal"])) for _, r in runs]
    for ax, x, y in ((axes[0], n, qtotal), (axes[1], n, bulk), (axes[2], time, qtotal)):
        ax.plot(x, y, "--" if ", CFL" in model else "-", color=colour, label=model)
        for xi, yi, c in zip(x, y, closed):
            ax.plot(xi, yi, "o", color=colour, markerfacecolor=colour if c else "none")
for ax in axes:
    ax.set_xscale("log")
    ax.grid(True, which="both", alpha=0.3)
axes[0].set(xlabel="N = H/dx", ylabel="Qtotal / dE", title=f"total dissipation, t = 0 to {endTime} s")
axes[1].set(xlabel="N = H/dx", ylabel="(Qomega - Qomega_wall) / dE",
            title="enstrophy dissipation away from the walls")
axes[2].set(xlabel="sphFoam wall time [s]", ylabel="Qtotal / dE", title="against run time")
for ax in axes[:2]:
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xticks(sorted({n for _, n in rows}))
    ax.set_xticklabels([f"{n:g}" for n in sorted({n for _, n in rows})])
axes[0].legend(fontsize=8)
fig.text(0.5, 0.005, "hollow: closure gap |QN - QNresidual| above 5 % of |Qtotal|", ha="center", fontsize=8)
fig.tight_layout(rect=(0, 0.03, 1, 1))
resolutions = sorted({n for _, n in rows})
print("| model | " + " | ".join(f"N = {n:g}: Qtotal/dE; Qomega - Qomega_wall [dE]; wall time [s]" for n in resolutions) + " |")
print("|" + " --- |" * (len(resolutions) + 1))
for model in models:
    cells = []
    for n in resolutions:
        r = rows.get((model, n))
        if r is None:
            cells.append("-")
            continue
        mark = "" if abs(float(r["gap"])) <= 0.05 * abs(float(r["Qtotal"])) else " (gap " + r["gap"] + ")"
        cells.append(f"{float(r['Qtotal']):.3g}{mark}; {float(r['Qomega']) - float(r['Qomega_wall']):.2g}; {r['wallTime']}")
    print(f"| {model} | " + " | ".join(cells) + " |")
out.parent.mkdir(parents=True, exist_ok=True)
fig.savefig(out, dpi=110)
compactPng.fit(out)   # docs/ keeps files under 40 KB
print(f"Wrote {out}")
