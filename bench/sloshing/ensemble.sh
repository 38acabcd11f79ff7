#!/usr/bin/env bash
# The spread of one heave run (docs/results/heaveSloshing.md, "Known limits"): the tank of
# tutorials/heaveSloshing2D at N = H/dx (default 12.5) for two periods (t = 0.3072 s), each model
# of MODELS (default "deltaSPH deltaStarSPH") run as the heave page's two-period runs are (Allstudy:
# the tutorial's options left out, its write schedule and a write at 0.3 s), on the lattice (the
# page's run) and from SEEDS (default 4) perturbed starts (caseSetupDict perturbation { amplitude
# AMPLITUDE; seed k; }, default 1e-3: every fluid particle moved by up to 1e-3 dx). One thread per
# run, AT_ONCE runs at a time (default 2). Prints a CSV of the integrals over dE, then the mean,
# standard deviation and range per model.
#
#   bench/sloshing/ensemble.sh > docs/results/heaveSloshing/ensemble.csv
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${SPH_BIN:-$root/build/bin}
N=${N:-12.5} SEEDS=${SEEDS:-4} MODELS=${MODELS:-"deltaSPH deltaStarSPH"} AMPLITUDE=${AMPLITUDE:-1e-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
dx=$(awk -v n="$N" 'BEGIN { printf "%.10g", 0.05 / n }')
runs=()
for model in $MODELS; do
    cfl=0.5; [ "$model" = standardSPH ] && cfl=0.125
    for seed in $(seq 0 "$SEEDS"); do
        c=$work/$model-$seed
        cp -r "$root/tutorials/heaveSloshing2D" "$c"
        sed -i '/^\/\/ The settings of the runs in docs\/results/,$d' "$c/system/sphSchemes"
        [ "$seed" = 0 ] || echo "perturbation { amplitude $AMPLITUDE; seed $seed; }" >> "$c/system/caseSetupDict"
        "$bin/caseSetup" -case "$c" -noVTK -set dx="$dx" > "$c/log.caseSetup"
        runs+=("$c|$model|$cfl")
    done
done
atOnce=${AT_ONCE:-2}
for ((k = 0; k < ${#runs[@]}; k += atOnce)); do
    for r in "${runs[@]:k:atOnce}"; do
        IFS='|' read -r c model cfl <<< "$r"
        "$bin/sphFoam" -case "$c" -noVTK -set model="$model" -set cfl="$cfl" -set endTime=0.3072 \
            -set "writeTimes=(0.3)" > "$c/log.sphFoam" &
    done
    wait
done
"$root/etc/python" - "$work" $MODELS <<'PY'
import glob, os, sys
import numpy as np
work, models = sys.argv[1], sys.argv[2:]
dE = 13.59   # rho L H W (A Omega)^2 / 2 per metre of width (heaveSloshing.md)
keys = ("WNF", "QV", "Qomega", "QN", "EK")
print("model,start," + ",".join(k + "/dE" for k in keys))
rows = {}
for model in models:
    for case in sorted(glob.glob(os.path.join(work, model + "-*")), key=lambda p: int(p.rsplit("-", 1)[1])):
        f = os.path.join(case, "postProcessing/energy/0/energy.dat")
        names = [l[2:].split() for l in open(f) if l.startswith("# time")][0]
        v = dict(zip(names, np.loadtxt(f)[-1]))
        seed = int(case.rsplit("-", 1)[1])
        row = [v[k] / dE for k in keys]
        rows.setdefault(model, []).append(row)
        print("%s,%s,%s" % (model, "lattice" if seed == 0 else "seed %d" % seed, ",".join("%.4f" % x for x in row)))
for model, r in rows.items():
    a = np.array(r)
    print("%s,mean,%s" % (model, ",".join("%.4f" % x for x in a.mean(axis=0))))
    print("%s,standard deviation,%s" % (model, ",".join("%.4f" % x for x in a.std(axis=0, ddof=1))))
    print("%s,range,%s" % (model, ",".join("%.4f to %.4f" % (lo, hi) for lo, hi in zip(a.min(axis=0), a.max(axis=0)))))
PY
