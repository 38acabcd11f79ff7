#!/usr/bin/env bash
# Hydrostatic tank (tutorial hydrostatic2D: H = 1 m of water in a 2 m x 1.5 m tank, c0 = 31.3 m/s,
# nu = 1e-6): standardSPH and deltaSPH at H/dx = 20, 40, 80, each for at least 20 000 steps.
#
#   bench/validation/hydrostatic.sh [H/dx ...]         (default: 20 40 80)
#   then: etc/python bench/validation/analyse.py hydrostatic
#
# Environment: SPH_BIN (bin folder, default <repo>/build/bin), VAL_WORK (work folder, default
# bench/validation/runs), MODELS (default "standardSPH deltaSPH"), OMP_NUM_THREADS (default 2).
# Cases: $VAL_WORK/hydrostatic/<model>-N<H/dx>; a case whose run summary says finished is kept.
# C0=62.6 (diagnostic: is the error O(dx) or O(g H / c0^2)?) runs with that sound speed instead,
# still 20 000 steps, in cases <model>-N<H/dx>-c0<C0>.
. "$(dirname "$0")/common.sh"
resolutions=${*:-"20 40 80"}
steps=20000 hdx=2 c0=${C0:-31.3} H=1
suffix=${C0:+-c0$C0}
c0set=${C0:+-set c0=$C0}
echo "hydrostatic: models $MODELS, H/dx $resolutions, c0 $c0, threads $OMP_NUM_THREADS, bin $SPH_BIN"
for N in $resolutions; do
    for model in $MODELS; do
        c="$VAL_WORK/hydrostatic/$model-N$N$suffix"
        prepareCase "$c" "$SPH_ROOT/tutorials/hydrostatic2D"
        # dt <= cfl h/c0 = hdx dx/c0 (cfl 1), so endTime = steps hdx dx/c0 (rounded up) gives >= steps steps.
        read -r dx endTime writeInterval < <(awk -v N="$N" -v H="$H" -v s="$steps" -v k="$hdx" -v c="$c0" 'BEGIN {
            dx = H / N; T = s * k * dx / c; e = 10 ^ (int(log(T) / log(10)) - 3);
            T = (int(T / e) + 1) * e; printf "%.10g %.10g %.10g\n", dx, T, T / 10 }')
        runCase "$c" "-set dx=$dx $c0set" "-set model=$model $c0set -set hdx=$hdx -set endTime=$endTime -set writeInterval=$writeInterval -set cfl=1"
    done
done
