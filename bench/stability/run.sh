#!/usr/bin/env bash
# The stability matrix: every model on stiff and extreme cases; the table of
# docs/results/stability.md is made from the runs by analyse.py.
#
#   nohup bench/stability/run.sh > bench/stability/runs/run.log 2>&1 &
#   CASES="hydrostatic100k damBreak" MODELS=deltaSPH bench/stability/run.sh
#   etc/python bench/stability/analyse.py --csv > docs/results/stability/matrix.csv
#   etc/python bench/results/renderTables.py
#
# Cases (2D; "N" is H/dx):
#   hydrostatic100k    still water, H/dx 10, 100 000 steps (long-time tensile and wall stability)
#   damBreak           Buchner dam break H/dx 25 to t sqrt(g/H) = 8 (far-wall impact, plunging jet), LES on
#   damBreakInviscid   the same with nu = 0 and no LES
#   damBreakStiff      the same with c0 = 160 m/s = 40 x the largest speed (4 m/s): Mach 0.025
#   rotatingPatch      square patch, five turns (tension at the centre)       [tutorials/rotatingPatch2D]
#   ellipticDropA0x3   elliptic drop with A0 = 300 1/s (three times the classic strain rate) [tutorials/ellipticDrop2D]
#   heave2g            heave sloshing, N 12.5, amplitude 2 x 0.057 m (twice the acceleration), 5 periods
#   heaveInviscid      heave sloshing, N 12.5, nu = 0, no LES, 10 periods
#   heaveCoarse        heave sloshing, N 10, 25 periods
#   heaveFine          heave sloshing, N 50, one period
# Environment: SPH_BIN (bin folder), STAB_WORK (default bench/stability/runs), MODELS (default
# all five), CASES (default all), OMP_NUM_THREADS (default 1). A case whose run summary says finished
# is kept (a rerun only re-analyses); a failed one is run again.
here=$(cd "$(dirname "$0")" && pwd)
export VAL_WORK=${STAB_WORK:-$here/runs}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
export MODELS=${MODELS:-"standardSPH deltaSPH riemannSPH rhodSPH deltaStarSPH"}
. "$here/../validation/common.sh"
set +e   # a failing case is a result, not the end of the matrix
CASES=${CASES:-"hydrostatic100k damBreak damBreakInviscid damBreakStiff rotatingPatch ellipticDropA0x3 heave2g heaveInviscid heaveCoarse heaveFine"}
tutorials=$SPH_ROOT/tutorials

# withMonitors CASE: the energy and conservation function objects in system/controlDict (the
# analysis reads their .dat files), whatever the tutorial lists.
withMonitors() {
    local dict=$1/system/controlDict
    grep -q 'type *energy' "$dict" || sed -i '/^functions/,/^{/ s/^{/{\n    energy { type energy; }/' "$dict"
    grep -q 'type *conservation' "$dict" || sed -i '/^functions/,/^{/ s/^{/{\n    conservation { type conservation; }/' "$dict"
    grep -q '^functions' "$dict" || printf 'functions\n{\n    energy { type energy; }\n    conservation { type conservation; }\n}\n' >> "$dict"
}

# info CASE key=value...: what the analysis needs (scales) in case.info.
info() { local c=$1; shift; printf '%s\n' "$@" > "$c/case.info"; }

# stabilityCase NAME TEMPLATE "caseSetup args" "sphFoam args" key=value...
stabilityCase() {
    local name=$1 template=$2 setupArgs=$3 solverArgs=$4; shift 4
    if [ ! -d "$tutorials/$template" ]; then
        echo "$name: skipped, no tutorials/$template"; return 0
    fi
    for model in $MODELS; do
        local c="$VAL_WORK/$name/$model"
        prepareCase "$c" "$tutorials/$template"
        # EDIT: a sed script for the copied system/caseSetupDict (what -set cannot say in one word)
        if [ -n "${EDIT:-}" ] && ! caseDone "$c"; then
            sed -i "$EDIT" "$c/system/caseSetupDict"
        fi
        withMonitors "$c"
        info "$c" "case=$name" "model=$model" "$@"
        runCase "$c" "$setupArgs" "-set model=$model $solverArgs"
        info "$c" "case=$name" "model=$model" "$@"   # again: runCase clears a case it starts afresh
    done
}

