#!/usr/bin/python3
"""Table of the five-model heave study (bench/sloshing/runModels.sh) as Markdown rows.

    /usr/bin/python3 bench/sloshing/summarise.py [WORK]      (WORK: default bench/sloshing/runs)

For each run folder <tutorial>-<model>-N<N>: particles, steps, sphFoam wall time, wall-guard
corrections, and the energyBudget end values over dE (WNF, QV, Qomega, EFS, QN explicit,
QN residual, |QN - QNresidual|); a run that did not finish gets its error line."""
import pathlib
import re
import sys

work = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent / "runs")
print("| tutorial | model | N | particles (fluid + wall) | steps | wall time [s] | guard corrections | "
      "WNF/dE | QV/dE | Qomega/dE | EFS/dE | QN/dE | QNres/dE | abs(QN - QNres)/dE |")
print("|" + " --- |" * 14)
for run in sorted(work.glob("*-N*")):
    m = re.match(r"(heaveSloshing[23]D)-(\w+)-N([0-9.]+)$", run.name)
    if not m:
        continue
    tutorial, model, n = m.groups()
    case = run / "tutorials" / f"{tutorial}-{model}"
    log = (case / "log.sphFoam").read_text() if (case / "log.sphFoam").exists() else ""
    parts = re.search(r"(\d+) fluid \+ (\d+) wall", log)
    particles = f"{parts[1]} + {parts[2]}" if parts else "?"
    end = re.search(r"End: (\d+) steps in ([0-9.]+) s", log)
    guard = re.search(r"Wall guard: (\d+) corrections", log)
    if not end:
        error = [l for l in log.splitlines() if "error" in l]
        print(f"| {tutorial} | {model} | {n} | {particles} | failed | | | {error[-1] if error else 'did not finish'} |")
        continue
    budget = (case / "log.energyBudget").read_text() if (case / "log.energyBudget").exists() else ""
    values = {}
    for key in ("WNF", "QV", "Qomega", "EFS", "QN", "QNresidual"):
        hit = re.search(rf"^\s+{key}\s+(-?[0-9.eE+-]+)", budget, re.M)
        values[key] = float(hit[1]) if hit else float("nan")
    closure = re.search(r"\|QN - QNresidual\| / dE = ([0-9.eE+-]+)", budget)
    print(f"| {tutorial} | {model} | {n} | {particles} | {end[1]} | {float(end[2]):.0f} | {guard[1] if guard else 0} | "
          + " | ".join(f"{values[k]:.3g}" for k in ("WNF", "QV", "Qomega", "EFS", "QN", "QNresidual"))
          + f" | {float(closure[1]):.3g} |" if closure else " | ? |")
