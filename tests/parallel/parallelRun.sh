#!/usr/bin/env bash
# sphFoam -parallel against the serial run (docs/parallel.md): the same case run serially and on
# 1, 2, 3 or 4 MPI ranks (oversubscribed) must write the same particles bit for bit (h5diff finds no
# difference) and the same probe values; a restart of a parallel run on another rank count
# continues the serial run exactly; refused input and Ctrl-C end every rank.
# usage: parallelRun.sh BIN SOURCE WORK CHECK
#   CHECK: damBreak heave periodic conservation springTank damBreak3D restart faults
set -euo pipefail
bin=$(cd "$1" && pwd) source=$(cd "$2" && pwd) work=$(mkdir -p "$3" && cd "$3" && pwd) check=$4
export PATH="$bin:$PATH" OMP_NUM_THREADS=1
mpirun=${MPIEXEC:-mpiexec}
dir=$work/$check
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
fail() { echo "FAIL $check: $*" >&2; exit 1; }

# setup NAME TUTORIAL [caseSetup -set ...]: the tutorial's dictionaries and its 0 folder.
setup() {
    local name=$1 tutorial=$2; shift 2
    cp -r "$source/tutorials/$tutorial" "$name"
    caseSetup -case "$name" -noVTK "$@" > "$name.caseSetup.log" 2>&1 || { cat "$name.caseSetup.log"; fail "caseSetup"; }
}
# run NAME RANKS [sphFoam args]: RANKS 0 is the serial run.
run() {
    local name=$1 ranks=$2; shift 2
    if [ "$ranks" = 0 ]; then
        sphFoam -case "$name" -noVTK "$@" > "$name.log" 2>&1 || { tail -n 20 "$name.log"; fail "serial run of $name"; }
    else
        timeout 300 "$mpirun" -n "$ranks" sphFoam -parallel -case "$name" -noVTK "$@" > "$name.log" 2>&1 ||
            { tail -n 20 "$name.log"; fail "run of $name on $ranks ranks"; }
    fi
}
# same A B TIME: the particles of time TIME are bit for bit those of the other run.
same() {
    h5diff "$1/$3/particles.h5" "$2/$3/particles.h5" > /dev/null ||
        { h5diff "$1/$3/particles.h5" "$2/$3/particles.h5" | head -n 20 || true; fail "$2 differs from $1 at time $3"; }
    echo "$2: the particles at time $3 are bit for bit those of $1"
}
# close A B FILE [R]: every value of postProcessing FILE agrees to R (default 1e-12) of its
# column's largest value, plus 1e-14 for the columns that are round-off themselves (the wall power
# of a periodic box, a mass error): sums over particles are added rank by rank, round-off apart
# the serial run's.
close() {
    "$source/etc/python" - "$1/postProcessing/$3" "$2/postProcessing/$3" "${4:-1e-12}" <<'PY' ||
import sys
import numpy as np
a, b = np.loadtxt(sys.argv[1], ndmin=2), np.loadtxt(sys.argv[2], ndmin=2)
r = float(sys.argv[3])
if a.shape != b.shape:
    sys.exit("%s has %s values, %s has %s" % (sys.argv[1], a.shape, sys.argv[2], b.shape))
excess = (np.abs(a - b) / (r * np.abs(a).max(axis=0) + 1e-14)).max()
print("%s: largest difference %.2g of the allowed (%g of the column's largest value + 1e-14)" % (sys.argv[2], excess, r))
sys.exit(0 if excess <= 1.0 else 1)
PY
        fail "$2/postProcessing/$3 differs from $1's"
}
# compare TUTORIAL TIME "RANKS..." [args]: the serial run and one run per rank count.
compare() {
    local tutorial=$1 time=$2 ranks=$3; shift 3
    setup serial "$tutorial" "${SETUP[@]}"
    if declare -F setupHook > /dev/null; then setupHook; fi
    for n in $ranks; do cp -r serial "np$n"; done
    run serial 0 "$@"
    for n in $ranks; do
        run "np$n" "$n" "$@"
        grep -q "^Parallel: $n ranks" "np$n.log" || [ "$n" = 1 ] || fail "np$n.log has no 'Parallel: $n ranks' line"
        same serial "np$n" "$time"
    done
}

