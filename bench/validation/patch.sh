#!/usr/bin/env bash
# Rotating square patch (tutorial rotatingPatch2D: L = 1, omega = 1, inviscid, free surface all
# round, c0 = 10 omega L) for two turns (t = 4 pi), the five models at L/dx = 40.
#
#   bench/validation/patch.sh [L/dx ...]                (default: 40)
#   then: etc/python bench/validation/analyse.py patch
#
# Environment as common.sh; MODELS defaults to all five. ENDTIME overrides the end time.
# Cases: $VAL_WORK/patch/<model>-N<L/dx>.
MODELS=${MODELS:-"standardSPH deltaSPH riemannSPH rhodSPH deltaStarSPH"}
. "$(dirname "$0")/common.sh"
resolutions=${*:-"40"}
endSet=${ENDTIME:+-set endTime=$ENDTIME}
echo "patch: models $MODELS, L/dx $resolutions, threads $OMP_NUM_THREADS, bin $SPH_BIN"
for N in $resolutions; do
    for model in $MODELS; do
        c="$VAL_WORK/patch/$model-N$N"
        prepareCase "$c" "$SPH_ROOT/tutorials/rotatingPatch2D"
        dx=$(awk -v N="$N" 'BEGIN { printf "%.10g", 1 / N }')
        runCase "$c" "-set dx=$dx" "-set model=$model $endSet"
    done
done
