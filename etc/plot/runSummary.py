"""Prints fields of sphFoam's latest run summary of a case, one per line, for shell scripts:

    etc/python etc/plot/runSummary.py CASE steps wallTime usPerParticlePerStage

Exits 1 with a message when the case has no run summary (sphFoam has not run there)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sphCase  # noqa: E402

if len(sys.argv) < 3:
    sys.exit(__doc__)
summary = sphCase.run_summary(sys.argv[1])
if summary is None:
    sys.exit("%s: no postProcessing/solverPerformance/<startTime>/runSummary.json (sphFoam has not run)" % sys.argv[1])
for key in sys.argv[2:]:
    if key not in summary:
        sys.exit("%s: the run summary has no field '%s'" % (sys.argv[1], key))
    print(summary[key])
