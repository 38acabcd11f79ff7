#!/bin/bash
# flipBytes.sh BIN CASE STEP: a damaged particle file never hangs a tool or crashes it. For every
# STEP-th byte of CASE/0/particles.h5 (a set-up case), a copy of the case with that byte inverted
# is given to sphFoam, vorticityField and freeSurfaceExtract, each limited to 10 s: each must
# finish with exit 0 (the byte did not matter, or was in unused space) or 1 with one "error:"
# line (the damage named). A hang (timeout), a crash (a signal) or another exit code fails.
set -u
bin=$1; base=$2; step=$3
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
size=$(stat -c %s "$base/0/particles.h5"); bad=0; n=0
for k in $(seq 0 "$step" $((size - 1))); do
    rm -rf "$work/c"; cp -r "$base" "$work/c"
    byte=$(od -An -tu1 -j"$k" -N1 "$work/c/0/particles.h5" | tr -d ' ')
    printf "$(printf '\\x%02x' $((byte ^ 255)))" | dd of="$work/c/0/particles.h5" bs=1 seek="$k" conv=notrunc status=none
    for tool in sphFoam vorticityField freeSurfaceExtract; do
        args="-noVTK"; [ "$tool" = sphFoam ] && args="-noVTK -set endTime=0.001"
        out=$(cd "$work/c" && timeout 10 "$bin/$tool" $args 2>&1); rc=$?; n=$((n + 1))
        if [ $rc -ne 0 ] && { [ $rc -ne 1 ] || [ "$(echo "$out" | grep -c 'error:')" -ne 1 ]; }; then
            echo "byte $k of $size, $tool: exit $rc: $(echo "$out" | tail -n 1 | cut -c1-200)"
            bad=$((bad + 1))
        fi
    done
done
echo "$n runs on $size-byte files damaged at every ${step}th byte, $bad bad"
[ $bad -eq 0 ]
