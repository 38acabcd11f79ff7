#!/usr/bin/env python3
"""Table of the five-model heave study (bench/sloshing/runModels.sh) as Markdown rows.

    etc/python bench/sloshing/summarise.py [WORK]      (WORK: default bench/sloshing/runs)
    etc/python bench/sloshing/summarise.py --enstrophy [WORK]
    etc/python bench/sloshing/summarise.py --csv [--cfl X] [WORK]   (rows for plotConvergence.py)

With --enstrophy the table is the split of the enstrophy dissipation instead: QV, Qomega, its part
next to walls Qomega_wall (energyBudget prints it for logs of commit d6892aa and later) and the rest
Qomega - Qomega_wall, over dE, and the wall part's share; then the LES eddy viscosity's parts
QV_eddy and Qomega_eddy ("-" for logs before commit 8b4d85b, or without LES).

With --csv the rows are comma-separated values with the header CSV_COLUMNS, one per finished run,
the format bench/sloshing/plotConvergence.py draws (as it draws the study.csv of Allstudy). Its cfl
column is the Courant number the log's start line names; the log of an older build (its start line
ends at writeInterval) gets the --cfl value, or else the case's system/controlDict one.

For each run folder <tutorial>-<model>-N<N>: particles, steps, sphFoam wall time, wall-guard
corrections and the energy they removed (K - P, = -QN_guard; "?" for a log of a build before the
potential part was booked), and the energyBudget end values over dE (WNF, QV, Qomega, EFS, QN explicit,
QN residual, |QN - QNresidual| at the end and its largest value over the run, from
postProcessing/energy/<t0>/energy.dat); a run that did not finish gets its error line.

A run continued in segments (stopped by a signal, then `startFrom latestTime`) is added up over
its logs log.sphFoam and log.sphFoam.<k>: steps, wall time and guard corrections are summed over
the segments from step 0 to the end; where a segment has sphFoam's run summary
(postProcessing/solverPerformance/<startTime>/runSummary.json) its steps and wall time come from it. A stop line of a build before the stop line named its wall
time has its segment's time estimated from the segment's last progress line (steps over the
particle-steps rate), and so has a segment killed without a stop line, up to the step the next
segment starts from (its guard count is then unknown, "?"); the table marks such a wall time
with "~"."""
import os
import pathlib
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "plot"))
import sphCase  # noqa: E402

argv = sys.argv[1:]
cflDefault = None   # --cfl X: the Courant number of logs that do not name it
if "--cfl" in argv:
    k = argv.index("--cfl")
    cflDefault = argv[k + 1]
    del argv[k:k + 2]
args = [a for a in argv if a not in ("--enstrophy", "--csv")]
enstrophy = "--enstrophy" in argv
csv = "--csv" in argv
CSV_COLUMNS = ("tutorial,model,N,endTime,fluid,wall,steps,wallTime,WNF,QV,Qomega,Qomega_wall,EFS,QN,"
               "QNresidual,Qtotal,gap,cfl,source")
work = pathlib.Path(args[0] if args else pathlib.Path(__file__).parent / "runs")


def runs(key=None):
    """(tutorial, model, N, case folder, log.sphFoam text) of each run folder <tutorial>-<model>-N<N>."""
    for run in sorted(work.glob("*-N*"), key=key):
        m = re.match(r"(heaveSloshing[23]D)-(\w+)-N([0-9.]+)$", run.name)
        if not m:
            continue
        tutorial, model, n = m.groups()
        case = run / "tutorials" / f"{tutorial}-{model}"
        yield tutorial, model, n, case, solverRun(case)


def estimateWall(seg, toStep=None):
    """Sets seg's wall time, estimated from its last progress line: the steps from its start to
    toStep (default: that line's step) at the line's particle-steps rate."""
    fluid = re.search(r"(\d+) fluid \+", seg["text"])
    last = re.findall(r"step (\d+) .* ([0-9.eE+]+) particle-steps/s", seg["text"])
    if fluid and last:
        steps = (int(last[-1][0]) if toStep is None else toStep) - seg["start"]
        seg["wall"] = steps * int(fluid[1]) / float(last[-1][1])
        seg["estimated"] = True


