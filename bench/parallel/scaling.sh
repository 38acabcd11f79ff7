#!/usr/bin/env bash
# MPI against OpenMP on this machine (docs/results/scaling.md): the same run on 1 rank x 1 thread,
# 1 rank x 2 threads (OpenMP) and 2 ranks x 1 thread (MPI, sphFoam -parallel), for the anchor dam
# break (deltaSPH, hdx 1.4142, dx 0.005 and 0.0025: 80 k and 320 k fluid particles, 41 steps) and
# the heave tank at N = 100 (deltaStarSPH with the energy object, 20 k fluid particles, 40 steps).
# Needs a quiet machine (wall times).
#
#   bench/parallel/scaling.sh > scaling.txt
#
# Columns: case, ranks, threads, fluid particles, steps, wall time of the steps [s], us per fluid
# particle and RK stage, speed-up against 1 x 1, halo copies per particle, kB sent per step and
# rank (max over the ranks; 0 for one rank).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${SPH_BIN:-$root/build/bin}
mpirun=${MPIEXEC:-mpiexec}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_WAIT_POLICY=passive OMP_PROC_BIND=false

printf "%-14s %5s %7s %8s %6s %9s %10s %8s %12s %12s\n" case ranks threads fluid steps "wall[s]" "us/p/stage" speedup \
    "halo/part" "kB/step/rank"
# measure NAME CASE RANKS THREADS [sphFoam -set ...]
base=""
measure() {
    local name=$1 c=$2 ranks=$3 threads=$4; shift 4
    rm -rf "$c.run" && cp -r "$c" "$c.run"
    if [ "$ranks" = 1 ]; then
        OMP_NUM_THREADS=$threads "$bin/sphFoam" -case "$c.run" -noVTK "$@" > "$c.run.log"
    else
        OMP_NUM_THREADS=$threads "$mpirun" -n "$ranks" --bind-to none "$bin/sphFoam" -parallel -case "$c.run" -noVTK "$@" \
            > "$c.run.log"
    fi
    local steps us wall fluid halo kb
    read -r steps us wall fluid < <("$root/etc/python" "$root/etc/plot/runSummary.py" "$c.run" steps \
        usPerParticlePerStage wallTime fluidParticles | paste -sd' ')
    halo=$(awk '/^Parallel: .* halo copies at the end/ { gsub(/[(]/, ""); print $10 }' "$c.run.log")
    kb=$(awk '/sent per step and rank/ { print $(NF-1) }' "$c.run.log")
    [ "$ranks" = 1 ] && [ "$threads" = 1 ] && base=$wall
    printf "%-14s %5s %7s %8s %6s %9.2f %10s %8.2f %12s %12s\n" "$name" "$ranks" "$threads" "$fluid" "$steps" "$wall" "$us" \
        "$(awk -v a="$base" -v b="$wall" 'BEGIN { print a / b }')" "${halo:-0}" "${kb:-0}"
}

for dx in 0.005 0.0025; do
    c=$work/anchor-$dx
    cp -r "$root/bench/dambreak/case" "$c"
    "$bin/caseSetup" -case "$c" -noVTK -set dx="$dx" -set hdx=1.4142 > /dev/null
    endTime=$(awk -v dx="$dx" 'BEGIN { printf "%.10g", 41 * 1.4142 * dx / 88.4 }')
    for rt in "1 1" "1 2" "2 1"; do
        measure "anchor $dx" "$c" $rt -set endTime="$endTime" -set writeInterval=1e9 -set hdx=1.4142
    done
done
c=$work/heave-100
cp -r "$root/tutorials/heaveSloshing2D" "$c"
"$bin/caseSetup" -case "$c" -noVTK -set dx=0.0005 > /dev/null
for rt in "1 1" "1 2" "2 1"; do
    measure "heave N=100" "$c" $rt -set endTime=0.00075 -set writeInterval=1e9
done
