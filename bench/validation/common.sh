# Shared by the validation scripts (sourced): paths, and runCase, which sets up and runs one
# case unless its run summary says it finished (then it only re-analyses).
set -euo pipefail
VAL_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
SPH_ROOT=$(cd "$VAL_DIR/../.." && pwd)
SPH_BIN=${SPH_BIN:-$SPH_ROOT/build/bin}
VAL_WORK=${VAL_WORK:-$VAL_DIR/runs}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
# Threads sleep instead of spinning at OpenMP barriers: on a shared 2-core machine with other
# work running, libgomp's default spin-waiting made a 3 200-particle run 3-4x slower.
# Set OMP_WAIT_POLICY=active to get the default back.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
MODELS=${MODELS:-"standardSPH deltaSPH"}

for app in caseSetup sphFoam; do
    [ -x "$SPH_BIN/$app" ] || { echo "$(basename "$0"): error: no $SPH_BIN/$app (set SPH_BIN to the bin folder of a build)" >&2; exit 1; }
done

# done CASE: true when the latest run summary of CASE (runSummary.json) says finished.
caseDone() { [ "$("$SPH_ROOT/etc/python" "$SPH_ROOT/etc/plot/runSummary.py" "$1" status 2>/dev/null)" = finished ]; }

# runCase CASE "caseSetup -set args" "sphFoam -set args": the case folder must already hold
# system/ and constant/ (prepared by the caller). Writes log.caseSetup, log.sphFoam and
# run.info (key=value: what the analysis needs that the files do not say).
# SOLVER_ARGS in the environment: more sphFoam arguments for every run (a parameter sweep, e.g.
# SOLVER_ARGS="-set riemann.limiter=minmod" with its own VAL_WORK); recorded in run.info.
runCase() {
    local c=$1 setupArgs=$2 solverArgs="$3${SOLVER_ARGS:+ $SOLVER_ARGS}"
    if caseDone "$c"; then
        echo "  $(basename "$c"): done already ($(tail -n 1 "$c/log.sphFoam" | cut -c1-60)...)"
        return 0
    fi
    # A half-done run is started again from scratch (deterministic, one log).
    find "$c" -mindepth 1 -maxdepth 1 ! -name system ! -name constant -exec rm -rf {} +
    echo "  $(basename "$c"): caseSetup $setupArgs; sphFoam $solverArgs  [$(date +%T), load $(cut -d' ' -f1-3 /proc/loadavg)]"
    # shellcheck disable=SC2086
    "$SPH_BIN/caseSetup" -case "$c" -noVTK $setupArgs > "$c/log.caseSetup" 2>&1 \
        || { echo "caseSetup failed on $c:" >&2; tail -n 5 "$c/log.caseSetup" >&2; return 1; }
    {
        echo "threads=$OMP_NUM_THREADS"
        echo "waitPolicy=$OMP_WAIT_POLICY"
        echo "loadBefore=$(cut -d' ' -f1-3 /proc/loadavg | tr ' ' ,)"
        echo "started=$(date -Is)"
        echo "host=$(hostname)"
        # HEAD when the run started; the binaries may be older (see sphFoamBuilt)
        echo "headAtRun=$(git -C "$SPH_ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)"
        echo "sphFoamBuilt=$(date -Is -r "$SPH_BIN/sphFoam")"
        echo "solverArgs=$solverArgs"
    } > "$c/run.info"
    # shellcheck disable=SC2086
    if ! "$SPH_BIN/sphFoam" -case "$c" -noVTK $solverArgs > "$c/log.sphFoam" 2>&1; then
        echo "sphFoam failed on $c:" >&2; tail -n 3 "$c/log.sphFoam" >&2
        echo "failed=1" >> "$c/run.info"
        return 0   # the analysis reports the failure; the other cases still run
    fi
    echo "loadAfter=$(cut -d' ' -f1-3 /proc/loadavg | tr ' ' ,)" >> "$c/run.info"
    echo "    $(tail -n 1 "$c/log.sphFoam")"
}

# fresh CASE TEMPLATE: copies TEMPLATE's system/ and constant/ into CASE (kept when done).
prepareCase() {
    local c=$1 template=$2
    if caseDone "$c"; then return 0; fi
    rm -rf "$c"; mkdir -p "$c"
    cp -r "$template/system" "$template/constant" "$c/"
}
