#!/usr/bin/python3
"""Table of the five-model heave study (bench/sloshing/runModels.sh) as Markdown rows.

    /usr/bin/python3 bench/sloshing/summarise.py [WORK]      (WORK: default bench/sloshing/runs)
    /usr/bin/python3 bench/sloshing/summarise.py --enstrophy [WORK]
    /usr/bin/python3 bench/sloshing/summarise.py --csv [WORK]   (rows for plotConvergence.py)

With --enstrophy the table is the split of the enstrophy dissipation instead: QV, Qomega, its part
next to walls Qomega_wall (energyBudget prints it for logs of commit d6892aa and later) and the rest
Qomega - Qomega_wall, over dE, and the wall part's share.

With --csv the rows are comma-separated values with the header CSV_COLUMNS, one per finished run,
the format of docs/sloshing/convergence.csv (bench/sloshing/plotConvergence.py draws it).

For each run folder <tutorial>-<model>-N<N>: particles, steps, sphFoam wall time, wall-guard
corrections and the energy they removed (K - P, = -QN_guard; "?" for a log of a build before the
potential part was booked), and the energyBudget end values over dE (WNF, QV, Qomega, EFS, QN explicit,
QN residual, |QN - QNresidual| at the end and its largest value over the run, from
postProcessing/energy/0/energy.dat); a run that did not finish gets its error line."""
import pathlib
import re
import sys

args = [a for a in sys.argv[1:] if a not in ("--enstrophy", "--csv")]
enstrophy = "--enstrophy" in sys.argv[1:]
csv = "--csv" in sys.argv[1:]
CSV_COLUMNS = ("tutorial,model,N,endTime,fluid,wall,steps,wallTime,WNF,QV,Qomega,Qomega_wall,EFS,QN,"
               "QNresidual,Qtotal,gap,source")
work = pathlib.Path(args[0] if args else pathlib.Path(__file__).parent / "runs")


def runs(key=None):
    """(tutorial, model, N, case folder, log.sphFoam text) of each run folder <tutorial>-<model>-N<N>."""
    for run in sorted(work.glob("*-N*"), key=key):
        m = re.match(r"(heaveSloshing[23]D)-(\w+)-N([0-9.]+)$", run.name)
        if not m:
            continue
        tutorial, model, n = m.groups()
        case = run / "tutorials" / f"{tutorial}-{model}"
        log = (case / "log.sphFoam").read_text() if (case / "log.sphFoam").exists() else ""
        yield tutorial, model, n, case, log


def budgetText(case):
    """The case's log.energyBudget ("" if energyBudget did not run)."""
    path = case / "log.energyBudget"
    return path.read_text() if path.exists() else ""


def summaryValues(budget, keys):
    """The end values over dE that energyBudget's summary (log.energyBudget text) prints for keys."""
    values = {}
    for key in keys:
        hit = re.search(rf"^\s+{key}\s+(-?[0-9.eE+-]+)", budget, re.M)
        values[key] = float(hit[1]) if hit else float("nan")
    return values


def enstrophyTable():
    print("| tutorial | model | N | wall time [s] | QV/dE | Qomega/dE | Qomega_wall/dE | next to walls | Qomega - Qomega_wall [dE] |")
    print("|" + " --- |" * 9)
    for tutorial, model, n, case, log in runs(key=lambda r: (float(r.name.rsplit("-N", 1)[1]), r.name)):
        budget = budgetText(case)
        end = re.search(r"End: (\d+) steps in ([0-9.]+) s", log)
        v = summaryValues(budget, ("QV", "Qomega", "Qomega_wall"))
        if not end or v["Qomega"] != v["Qomega"]:
            print(f"| {tutorial} | {model} | {n} | {'did not finish' if not end else 'no budget'} |")
            continue
        share = 100 * v["Qomega_wall"] / v["Qomega"] if v["Qomega"] else float("nan")
        print(f"| {tutorial} | {model} | {n} | {float(end[2]):.0f} | {v['QV']:.3g} | {v['Qomega']:.3g} | {v['Qomega_wall']:.3g} | "
              f"{share:.1f} % | {v['Qomega'] - v['Qomega_wall']:.3g} |")


