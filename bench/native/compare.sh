#!/usr/bin/env bash
# The portable build against one with -march=native (docs/results/performance.md, "The native
# build"): wall time of the same runs, one thread, alternating the builds over two rounds (the
# anchor dam break dx 0.005, deltaSPH, 41 steps; the heave tank N = 100, deltaStarSPH, 76 steps),
# then the energy budget of a smooth flow (Taylor-Green, deltaStarSPH, t = 0.2) and of the violent
# heave tank (N = 25, deltaStarSPH with the tutorial's settings, two periods, t = 0.3072) from both.
# Needs a quiet machine.
#
#   cmake -S . -B build-native -DSPH_NATIVE=ON && cmake --build build-native -j2
#   bench/native/compare.sh build/bin build-native/bin
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
portable=$(cd "${1:-$root/build/bin}" && pwd) native=$(cd "${2:-$root/build-native/bin}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
cd "$work"
cp -r "$root/bench/dambreak/case" anchor && "$portable/caseSetup" -case anchor -noVTK -set dx=0.005 -set hdx=1.4142 > /dev/null
cp -r "$root/tutorials/heaveSloshing2D" heave100 && "$portable/caseSetup" -case heave100 -noVTK -set dx=0.0005 > /dev/null
cp -r "$root/tutorials/heaveSloshing2D" heave25 && "$portable/caseSetup" -case heave25 -noVTK -set dx=0.002 > /dev/null
cp -r "$root/tutorials/taylorGreen2D" tg && "$portable/caseSetup" -case tg -noVTK > /dev/null
wall() { "$root/etc/python" "$root/etc/plot/runSummary.py" "$1" wallTime; }
anchorEnd=$(awk 'BEGIN { printf "%.10g", 41 * 1.4142 * 0.005 / 88.4 }')
echo "build,round,anchor dam break [s],heave tank N = 100 [s]"
for round in 1 2; do
    for build in portable native; do
        bin=$portable; [ "$build" = native ] && bin=$native
        rm -rf run && cp -r anchor run
        "$bin/sphFoam" -case run -noVTK -set endTime="$anchorEnd" -set writeInterval=1e9 -set hdx=1.4142 > /dev/null
        a=$(wall run)
        rm -rf run && cp -r heave100 run
        "$bin/sphFoam" -case run -noVTK -set model=deltaStarSPH -set endTime=0.00075 -set writeInterval=1e9 > /dev/null
        printf "%s,%d,%.2f,%.2f\n" "$build" "$round" "$a" "$(wall run)"
    done
done
for build in portable native; do
    bin=$portable; [ "$build" = native ] && bin=$native
    rm -rf "tg-$build" "h-$build" && cp -r tg "tg-$build" && cp -r heave25 "h-$build"
    "$bin/sphFoam" -case "tg-$build" -noVTK -set model=deltaStarSPH -set endTime=0.2 -set writeInterval=1 > /dev/null &
    "$bin/sphFoam" -case "h-$build" -noVTK -set model=deltaStarSPH -set endTime=0.3072 -set writeInterval=1 > /dev/null &
    wait
done
"$root/etc/python" - <<'PY'
import numpy as np
def last(case):
    f = case + "/postProcessing/energy/0/energy.dat"
    names = [l[2:].split() for l in open(f) if l.startswith("# time")][0]
    return dict(zip(names, np.loadtxt(f)[-1]))
print("case,build,EK [J],WNF [J],QV [J],Qomega [J],QN [J],QNresidual [J]")
for case, label in (("tg", "Taylor-Green t = 0.2"), ("h", "heave tank N = 25 t = 0.3072")):
    for build in ("portable", "native"):
        v = last(case + "-" + build)
        print("%s,%s,%s" % (label, build, ",".join("%.12g" % v[k] for k in ("EK", "WNF", "QV", "Qomega", "QN", "QNresidual"))))
PY