case $check in
    damBreak)
        # Rank boundaries through the water column, its free surface, the floor and the corners;
        # the probe on the far wall.
        # The probe on the far wall and the front (the largest x of the fluid) are the serial
        # run's bit for bit: each is taken on the rank that has all the particles concerned.
        SETUP=(-set dx=0.02)
        setupHook() { sed -i 's/^\(    wallProbe .*\)$/\1\n    front { type front; direction (1 0); }/' serial/system/controlDict; }
        compare damBreak2D 0.1 "1 2 4" -set endTime=0.1 -set writeInterval=0.05
        for n in 1 2 4; do
            for f in wallProbe/0/wallProbe.dat front/0/front.dat; do
                cmp "serial/postProcessing/$f" "np$n/postProcessing/$f" || fail "$f on $n ranks differs from the serial run's"
            done
        done
        steps=$(awk '/^End: / { print $2 }' np4.log)
        [ "${steps:-0}" -ge 100 ] || fail "np4 took ${steps:-no} steps, expected at least 100"
        ;;
    heave)
        # The tank's motion, the free surface, shifting and the hybrid gradient (deltaStarSPH),
        # across rank boundaries that move with the sloshing (rebalancing).
        # The energy budget: its sums are added rank by rank.
        SETUP=(-set dx=0.002)
        compare heaveSloshing2D 0.006 "1 2 3 4" -set endTime=0.006 -set writeInterval=0.006 -set model=deltaStarSPH
        for n in 1 2 3 4; do close serial "np$n" energy/0/energy.dat; done
        ;;
    periodic)
        # Two periodic axes: halo copies across the periodic boundaries.
        SETUP=(-set dx=0.05)
        compare taylorGreen2D 0.2 "2 4" -set endTime=0.2 -set writeInterval=0.2
        for n in 2 4; do close serial "np$n" energy/0/energy.dat; done
        ;;
    conservation)
        # The still tank with its conservation totals.
        SETUP=(-set dx=0.1)
        compare hydrostatic2D 0.5 "2" -set endTime=0.5 -set writeInterval=0.5
        close serial np2 conservation/0/conservation.dat
        ;;
    springTank)
        # A spring-mounted tank moves with the fluid force, which the ranks add in another order (a
        # sum of terms much larger than itself): positions and velocities agree to 1e-10 (m, m/s),
        # the tank's motion and the energy budget to 1e-9 of their columns' largest values. A
        # force summed on one rank only would be wrong by order one.
        setup serial heaveSloshing2D -set dx=0.002
        printf 'type sdof;\nsdof { mass 2.0; stiffness 4000; damping 0.5; initialDisplacement 0.002; }\n' \
            > serial/constant/motionProperties
        caseSetup -case serial -noVTK -overwrite > serial.caseSetup.log 2>&1 || { cat serial.caseSetup.log; fail "caseSetup"; }
        cp -r serial np2
        run serial 0 -set endTime=0.006 -set writeInterval=0.006 -set model=deltaStarSPH
        run np2 2 -set endTime=0.006 -set writeInterval=0.006 -set model=deltaStarSPH
        for field in position velocity; do
            h5diff -d 1e-10 serial/0.006/particles.h5 np2/0.006/particles.h5 "/$field" > /dev/null ||
                { h5diff -d 1e-10 serial/0.006/particles.h5 np2/0.006/particles.h5 "/$field" | head -n 20 || true
                  fail "np2's $field differs from the serial run's by more than 1e-10"; }
        done
        echo "np2: positions and velocities at time 0.006 agree with the serial run's to 1e-10"
        close serial np2 tankMotion/0/tankMotion.dat 1e-9
        close serial np2 energy/0/energy.dat 1e-9
        ;;
    damBreak3D)
        SETUP=(-set dx=0.04)
        compare damBreak3D 0.02 "2" -set endTime=0.02 -set writeInterval=0.02
        ;;
    restart)
        # 2 ranks to t = 0.05, then on to 0.1 on 1 rank (serially) and on 3 ranks: both are the
        # serial run's continuation.
        setup serial damBreak2D -set dx=0.02
        cp -r serial np2
        run serial 0 -set endTime=0.1 -set writeInterval=0.05
        run np2 2 -set endTime=0.05 -set writeInterval=0.05
        same serial np2 0.05
        cp -r np2 np2then1 && cp -r np2 np2then3
        run np2then1 0 -set endTime=0.1 -set writeInterval=0.05
        run np2then3 3 -set endTime=0.1 -set writeInterval=0.05
        same serial np2then1 0.1
        same serial np2then3 0.1
        ;;
    faults)
        # Refused input: one message, every rank ends, a non-zero exit, no hang.
        setup refused heaveSloshing2D -set dx=0.005
        status=0
        timeout 120 "$mpirun" -n 2 sphFoam -parallel -case refused -noVTK -set model=noSuchModel > refused.log 2>&1 ||
            status=$?
        [ "$status" != 0 ] || fail "a parallel run with an unknown model exited 0"
        [ "$status" != 124 ] || fail "the refused parallel run hung (killed by timeout)"
        n=$(grep -c "^sphFoam: error.*noSuchModel" refused.log || true)
        [ "$n" = 1 ] || { cat refused.log; fail "the unknown model is named $n times, expected once"; }
        echo "refused: exit $status, one message: $(grep "^sphFoam: error" refused.log)"
        # An error of one rank: a negative density in the last row of the start file, which the
        # last rank reads; one message naming that rank, the row and the particle, every rank ends.
        setup damaged damBreak2D -set dx=0.01
        "$source/etc/python" - damaged/0/particles.h5 <<'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r+") as f:
    f["density"][-1] = -1.0