def csvTable():
    """One CSV row per finished run (values over dE; wallTime in s; source: the WORK folder)."""
    print(CSV_COLUMNS)
    keys = ("WNF", "QV", "Qomega", "Qomega_wall", "EFS", "QN", "QNresidual", "Qtotal")
    for tutorial, model, n, case, log in runs():
        parts = re.search(r"(\d+) fluid \+ (\d+) wall", log)
        end = re.search(r"End: (\d+) steps in ([0-9.]+) s", log)
        budget = budgetText(case)
        span = re.search(r"from t = \S+ to (\S+) s", budget)
        closure = re.search(r"\|QN - QNresidual\| / dE = ([0-9.eE+-]+)", budget)
        if not (parts and end and span and closure):
            continue
        v = summaryValues(budget, keys)
        print(",".join([tutorial, model, n, span[1], parts[1], parts[2], end[1], f"{float(end[2]):.0f}"]
                       + [f"{v[k]:.4g}" for k in keys] + [f"{float(closure[1]):.3g}", str(work)]))


if enstrophy:
    enstrophyTable()
    sys.exit(0)
if csv:
    csvTable()
    sys.exit(0)
print("| tutorial | model | N | particles (fluid + wall) | steps | wall time [s] | guard corrections | guard energy [J] | "
      "WNF/dE | QV/dE | Qomega/dE | EFS/dE | QN/dE | QNres/dE | abs(QN - QNres)/dE | max over the run |")
print("|" + " --- |" * 16)


def largestGap(case, dE):
    """max |QN - QNresidual| / dE over the rows of the energy object's file (None without it)."""
    files = sorted(case.glob("postProcessing/energy/*/energy.dat"))
    if not files or not dE:
        return None
    columns, worst = None, 0.0
    for line in files[0].read_text().splitlines():
        if line.startswith("# time"):
            columns = line.split()[1:]
        elif line and not line.startswith("#") and columns:
            row = line.split()
            worst = max(worst, abs(float(row[columns.index("QN")]) - float(row[columns.index("QNresidual")])))
    return worst / dE

for tutorial, model, n, case, log in runs():
    parts = re.search(r"(\d+) fluid \+ (\d+) wall", log)
    particles = f"{parts[1]} + {parts[2]}" if parts else "?"
    end = re.search(r"End: (\d+) steps in ([0-9.]+) s", log)
    guard = re.search(r"Wall guard: (\d+) corrections", log)
    removed = re.search(r"energy removed ([0-9.eE+-]+) J = -QN_guard", log)
    removed = f"{float(removed[1]):.3g}" if removed else ("0" if not guard else "?")
    if not end:
        error = [l for l in log.splitlines() if "error" in l]
        print(f"| {tutorial} | {model} | {n} | {particles} | failed | | | {error[-1] if error else 'did not finish'} |")
        continue
    budget = budgetText(case)
    values = summaryValues(budget, ("WNF", "QV", "Qomega", "EFS", "QN", "QNresidual"))
    closure = re.search(r"\|QN - QNresidual\| / dE = ([0-9.eE+-]+)", budget)
    dE = re.search(r"dE = .* = ([0-9.eE+-]+) J", budget)
    worst = largestGap(case, float(dE[1]) if dE else None)
    print(f"| {tutorial} | {model} | {n} | {particles} | {end[1]} | {float(end[2]):.0f} | {guard[1] if guard else 0} | {removed} | "
          + " | ".join(f"{values[k]:.3g}" for k in ("WNF", "QV", "Qomega", "EFS", "QN", "QNresidual"))
          + (f" | {float(closure[1]):.3g}" if closure else " | ?")
          + (f" | {worst:.3g} |" if worst is not None else " | ? |"))