def segments(case):
    """The sphFoam runs in the case's logs, one dict each (start step, end step, wall time, ...),
    by start step; a segment found in two logs (a log joined by hand) is taken once."""
    found = {}
    for path in sorted(case.glob("log.sphFoam*")):
        for text in re.split(r"^(?=sphFoam: \dD, model )", path.read_text(), flags=re.M):
            start = re.search(r"^Starting from time \S+ \(step (\d+)\)", text, re.M)
            if not start:
                continue
            seg = {"start": int(start[1]), "text": text, "finished": False, "estimated": False,
                   "end": None, "wall": None}
            end = re.search(r"^End: (\d+) steps in ([0-9.]+) s", text, re.M)
            stop = re.search(r"stopped by \S+ at time \S+ \(step (\d+)(?:, \d+ steps in ([0-9.]+) s wall time)?\)", text)
            if end:
                seg.update(finished=True, end=seg["start"] + int(end[1]), wall=float(end[2]))
            elif stop:
                seg["end"] = int(stop[1])
                if stop[2]:
                    seg["wall"] = float(stop[2])
                else:   # older build: the last progress line's rate gives the time to its step
                    estimateWall(seg)
            if seg["start"] not in found or (seg["end"] or -1) > (found[seg["start"]]["end"] or -1):
                found[seg["start"]] = seg
    segs = [found[k] for k in sorted(found)]
    # sphFoam's run summaries (runSummary.json, one per segment) give the exact step and wall time.
    summaries = {r["startStep"]: r for r in sphCase.run_summaries(str(case))}
    for seg in segs:
        r = summaries.get(seg["start"])
        if r:
            seg.update(end=r["step"], wall=r["wallTime"], finished=r["status"] == "finished", estimated=False)
    # A segment killed without a stop line (SIGKILL, a lost machine) ends where the next one, started
    # from its last written time folder, begins; its time to there is estimated from its rate.
    for seg, following in zip(segs, segs[1:]):
        if seg["end"] is None and following["start"] > seg["start"]:
            seg["end"] = following["start"]
            estimateWall(seg, following["start"])
    return segs


def solverRun(case):
    """The whole sphFoam run of a case, its segments added up: a dict with the first segment's
    header text ("" without a log), finished, steps, wall (None if unknown), estimated (a segment's
    wall time is an estimate), guard corrections and energy (None if a segment's is unknown)."""
    segs = segments(case)
    run = {"text": segs[0]["text"] if segs else "", "last": segs[-1]["text"] if segs else "",
           "finished": False, "steps": 0, "wall": 0.0, "estimated": False, "guard": 0, "guardEnergy": 0.0}
    step = 0
    for seg in segs:
        if seg["start"] != step or seg["end"] is None:   # not a continuation of the chain so far
            break
        run["steps"] = seg["end"]
        run["wall"] = None if run["wall"] is None or seg["wall"] is None else run["wall"] + seg["wall"]
        run["estimated"] = run["estimated"] or seg["estimated"]
        guard = re.search(r"Wall guard: (\d+) corrections", seg["text"])
        removed = re.search(r"energy removed ([0-9.eE+-]+) J = -QN_guard", seg["text"])
        # no guard line: the guard never acted, unless an older build's stop did not print it
        counted = guard or seg["finished"] or re.search(r"stopped by \S+ at time \S+ \(step \d+, ", seg["text"])
        run["guard"] = None if run["guard"] is None or not counted else run["guard"] + (int(guard[1]) if guard else 0)
        booked = removed or not guard   # an older build counted corrections without their energy
        run["guardEnergy"] = (None if run["guardEnergy"] is None or not counted or not booked
                              else run["guardEnergy"] + (float(removed[1]) if removed else 0.0))
        run["finished"] = seg["finished"]
        step = seg["end"]
        if seg["finished"]:
            break
    return run


def courantNumber(case, run):
    """The run's CFL: from its log's start line, else --cfl, else the case's controlDict ("?")."""
    named = re.search(r"^Starting from time .*, CFL (\S+)$", run["text"], re.M)
    if named:
        return named[1]
    if cflDefault is not None:
        return cflDefault
    control = case / "system" / "controlDict"
    hit = re.search(r"^\s*cfl\s+([0-9.eE+-]+)\s*;", control.read_text(), re.M) if control.exists() else None
    return f"{float(hit[1]):g}" if hit else "?"


def wallText(run):
    """The run's wall time in s for the tables ("~" marks an estimate, "?" unknown)."""
    return "?" if run["wall"] is None else ("~" if run["estimated"] else "") + f"{run['wall']:.0f}"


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
    print("| tutorial | model | N | wall time [s] | QV/dE | Qomega/dE | Qomega_wall/dE | next to walls | Qomega - Qomega_wall [dE] "
          "| QV_eddy/dE | Qomega_eddy/dE |")
    print("|" + " --- |" * 11)
    for tutorial, model, n, case, run in runs(key=lambda r: (float(r.name.rsplit("-N", 1)[1]), r.name)):
        budget = budgetText(case)
        v = summaryValues(budget, ("QV", "Qomega", "Qomega_wall", "QV_eddy", "Qomega_eddy"))
        if not run["finished"] or v["Qomega"] != v["Qomega"]:
            print(f"| {tutorial} | {model} | {n} | {'did not finish' if not run['finished'] else 'no budget'} |")
            continue
        share = 100 * v["Qomega_wall"] / v["Qomega"] if v["Qomega"] else float("nan")
        print(f"| {tutorial} | {model} | {n} | {wallText(run)} | {v['QV']:.3g} | {v['Qomega']:.3g} | {v['Qomega_wall']:.3g} | "
              f"{share:.1f} % | {v['Qomega'] - v['Qomega_wall']:.3g} | "
              + " | ".join("-" if v[k] != v[k] else f"{v[k]:.3g}" for k in ("QV_eddy", "Qomega_eddy")) + " |")


