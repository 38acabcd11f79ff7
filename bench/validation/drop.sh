#!/usr/bin/env bash
# Elliptic drop (tutorial ellipticDrop2D: R = 1, A0 = 100, rho0 = 1, c0 = 1400, inviscid) to
# tau = A0 t = 0.76, the five models at R/dx = 40 (dx = 0.025, as PySPH's 5 025 particles).
# After each run, freeSurfaceExtract detects the free surface at the last written time on a copy
# of that folder (<case>/fse), for every model; the solver's own flags stay in the case.
#
#   bench/validation/drop.sh [R/dx ...]                 (default: 40)
#   then: etc/python bench/validation/analyse.py drop
#
# Environment as common.sh; MODELS defaults to all five; SOLVER_SET adds sphFoam -set arguments
# (e.g. SOLVER_SET="-set deltaStarSPH.pressureGradient=conservative" with its own VAL_WORK).
# Cases: $VAL_WORK/drop/<model>-N<R/dx>.
MODELS=${MODELS:-"standardSPH deltaSPH riemannSPH rhodSPH deltaStarSPH"}
. "$(dirname "$0")/common.sh"
resolutions=${*:-"40"}
echo "drop: models $MODELS, R/dx $resolutions, threads $OMP_NUM_THREADS, bin $SPH_BIN"
for N in $resolutions; do
    for model in $MODELS; do
        c="$VAL_WORK/drop/$model-N$N"
        prepareCase "$c" "$SPH_ROOT/tutorials/ellipticDrop2D"
        dx=$(awk -v N="$N" 'BEGIN { printf "%.10g", 1 / N }')
        runCase "$c" "-set dx=$dx" "-set model=$model ${SOLVER_SET:-}"
        if caseDone "$c" && [ ! -f "$c/fse/log.freeSurfaceExtract" ]; then
            last=$(ls -d "$c"/0.0076 2>/dev/null || true)
            [ -n "$last" ] || { echo "  no 0.0076 folder in $c" >&2; continue; }
            rm -rf "$c/fse"; mkdir -p "$c/fse"
            cp -r "$c/system" "$c/constant" "$last" "$c/fse/"
            "$SPH_BIN/freeSurfaceExtract" -case "$c/fse" -latestTime -noVTK > "$c/fse/log.freeSurfaceExtract" 2>&1 \
                || { echo "freeSurfaceExtract failed on $c/fse" >&2; tail -n 3 "$c/fse/log.freeSurfaceExtract" >&2; }
        fi
    done
done
