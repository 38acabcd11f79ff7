#!/usr/bin/env bash
# Free-surface detection (issue 4): the particles flagged by the Marrone 2010 detection against the
# geometric boundary, on still tanks and on elliptic drops, in 2D and 3D.
#
#   bench/validation/freeSurface.sh
#   then: etc/python bench/validation/freeSurface.py [$VAL_WORK/freeSurface]
#
# Cases ($VAL_WORK/freeSurface/<case>-<model>; environment as common.sh; MODELS default deltaSPH
# deltaStarSPH, the first keeps the particles in lattice order, the second shifts them):
#   tank2D   tutorials/hydrostatic2D at H/dx 20 (dx 0.05), to t = 5 s
#   tank3D   a 0.4 x 0.3 x 0.2 m tank with 0.2 m of water (y up), H/dx 10, to t = 2 s
#   drop2D   tutorials/ellipticDrop2D (R/dx 40, A0 = 100 1/s) to tau = A0 t = 0.76
#   drop3D   a sphere R = 1 m, R/dx 10, u = A0 (-x, y/2, z/2), A0 = 100 1/s, to tau = 0.5
# freeSurfaceExtract then flags the written state of every time; freeSurface.py compares the last.
MODELS=${MODELS:-"deltaSPH deltaStarSPH"}
. "$(dirname "$0")/common.sh"
work="$VAL_WORK/freeSurface"
echo "freeSurface: models $MODELS, threads $OMP_NUM_THREADS, bin $SPH_BIN"

# writeCase CASE NAME: the dictionaries of the 3D cases tank3D and drop3D (no tutorial holds them).
writeCase() {
    local c=$1 name=$2
    mkdir -p "$c/system" "$c/constant"
    case $name in
    tank3D)
        cat > "$c/system/caseSetupDict" <<'DICT'
dimension  3;
dx         0.02;
domain     { min (0 0 0); max (0.4 0.3 0.2); }
walls      { layers auto; }
regions    { water { shape box; min (0 0 0); max (0.4 0.2 0.2); pressure hydrostatic; } }
DICT
        printf 'rho0 1000;\nnu 1e-6;\ng (0 -9.81 0);\nc0 14;\n' > "$c/constant/physicalProperties"
        printf 'endTime 2;\nwriteInterval 0.5;\nstartFrom latestTime;\ncfl 1.0;\n' > "$c/system/controlDict"
        ;;
    drop3D)
        cat > "$c/system/caseSetupDict" <<'DICT'
dimension  3;
dx         0.1;
domain     { min (-2 -2 -2); max (2 2 2); }
regions
{
    drop { shape sphere; centre (0 0 0); radius 1; velocity ("-100*x" "50*y" "50*z"); }
}
DICT
        printf 'rho0 1;\nnu 0;\ng (0 0 0);\nc0 1400;\n' > "$c/constant/physicalProperties"
        printf 'endTime 0.005;\nwriteInterval 0.0025;\nstartFrom latestTime;\ncfl 1.0;\n' > "$c/system/controlDict"
        ;;
    esac
    printf 'model deltaSPH;\nhdx 2;\n' > "$c/system/sphSchemes"
}

for name in tank2D tank3D drop2D drop3D; do
    for model in $MODELS; do
        c="$work/$name-$model"
        case $name in
        tank2D) prepareCase "$c" "$SPH_ROOT/tutorials/hydrostatic2D"; setup="-set dx=0.05"; solver="-set endTime=5" ;;
        drop2D) prepareCase "$c" "$SPH_ROOT/tutorials/ellipticDrop2D"; setup=""; solver="" ;;
        *) caseDone "$c" || { rm -rf "$c"; writeCase "$c" "$name"; }; setup=""; solver="" ;;
        esac
        runCase "$c" "$setup" "-set model=$model $solver"
        caseDone "$c" && "$SPH_BIN/freeSurfaceExtract" -case "$c" -noVTK > "$c/log.freeSurfaceExtract" 2>&1 \
            || echo "  $name-$model: freeSurfaceExtract failed (see $c/log.freeSurfaceExtract)"
    done
done
