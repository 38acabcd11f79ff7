#!/usr/bin/env bash
# Load-independent cost of a step: instructions per particle per RK stage on the DualSPHysics
# anchor (dx 0.01, 20 k fluid particles), counted by callgrind over 4 steps, one thread.
#
#   bench/dambreak/instructions.sh [model] [hdx]     (default deltaSPH 1.4142)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${SPH_BIN:-$root/build/bin}
model=${1:-deltaSPH}
hdx=${2:-1.4142}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$here/case" "$work/c"
"$bin/caseSetup" -case "$work/c" -noVTK -set hdx="$hdx" > "$work/log.caseSetup"
endTime=$(awk -v hdx="$hdx" 'BEGIN { printf "%.10g", 4 * hdx * 0.01 / 88.4 }')
OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$bin/sphFoam" -case "$work/c" -noVTK \
    -set endTime="$endTime" -set writeInterval=1e9 -set hdx="$hdx" -set model="$model" > "$work/log.sphFoam" 2> "$work/log.valgrind"
steps=$("$root/etc/python" "$root/etc/plot/runSummary.py" "$work/c" steps)
total=$(callgrind_annotate "$work/cg.out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
echo "model $model, hdx $hdx, 20000 fluid particles, $steps steps"
awk -v t="$total" -v s="$steps" 'BEGIN { printf "instructions per particle per RK stage: %.0f\n", t / (s * 4 * 20000) }'
callgrind_annotate "$work/cg.out" 2>/dev/null | grep -E "^ *[0-9,]+ \(" | sed -n 2,6p | cut -c1-110
