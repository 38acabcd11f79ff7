#!/usr/bin/env bash
# The cost of writing a time folder in a serial and a parallel run (docs/results/scaling.md): the
# anchor dam break at dx 0.0025 (320 k fluid particles, deltaSPH, hdx 1.4142), 42 steps writing a
# time folder every sixth of the run (seven writes), on 1 rank and on 2 ranks, one thread each. On
# 2 ranks particles.h5 is written by both ranks together (parallel HDF5) and the .vtp by rank 0
# from the gathered particles. The time of the writes is sphFoam's own (runSummary.json writeTime:
# the wall time inside the writes, the gather included). Needs a quiet machine.
#
#   bench/parallel/writeCost.sh > docs/results/scaling/write.csv
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
c=$work/anchor
cp -r "$root/bench/dambreak/case" "$c"
"$bin/caseSetup" -case "$c" -noVTK -set dx=0.0025 -set hdx=1.4142 > /dev/null
endTime=$(awk 'BEGIN { printf "%.10g", 41 * 1.4142 * 0.0025 / 88.4 }')
every=$(awk -v e="$endTime" 'BEGIN { printf "%.10g", e / 7 }')
echo "ranks,output,writes,wall time of the run [s],per write [s],MB per write,MB/s"
for ranks in 1 2; do
    for vtk in "" "-noVTK"; do
        rm -rf "$c.run" && cp -r "$c" "$c.run"
        if [ "$ranks" = 1 ]; then
            "$bin/sphFoam" -case "$c.run" $vtk -set endTime="$endTime" -set writeInterval="$every" -set hdx=1.4142 > /dev/null
        else
            "$mpirun" -n "$ranks" --bind-to none "$bin/sphFoam" -parallel -case "$c.run" $vtk -set endTime="$endTime" \
                -set writeInterval="$every" -set hdx=1.4142 > /dev/null
        fi
        read -r writes writeTime wall < <("$root/etc/python" "$root/etc/plot/runSummary.py" "$c.run" writes writeTime wallTime |
            paste -s -d ' ')
        last=$(ls -d "$c.run"/0.* | sort -V | tail -n 1)
        mb=$(du -sm --apparent-size "$last" | awk '{ print $1 }')
        awk -v r="$ranks" -v v="$([ -z "$vtk" ] && echo "particles.h5 and .vtp" || echo "particles.h5")" -v n="$writes" \
            -v t="$writeTime" -v w="$wall" -v m="$mb" \
            'BEGIN { printf "%d,%s,%d,%.2f,%.3f,%d,%.0f\n", r, v, n, w, t / n, m, m / (t / n) }'
    done
done
