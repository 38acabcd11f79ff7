#!/usr/bin/env bash
# Dam-break validations, standardSPH and deltaSPH:
#  buchner: tutorial damBreak2D (Buchner 2002: column 2H x H, H = 0.3 m, tank 5.366H x 3H, c0 = 40,
#           wall probe at (1.61 0.06) = 0.2H on the far wall), H/dx = 25 50 100, to t sqrt(g/H) = 8
#           (endTime 1.4 s), writeInterval 0.05.
#  front:   Martin & Moyce (1952): column a x 2a (a = 0.3 m) at the left of a 2.4 m x 0.9 m tank
#           (x/a up to 8), c0 = 40 as the tutorial, `front` function object along (1 0),
#           2a/dx = 25 50 100, to T = t sqrt(2g/a) = 3.5 (endTime 0.433 s).
#
#   bench/validation/damBreak.sh [buchner|front|all] [N ...]     (default: all, N = 25 50 100)
#   then: etc/python bench/validation/analyse.py buchner front
#
# Environment: SPH_BIN, VAL_WORK, MODELS, OMP_NUM_THREADS as for hydrostatic.sh.
# Cases: $VAL_WORK/buchner/<model>-N<N>, $VAL_WORK/front/<model>-N<N>; a case whose run summary
# says finished is kept (a rerun only re-analyses).
. "$(dirname "$0")/common.sh"
study=${1:-all}; [ $# -gt 0 ] && shift
resolutions=${*:-"25 50 100"}
tutorial="$SPH_ROOT/tutorials/damBreak2D"

buchner() {
    local N=$1 model=$2 c="$VAL_WORK/buchner/$2-N$1" dx
    prepareCase "$c" "$tutorial"
    dx=$(awk -v N="$N" 'BEGIN { printf "%.10g", 0.3 / N }')
    runCase "$c" "-set dx=$dx" "-set model=$model -set endTime=1.4 -set writeInterval=0.05"
}

front() {
    local N=$1 model=$2 c="$VAL_WORK/front/$2-N$1" dx
    dx=$(awk -v N="$N" 'BEGIN { printf "%.10g", 0.6 / N }')
    if ! caseDone "$c"; then
        prepareCase "$c" "$tutorial"
        # Edited copies of the tutorial's caseSetupDict and controlDict (geometry, front object).
        cat > "$c/system/caseSetupDict" <<DICT
// Martin & Moyce (1952): column a x 2a, a = 0.3 m, at the left of a 2.4 m x 0.9 m tank (x/a <= 8).
dimension  2;
dx         $dx;                           // [m], 2a/dx = $N
domain     { min (0 0); max (2.4 0.9); }  // [m]
walls      { layers auto; }
regions
{
    column { shape box; min (0 0); max (0.3 0.6); pressure hydrostatic; }
}
DICT
        cat > "$c/system/controlDict" <<DICT
// Until T = t sqrt(2g/a) = 3.5 (a = 0.3 m): t = 0.433 s.
endTime        0.433;     // [s]
writeInterval  0.05;      // [s]
startFrom      latestTime;
cfl            1.0;
functions
{
    front { type front; direction (1 0); }   // surge front: furthest fluid particle centre along x
}
DICT
    fi
    runCase "$c" "" "-set model=$model"
}

echo "damBreak ($study): models $MODELS, N $resolutions, threads $OMP_NUM_THREADS, bin $SPH_BIN"
for N in $resolutions; do
    for model in $MODELS; do
        case $study in
            buchner) buchner "$N" "$model" ;;
            front)   front "$N" "$model" ;;
            all)     buchner "$N" "$model"; front "$N" "$model" ;;
            *) echo "damBreak.sh: error: unknown study '$study' (buchner | front | all)" >&2; exit 1 ;;
        esac
    done
done
