#!/usr/bin/env python3
"""closureGap.py CASE...: the closure gap QN - QNresidual of a run's energy object
(postProcessing/energy/<t0>/energy.dat, one row per step), over dE = 13.59 J (the heave tank's
rho L H (A Omega)^2 / 2; docs/results/heaveSloshing.md), and how it grew: on the steps that ended with a
wall-guard correction (PN_guard != 0) and on the others, and the largest single-step jumps."""
import pathlib
import sys

import numpy as np

dE = 13.5897
for case in sys.argv[1:]:
    f = sorted(pathlib.Path(case).glob("postProcessing/energy/*/energy.dat"))[0]
    header = [l for l in f.read_text().splitlines() if l.startswith("# time")][0].split()[1:]
    a = np.loadtxt(f)
    c = {k: a[:, i] for i, k in enumerate(header)}
    gap = c["QN"] - c["QNresidual"]
    dg = np.diff(gap)
    guard = np.diff(c["QN_guard"]) != 0
    print(f"{case}: t {c['time'][-1]:.4g} s, {len(dg)} steps, WNF/dE {c['WNF'][-1] / dE:.4g}, "
          f"QN/dE {c['QN'][-1] / dE:.5g}, QNres/dE {c['QNresidual'][-1] / dE:.5g}, "
          f"(QN - QNres)/dE {gap[-1] / dE:.3g} (largest |.| {np.abs(gap).max() / dE:.3g}), QN_guard/dE {c['QN_guard'][-1] / dE:.3g}")
    print(f"    on the {guard.sum()} guard steps {dg[guard].sum() / dE:.3g} dE, on the others {dg[~guard].sum() / dE:.3g} dE")
    top = np.argsort(-np.abs(dg))[:5]
    print("    largest steps: " + "; ".join(f"t {c['time'][k + 1]:.4g} s {dg[k] / dE:+.3g}" + (" (guard)" if guard[k] else "")
                                         for k in top))