def csvTable():
    """One CSV row per finished run (values over dE; wallTime in s; source: the WORK folder)."""
    print(CSV_COLUMNS)
    keys = ("WNF", "QV", "Qomega", "Qomega_wall", "EFS", "QN", "QNresidual", "Qtotal")
    for tutorial, model, n, case, run in runs():
        parts = re.search(r"(\d+) fluid \+ (\d+) wall", run["text"])
        budget = budgetText(case)
        span = re.search(r"from t = \S+ to (\S+) s", budget)
        closure = re.search(r"\|QN - QNresidual\| / dE = ([0-9.eE+-]+)", budget)
        if not (parts and run["finished"] and run["wall"] is not None and span and closure):
            continue
        v = summaryValues(budget, keys)
        print(",".join([tutorial, model, n, span[1], parts[1], parts[2], str(run["steps"]), f"{run['wall']:.0f}"]
                       + [f"{v[k]:.4g}" for k in keys] + [f"{float(closure[1]):.3g}", courantNumber(case, run), str(work)]))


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
    """max |QN - QNresidual| / dE over the rows of the energy object's files (None without them).
    A continued run has one file per segment, each integrating from 0 at its start: as energyBudget
    does, a segment's values go on from the earlier segment's row at its start time."""
    folders = sorted(case.glob("postProcessing/energy/*/energy.dat"), key=lambda f: float(f.parent.name))
    if not folders or not dE:
        return None
    joined = []   # (time, QN - QNresidual), the segments joined
    for path in folders:
        columns, rows = None, []
        for line in path.read_text().splitlines():
            if line.startswith("# time"):
                columns = line.split()[1:]
            elif line and not line.startswith("#") and columns:
                row = line.split()
                rows.append((float(row[0]), float(row[columns.index("QN")]) - float(row[columns.index("QNresidual")])))
        if not rows:
            continue
        start = rows[0][0]
        earlier = [r for r in joined if r[0] <= start]
        offset = earlier[-1][1] if earlier else 0.0
        joined = [r for r in earlier if r[0] < start] + [(t, g + offset) for t, g in rows]
    return max(abs(g) for _, g in joined) / dE


for tutorial, model, n, case, run in runs():
    parts = re.search(r"(\d+) fluid \+ (\d+) wall", run["text"])
    particles = f"{parts[1]} + {parts[2]}" if parts else "?"
    guard = "?" if run["guard"] is None else str(run["guard"])
    removed = "?" if run["guardEnergy"] is None else f"{run['guardEnergy']:.3g}"
    if not run["finished"]:
        stopped = re.search(r"stopped by (\S+) at time (\S+) \(step (\d+)", run["last"])
        if stopped:
            print(f"| {tutorial} | {model} | {n} | {particles} | stopped | | | by {stopped[1]} at t = {float(stopped[2]):.3g} s "
                  f"(step {stopped[3]}); startFrom latestTime continues it |")
            continue
        error = [l for l in run["last"].splitlines() if "error" in l]
        print(f"| {tutorial} | {model} | {n} | {particles} | {'failed' if error else 'no end'} | | | "
              f"{error[-1] if error else 'no end line: still running, or killed'} |")
        continue
    budget = budgetText(case)
    values = summaryValues(budget, ("WNF", "QV", "Qomega", "EFS", "QN", "QNresidual"))
    closure = re.search(r"\|QN - QNresidual\| / dE = ([0-9.eE+-]+)", budget)
    dE = re.search(r"dE = .* = ([0-9.eE+-]+) J", budget)
    worst = largestGap(case, float(dE[1]) if dE else None)
    print(f"| {tutorial} | {model} | {n} | {particles} | {run['steps']} | {wallText(run)} | {guard} | {removed} | "
          + " | ".join(f"{values[k]:.3g}" for k in ("WNF", "QV", "Qomega", "EFS", "QN", "QNresidual"))
          + (f" | {float(closure[1]):.3g}" if closure else " | ?")
          + (f" | {worst:.3g} |" if worst is not None else " | ? |"))
