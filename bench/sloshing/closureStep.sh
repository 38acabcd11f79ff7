#!/usr/bin/env bash
# The closure's dependence on the time step over the first impacts (docs/results/heaveSloshing.md,
# "Reading"): the heave tank at N = 12.5 for 0.1 s at several CFL numbers, sphFoam only, the
# energy object every step.
#   bench/sloshing/closureStep.sh                        # deltaStarSPH standardSPH rhodSPH, CFL 1 0.5 0.25
#   MODELS=deltaStarSPH CFLS="0.125" ENDTIME=0.3072 bench/sloshing/closureStep.sh
# Runs in $WORK/dt-<model>-c<cfl> (default bench/sloshing/runs-closure), then closureGap.py on each.
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${SPH_BIN:-$root/build/bin}
WORK=${WORK:-$root/bench/sloshing/runs-closure}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
ENDTIME=${ENDTIME:-0.1}
mkdir -p "$WORK"
for model in ${MODELS:-deltaStarSPH standardSPH rhodSPH}; do
    for cfl in ${CFLS:-1 0.5 0.25}; do
        case="$WORK/dt-$model-c$cfl"
        rm -rf "$case" && cp -r "$root/tutorials/heaveSloshing2D" "$case" || exit 1
        (cd "$case" && "$bin/caseSetup" -set dx=0.004 > log.caseSetup 2>&1 &&
            "$bin/sphFoam" -noVTK -set "model=$model" -set "cfl=$cfl" -set "endTime=$ENDTIME" \
                -set "writeInterval=$ENDTIME" ${SOLVER_ARGS:-} > log.sphFoam 2>&1) ||
            { echo "$case: failed: $(tail -n 1 "$case/log.sphFoam")"; continue; }
        "$root/etc/python" "$root/bench/sloshing/closureGap.py" "$case"
    done
done
