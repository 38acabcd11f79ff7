#!/usr/bin/env bash
# A small case on a busy machine: the main tutorial (tutorials/heaveSloshing2D, N = 12.5, one
# period) alone, then with the deltaSPH anchor (bench/dambreak/endToEnd.sh, 2 threads) running
# beside it, on 1 thread and on 2 threads with OMP_WAIT_POLICY active and passive. Prints one
# table row per setting: steps/s alone, busy, and the ratio. Needs the machine to itself.
#   bench/sloshing/busyMachine.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$(mktemp -d)
trap '[ -n "${anchor:-}" ] && kill -- -"$anchor" 2>/dev/null; rm -rf "$work"' EXIT
mkdir -p "$work/tutorials" && cp -r "$root/etc" "$work/" && cp -r "$root/tutorials/heaveSloshing2D" "$work/tutorials/"
export PATH="${SPH_BIN:-$root/build/bin}:$PATH"
tutorial() {   # tutorial THREADS POLICY -> steps/s of one period
    local c="$work/tutorials/heaveSloshing2D"
    (cd "$c" && ./Allclean > /dev/null 2>&1 || true
     cd "$c" && OMP_NUM_THREADS=$1 OMP_WAIT_POLICY=$2 ENDTIME=0.1536 POST=0 ./Allrun > "$work/log.$1.$2" 2>&1)
    "$root/etc/python" "$root/etc/plot/runSummary.py" "$c" stepsPerSecond
}
settings=("1 passive" "2 active" "2 passive")
declare -A alone
for s in "${settings[@]}"; do alone[$s]=$(tutorial $s); done
for s in "${settings[@]}"; do
    OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive setsid "$root/bench/dambreak/endToEnd.sh" > "$work/anchor.log" 2>&1 &
    anchor=$!
    sleep 5   # the anchor past its set-up
    busy=$(tutorial $s)
    kill -- -"$anchor" 2>/dev/null || true; wait "$anchor" 2>/dev/null || true; anchor=
    read -r threads policy <<< "$s"
    awk -v t="$threads" -v p="$policy" -v a="${alone[$s]}" -v b="$busy" \
        'BEGIN { printf "| %s | %s | %.1f | %.1f | %.1f x slower |\n", t, (t == 1 ? "-" : p), a, b, a / b }'
done
