#!/usr/bin/env python3
"""gapAlongRun.py CASE...: the closure gap (QN - QNresidual)/dE and WNF/dE of several runs of the
heave tank at the same times (every 0.025 s up to the shortest run's last time, and that time), from
their energy logs (postProcessing/energy/<t0>/energy.dat, restart segments joined by energyBudget's
rule: a later segment's integrals go on from the earlier one's value at its start). For comparing a
run still going, or stopped, with a finished one (docs/results/heaveSloshing.md)."""
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "etc" / "plot"))
import sphCase  # noqa: E402

dE = 13.5897   # the heave tank's rho L H (A Omega)^2 / 2 per metre of width, J


def load(case):
    """Columns time, QN - QNresidual and WNF of the run in CASE, its segments joined."""
    t, gap, wnf = [], [], []
    for f in sorted(pathlib.Path(case).glob("postProcessing/energy/*/energy.dat"), key=lambda p: float(p.parent.name)):
        c = sphCase.read_dat(f)
        g, w = c["QN"] - c["QNresidual"], c["WNF"]
        if t:   # a restart: go on from the earlier segment's value at this segment's start
            g = g + np.interp(c["time"][0], t[-1], gap[-1])
            w = w + np.interp(c["time"][0], t[-1], wnf[-1])
            keep = t[-1] < c["time"][0]
            t[-1], gap[-1], wnf[-1] = t[-1][keep], gap[-1][keep], wnf[-1][keep]
        t.append(c["time"]); gap.append(g); wnf.append(w)
    return np.concatenate(t), np.concatenate(gap), np.concatenate(wnf)


runs = [load(c) for c in sys.argv[1:]]
tmax = min(r[0][-1] for r in runs)
times = [x for x in np.arange(0.025, tmax, 0.025)] + [tmax]
for k, c in enumerate(sys.argv[1:], 1):
    print(f"run {k}: {c}")
print("t [s] | " + " | ".join(f"run {k}: gap, WNF [dE]" for k in range(1, len(runs) + 1)))
for t in times:
    print(f"{t:.4f} | " + " | ".join(f"{np.interp(t, r[0], r[1]) / dE:+.3g}, {np.interp(t, r[0], r[2]) / dE:.3f}" for r in runs))