PY
        rows=$(h5dump -H -d density damaged/0/particles.h5 | sed -n 's/.*SIMPLE { ( \([0-9]*\) ).*/\1/p')
        status=0
        timeout 120 "$mpirun" -n 2 sphFoam -parallel -case damaged -noVTK > damaged.log 2>&1 || status=$?
        [ "$status" != 0 ] || fail "a parallel run from a damaged file exited 0"
        [ "$status" != 124 ] || fail "the parallel run from a damaged file hung (killed by timeout)"
        n=$(grep -c "^sphFoam: error: rank 1: 0/particles.h5: dataset 'density' row $((rows - 1)) (particle id" damaged.log || true)
        [ "$n" = 1 ] || { cat damaged.log; fail "the damaged row is named $n times by rank 1, expected once"; }
        echo "damaged: exit $status, one message: $(grep "^sphFoam: error" damaged.log)"
        # Ctrl-C on mpirun: every rank stops at the same step and the state is written.
        setup stopped damBreak2D -set dx=0.01
        status=0
        timeout -s INT 6 "$mpirun" -n 2 sphFoam -parallel -case stopped -noVTK -set endTime=10 -set writeInterval=0.05 \
            > stopped.log 2>&1 || status=$?
        [ "$status" != 0 ] || fail "a run stopped by SIGINT exited 0"
        sleep 1
        mapfile -t folders < <(find stopped -maxdepth 1 -type d -regextype posix-extended -regex 'stopped/[0-9.eE+-]+' | sort -V)
        last=${folders[-1]}
        [ "${#folders[@]}" -ge 2 ] || { cat stopped.log; fail "no time folder written before or at the stop"; }
        h5dump -H "$last/particles.h5" > /dev/null || fail "$last/particles.h5 does not open"
        [ -z "$(find stopped -maxdepth 1 -name '.*staging*')" ] || fail "a staging folder was left"
        echo "stopped: exit $status, ${#folders[@]} time folders, the last ($last) opens"
        # A rank killed (SIGKILL) mid-run: mpirun ends the job with a non-zero exit, no hang, and
        # every time folder written before opens (rank 0's atomic write).
        setup killed damBreak2D -set dx=0.01
        timeout 120 "$mpirun" -n 2 sphFoam -parallel -case killed -noVTK -set endTime=10 -set writeInterval=0.02 \
            > killed.log 2>&1 &
        job=$!
        for _ in $(seq 1 100); do [ -d killed/0.04 ] && break; sleep 0.1; done
        [ -d killed/0.04 ] || { cat killed.log; fail "the run to kill wrote no time folder"; }
        victim=$(pgrep -f "^([^ ]*/)?sphFoam -parallel -case killed" | tail -n 1 || true)   # a rank, not mpirun
        [ -n "$victim" ] || { kill "$job"; fail "no rank process to kill"; }
        kill -9 "$victim"
        status=0
        wait "$job" || status=$?
        [ "$status" != 0 ] || fail "a run with a killed rank exited 0"
        [ "$status" != 124 ] || fail "a run with a killed rank hung (killed by timeout)"
        mapfile -t folders < <(find killed -maxdepth 1 -type d -regextype posix-extended -regex 'killed/[0-9.eE+-]+' | sort -V)
        for t in "${folders[@]}"; do h5dump -H "$t/particles.h5" > /dev/null || fail "$t/particles.h5 does not open"; done
        echo "killed: exit $status, ${#folders[@]} time folders, each opens"
        ;;
    *) fail "unknown check '$check'" ;;
esac
echo "PASS $check"
