#!/usr/bin/env bash
# Taylor-Green vortex (tutorial taylorGreen2D: periodic [0,1]^2, Re 100, c0 = 10 U) to t = 1,
# for the five models at L/dx = 50 and 100 (coarse first).
#
#   bench/validation/taylorGreen.sh [L/dx ...]          (default: 50 100)
#   then: etc/python bench/validation/analyse.py taylorGreen
#
# Environment as the other scripts (common.sh): SPH_BIN, VAL_WORK, OMP_NUM_THREADS; MODELS
# defaults to all five. Cases: $VAL_WORK/taylorGreen/<model>-N<L/dx>.
MODELS=${MODELS:-"standardSPH deltaSPH riemannSPH rhodSPH deltaStarSPH"}
. "$(dirname "$0")/common.sh"
resolutions=${*:-"50 100"}
echo "taylorGreen: models $MODELS, L/dx $resolutions, threads $OMP_NUM_THREADS, bin $SPH_BIN"
for N in $resolutions; do
    for model in $MODELS; do
        c="$VAL_WORK/taylorGreen/$model-N$N"
        prepareCase "$c" "$SPH_ROOT/tutorials/taylorGreen2D"
        dx=$(awk -v N="$N" 'BEGIN { printf "%.10g", 1 / N }')
        runCase "$c" "-set dx=$dx" "-set model=$model"
    done
done
