#!/usr/bin/env bash
# The cost of writing a time folder in a serial and a parallel run (docs/results/scaling.md): the
# anchor dam break at dx 0.0025 (320 k fluid particles, deltaSPH, hdx 1.4142), 42 steps with one
# write (the end) and with seven (every sixth of the run), on 1 rank and on 2 ranks (one thread
# each; on 2 ranks rank 0 gathers the particles and writes them). Landing on the write times adds a
# few shorter steps, so the cost of one write W comes from both runs' wall times a, b and steps
# n_a, n_b: a = n_a t + W, b = n_b t + 7 W. Needs a quiet machine.
#
#   bench/parallel/writeCost.sh > docs/results/scaling/write.csv
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
c=$work/anchor
cp -r "$root/bench/dambreak/case" "$c"
"$bin/caseSetup" -case "$c" -noVTK -set dx=0.0025 -set hdx=1.4142 > /dev/null
endTime=$(awk 'BEGIN { printf "%.10g", 41 * 1.4142 * 0.0025 / 88.4 }')
every=$(awk -v e="$endTime" 'BEGIN { printf "%.10g", e / 7 }')
echo "ranks,particles.h5 and .vtp,wall time with 1 write [s],with 7 writes [s],per write [s],MB per write"
for ranks in 1 2; do
    for vtk in "" "-noVTK"; do
        walls=() steps=()
        for interval in 1e9 "$every"; do
            rm -rf "$c.run" && cp -r "$c" "$c.run"
            if [ "$ranks" = 1 ]; then
                "$bin/sphFoam" -case "$c.run" $vtk -set endTime="$endTime" -set writeInterval="$interval" -set hdx=1.4142 > /dev/null
            else
                "$mpirun" -n "$ranks" --bind-to none "$bin/sphFoam" -parallel -case "$c.run" $vtk -set endTime="$endTime" \
                    -set writeInterval="$interval" -set hdx=1.4142 > /dev/null
            fi
            walls+=("$("$root/etc/python" "$root/etc/plot/runSummary.py" "$c.run" wallTime)")
            steps+=("$("$root/etc/python" "$root/etc/plot/runSummary.py" "$c.run" steps)")
        done
        last=$(ls -d "$c.run"/0.* | sort -V | tail -n 1)
        mb=$(du -sm --apparent-size "$last" | awk '{ print $1 }')
        awk -v r="$ranks" -v v="$([ -z "$vtk" ] && echo both || echo "particles.h5 only")" -v a="${walls[0]}" -v b="${walls[1]}" \
            -v na="${steps[0]}" -v nb="${steps[1]}" -v m="$mb" \
            'BEGIN { q = nb / na; printf "%d,%s,%.2f (%d steps),%.2f (%d steps),%.3f,%d\n", r, v, a, na, b, nb, (b - q * a) / (7 - q), m }'
    done
done