les="-set les.Cs=0.12 -set les.Cdelta=6"
inviscid="-set nu=0 -set les=off"
heaveRef="pref=490.5 Eref=13.59 H=0.05"    # rho g H; dE = rho L H (A Omega)^2 / 2 (per metre)
damRef="pref=2943 Eref=264.9 H=0.3"        # rho g H; M g H / 2 of the column (per metre)
for name in $CASES; do
    echo "== $name (models: $MODELS) [$(date +%T)]"
    case $name in
    hydrostatic100k)   # dt <= h/c0 = 2 dx/c0: 100 000 steps need endTime >= 100 000 x 0.2/31.3 = 639 s
        stabilityCase "$name" hydrostatic2D "-set dx=0.1" "-set endTime=640 -set writeInterval=64 -set cfl=1" \
            pref=9810 Eref=9810 H=1 dx=0.1 ;;
    damBreak)
        stabilityCase "$name" damBreak2D "-set dx=0.012" "$les -set endTime=1.4 -set writeInterval=0.1" $damRef dx=0.012 ;;
    damBreakInviscid)
        stabilityCase "$name" damBreak2D "-set dx=0.012" "$inviscid -set endTime=1.4 -set writeInterval=0.1" $damRef dx=0.012 ;;
    damBreakStiff)
        stabilityCase "$name" damBreak2D "-set dx=0.012 -set c0=160" "$les -set c0=160 -set endTime=1.4 -set writeInterval=0.1" \
            $damRef dx=0.012 ;;
    rotatingPatch)   # omega = 1: five turns in 10 pi s; the arms reach far: a larger domain (it only bounds)
        EDIT='s/^domain .*/domain { min (-40 -40); max (40 40); }/' \
        stabilityCase "$name" rotatingPatch2D "-set dx=0.025" "-set endTime=31.4 -set writeInterval=1.57" \
            pref=0.147 Eref=0.0833 H=1 dx=0.025 ;;
    ellipticDropA0x3)   # A0 = 300 (velocities x3, pressure x9), to tau = A0 t = 1.5; E_ref = EK(0) = A0^2 pi/4
        EDIT='s/"-100\*x" "100\*y"/"-300*x" "300*y"/; s/1e4\*/9e4*/; s/^domain .*/domain { min (-2 -4); max (2 4); }/' \
        stabilityCase "$name" ellipticDrop2D "-set dx=0.025" "-set endTime=0.005 -set writeInterval=0.00025" \
            pref=45000 Eref=70686 H=1 dx=0.025 ;;
    heave2g)
        stabilityCase "$name" heaveSloshing2D "-set dx=0.004" "-set heave.amplitude=0.114 -set endTime=0.768 -set writeInterval=0.0384" \
            pref=490.5 Eref=54.36 H=0.05 dx=0.004 ;;
    heaveInviscid)
        stabilityCase "$name" heaveSloshing2D "-set dx=0.004" "$inviscid -set endTime=1.536 -set writeInterval=0.0768" \
            $heaveRef dx=0.004 ;;
    heaveCoarse)
        stabilityCase "$name" heaveSloshing2D "-set dx=0.005" "-set endTime=3.84 -set writeInterval=0.192" $heaveRef dx=0.005 ;;
    heaveFine)
        stabilityCase "$name" heaveSloshing2D "-set dx=0.001" "-set endTime=0.1536 -set writeInterval=0.0192" $heaveRef dx=0.001 ;;
    *) echo "unknown case '$name'" >&2 ;;
    esac
done
echo "== done [$(date +%T)]"
