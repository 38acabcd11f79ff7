#!/usr/bin/env bash
# MPI against OpenMP on this machine (docs/results/scaling.md): the same run on 1 rank x 1 thread,
# 1 rank x 2 threads (OpenMP) and 2 ranks x 1 thread (MPI, sphFoam -parallel), for the anchor dam
# break (deltaSPH, hdx 1.4142, dx 0.005 and 0.0025: 80 k and 320 k fluid particles, 41 steps), the
# 3D dam break of the performance page (deltaSPH, hdx 2, dx 0.015: 117 k fluid, 11 steps) and the
# heave tank at N = 100 (deltaStarSPH with the energy object, 20 k fluid particles, 76 steps).
# Needs a quiet machine (wall times); each run is made REPEAT times (default 3) and the fastest
# kept, as a virtual machine's cores have slow spells of their own.
#
#   bench/parallel/scaling.sh > docs/results/scaling/measured.csv
#   etc/python bench/parallel/plan.py docs/results/scaling/measured.csv > docs/results/scaling/plan.csv
#
# A CSV on stdout: case, model, ranks, threads per rank, fluid particles, steps, wall time of the
# steps [s], us per fluid particle and RK stage, speed-up against 1 rank x 1 thread, halo copies per
# particle, kB sent per step and rank (the largest rank; 0 for one rank), rounds of messages per
# step (each collective, and each exchange with the neighbouring ranks).
. "$(dirname "$0")/common.sh"
export OMP_WAIT_POLICY=passive OMP_PROC_BIND=false

echo "case,model,ranks,threads per rank,fluid particles,steps,wall time of the steps [s],us per particle and stage,speed-up,halo copies per particle,kB sent per step and rank,rounds of messages per step"
# measure NAME MODEL CASE RANKS THREADS [sphFoam -set ...]
base=""
measure() {
    local name=$1 model=$2 c=$3 ranks=$4 threads=$5; shift 5
    local steps us wall fluid halo kb calls best="" k
    for ((k = 0; k < ${REPEAT:-3}; ++k)); do
        rm -rf "$c.try" && cp -r "$c" "$c.try"
        if [ "$ranks" = 1 ]; then
            OMP_NUM_THREADS=$threads "$bin/sphFoam" -case "$c.try" -noVTK -set model="$model" "$@" > "$c.try.log"
        else
            OMP_NUM_THREADS=$threads "$mpirun" -n "$ranks" --bind-to none "$bin/sphFoam" -parallel -case "$c.try" \
                -noVTK -set model="$model" "$@" > "$c.try.log"
        fi
        wall=$("$root/etc/python" "$root/etc/plot/runSummary.py" "$c.try" wallTime)
        if [ -z "$best" ] || awk -v a="$wall" -v b="$best" 'BEGIN { exit !(a < b) }'; then
            best=$wall
            rm -rf "$c.run" && mv "$c.try" "$c.run" && mv "$c.try.log" "$c.run.log"
        fi
    done
    read -r steps us wall fluid < <("$root/etc/python" "$root/etc/plot/runSummary.py" "$c.run" steps \
        usPerParticlePerStage wallTime fluidParticles | paste -sd' ')
    halo=$(awk '/^Parallel: .* halo copies at the end/ { gsub(/[(]/, ""); print $10 }' "$c.run.log")
    calls=$(awk '/rounds of messages per step/ { for (k = 1; k < NF; ++k) if ($(k + 1) == "rounds") print $k }' "$c.run.log")
    kb=$(awk '/sent per step and rank/ { print $(NF-1) }' "$c.run.log")
    [ "$ranks" = 1 ] && [ "$threads" = 1 ] && base=$wall
    awk -v n="$name" -v m="$model" -v r="$ranks" -v t="$threads" -v f="$fluid" -v s="$steps" -v w="$wall" -v u="$us" \
        -v b="$base" -v h="${halo:-0}" -v k="${kb:-0}" -v c="${calls:-0}" \
        'BEGIN { printf "%s,%s,%d,%d,%d,%d,%.2f,%.3f,%.2f,%.3f,%.0f,%.0f\n", n, m, r, t, f, s, w, u, b / w, h, k, c }'
}

for dx in 0.005 0.0025; do
    c=$work/anchor-$dx
    cp -r "$root/bench/dambreak/case" "$c"
    "$bin/caseSetup" -case "$c" -noVTK -set dx="$dx" -set hdx=1.4142 > /dev/null
    endTime=$(awk -v dx="$dx" 'BEGIN { printf "%.10g", 41 * 1.4142 * dx / 88.4 }')
    for rt in "1 1" "1 2" "2 1"; do
        measure "anchor dam break dx $dx" deltaSPH "$c" $rt -set endTime="$endTime" -set writeInterval=1e9 -set hdx=1.4142
    done
done
c=$work/dam3D
cp -r "$root/bench/dambreak/case" "$c"
cp "$root/bench/dambreak/case3D/system/caseSetupDict" "$c/system/"
cp "$root/bench/dambreak/case3D/constant/physicalProperties" "$c/constant/"
"$bin/caseSetup" -case "$c" -noVTK -set dx=0.015 -set hdx=2 > /dev/null
endTime=$(awk 'BEGIN { printf "%.10g", 11 * 2 * 0.015 / 88.4 }')
for rt in "1 1" "1 2" "2 1"; do
    measure "3D dam break dx 0.015" deltaSPH "$c" $rt -set endTime="$endTime" -set writeInterval=1e9 -set hdx=2
done
c=$work/heave-100
cp -r "$root/tutorials/heaveSloshing2D" "$c"
"$bin/caseSetup" -case "$c" -noVTK -set dx=0.0005 > /dev/null
for rt in "1 1" "1 2" "2 1"; do
    measure "heave tank N = 100" deltaStarSPH "$c" $rt -set endTime=0.00075 -set writeInterval=1e9
done
