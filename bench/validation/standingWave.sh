#!/usr/bin/env bash
# Standing wave (tutorial standingWave2D: lambda 2, H 1, g 1, eps 0.1, Re 250, c0 = 10 sqrt(gH))
# to t = 10 (2.8 periods), the five models at H/dx = 25 and 50.
#
#   bench/validation/standingWave.sh [H/dx ...]         (default: 25 50)
#   then: etc/python bench/validation/analyse.py standingWave
#
# Environment as common.sh; MODELS defaults to all five; ENDTIME overrides the end time (the
# H/dx = 50 runs of docs/results/standingWave.md use ENDTIME=7.5, two periods). Cases: $VAL_WORK/standingWave/<model>-N<H/dx>.
MODELS=${MODELS:-"standardSPH deltaSPH riemannSPH rhodSPH deltaStarSPH"}
. "$(dirname "$0")/common.sh"
resolutions=${*:-"25 50"}
endSet=${ENDTIME:+-set endTime=$ENDTIME}
echo "standingWave: models $MODELS, H/dx $resolutions, threads $OMP_NUM_THREADS, bin $SPH_BIN"
for N in $resolutions; do
    for model in $MODELS; do
        c="$VAL_WORK/standingWave/$model-N$N"
        prepareCase "$c" "$SPH_ROOT/tutorials/standingWave2D"
        dx=$(awk -v N="$N" 'BEGIN { printf "%.10g", 1 / N }')
        runCase "$c" "-set dx=$dx" "-set model=$model $endSet"
    done
done
