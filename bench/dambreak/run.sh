#!/usr/bin/env bash
# Throughput benchmark of sphFoam on the DualSPHysics CaseDambreakVal2D anchor (column 1 m x 2 m
# in a 4 m x 3 m tank, c0 = 88.4 m/s) and a 3D dam break; results for docs/results/performance.md.
#
#   bench/dambreak/run.sh [steps]      (default 60 steps per 2D run, a quarter in 3D; needs a quiet machine)
#
# For each case: particles, threads, hdx, steps, wall time, microseconds per particle per RK
# stage, and peak memory (maximum resident set from /usr/bin/time; the marginal bytes per
# particle follow from two sizes).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${SPH_BIN:-$root/build/bin}
steps=${1:-60}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

printf "%-10s %-4s %8s %8s %3s %6s %6s %10s %8s %10s\n" case dim fluid walls thr hdx steps "us/p/stage" "wall[s]" "RSS[MB]"
run() {   # name dim dx hdx threads [caseSetup -set ...]
    local name=$1 dim=$2 dx=$3 hdx=$4 threads=$5; shift 5
    local c="$work/$name-$dx-$hdx"
    rm -rf "$c"; cp -r "$here/case" "$c"
    if [ "$dim" = 3 ]; then cp "$here/case3D/system/caseSetupDict" "$c/system/"; cp "$here/case3D/constant/physicalProperties" "$c/constant/"; fi
    "$bin/caseSetup" -case "$c" -noVTK -set dx="$dx" -set hdx="$hdx" > "$c/log.caseSetup"
    # A run of `steps` steps: endTime from the acoustic step h/(c0 + 0).
    local endTime n=$steps
    [ "$dim" = 3 ] && n=$(( (steps + 3) / 4 ))   # 3D steps cost about 10 x more
    endTime=$(awk -v dx="$dx" -v hdx="$hdx" -v n="$n" 'BEGIN { printf "%.10g", n * hdx * dx / 88.4 }')
    OMP_NUM_THREADS=$threads /usr/bin/time -f "%M" -o "$c/rss" "$bin/sphFoam" -case "$c" -noVTK \
        -set endTime="$endTime" -set writeInterval=1e9 -set hdx="$hdx" > "$c/log.sphFoam"
    local fluid walls us nsteps rss
    fluid=$(awk '/fluid particles/ {print $3; exit}' "$c/log.caseSetup")
    walls=$(awk '/wall particles/ {print $3; exit}' "$c/log.caseSetup")
    read -r nsteps us wall < <("$root/etc/python" "$root/etc/plot/runSummary.py" "$c" steps usPerParticlePerStage wallTime | paste -sd' ')
    rss=$(cat "$c/rss")
    printf "%-10s %-4s %8s %8s %3s %6s %6s %10s %8s %10.1f\n" "$name" "${dim}D" "$fluid" "$walls" "$threads" "$hdx" \
        "$nsteps" "$us" "$wall" "$(awk -v r="$rss" 'BEGIN { print r / 1024 }')"
}

for hdx in 1.4142 2; do
    for dx in 0.01 0.005 0.0025; do
        for threads in 1 2; do run anchor 2 "$dx" "$hdx" "$threads"; done
    done
done
for threads in 1 2; do run dam3D 3 0.015 2 "$threads"; done
