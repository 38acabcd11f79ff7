#!/usr/bin/env bash
# The five-model comparison on the 2D heave sloshing tank (the source's Fig. 3: enstrophy
# dissipation of each model; Fig. 4: total slosh dissipation, 2D against 3D with DIM3=1).
#   bench/sloshing/runModels.sh                 # N = 12.5, all five models, 25 periods
#   N=25 ENDTIME=1.54 MODELS="deltaSPH deltaStarSPH" bench/sloshing/runModels.sh
#   POST=0 bench/sloshing/runModels.sh          # solver and energyBudget only (the closure table)
# Each run is a copy of tutorials/heaveSloshing2D in $WORK/<model>-N<N> (default
# bench/sloshing/runs); a failed model is reported and the others go on. The comparison is
# energyBudget -compare over the runs that finished: $WORK/compare-N<N>/energyBudgetCompare.png,
# and a table of the dissipated fractions in $WORK/compare-N<N>/summary.txt.
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
# SPH_BIN: the applications to use (default the build tree; a frozen copy keeps a long study
# independent of rebuilds).
export PATH="${SPH_BIN:-$root/build/bin}:$PATH"
N=${N:-12.5}
MODELS=${MODELS:-"standardSPH deltaSPH riemannSPH rhodSPH deltaStarSPH"}
WORK=${WORK:-$root/bench/sloshing/runs}
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
mkdir -p "$WORK"

run() {   # run TUTORIAL MODEL -> prints the case directory on success
    # The case folder is named <tutorial>-<model> (the name the comparison plot shows), two
    # levels below a copy of etc/ as the tutorials' Allrun expects.
    local tutorial=$1 model=$2 dir="$WORK/$1-$2-N$N"
    local case="$dir/tutorials/$tutorial-$model"
    rm -rf "$dir" && mkdir -p "$dir/tutorials" && cp -r "$root/tutorials/$tutorial" "$case" &&
        cp -r "$root/etc" "$dir/"
    local start=$SECONDS
    if (cd "$case" && N=$N MODEL=$model ./Allrun > Allrun.log 2>&1); then
        echo "$tutorial $model N=$N: finished in $((SECONDS - start)) s" >&2
        echo "$case"
    else
        echo "$tutorial $model N=$N: FAILED after $((SECONDS - start)) s: $(tail -n 1 "$case"/log.sphFoam 2>/dev/null)" >&2
    fi
}

cases=()
for model in $MODELS; do
    c=$(run heaveSloshing2D "$model") && [ -n "$c" ] && cases+=("$c")
    if [ "${DIM3:-0}" = 1 ]; then
        c=$(run heaveSloshing3D "$model") && [ -n "$c" ] && cases+=("$c")
    fi
done
[ ${#cases[@]} -gt 0 ] || { echo "no run finished" >&2; exit 1; }
out="$WORK/compare-N$N"
mkdir -p "$out"
energyBudget -case "${cases[0]}" -compare "${cases[@]}" > "$out/summary.txt" 2>&1
cp "${cases[0]}/energyBudgetCompare.png" "$out/" 2>/dev/null || true
cat "$out/summary.txt"
