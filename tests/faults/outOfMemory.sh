#!/usr/bin/env bash
# sphFoam out of memory: a 900 000-particle tank under a 300 MB address-space limit is refused before
# it allocates, with one line naming the file, the count and the sizes (not "std::bad_alloc"), exit
# code 1, and 0/ left as it was.
# usage: outOfMemory.sh BIN TUTORIALS WORK
set -euo pipefail
bin=$1 tutorials=$2 work=$3
c=$work/outOfMemory
rm -rf "$c" && mkdir -p "$c" && cp -r "$tutorials/hydrostatic2D/system" "$tutorials/hydrostatic2D/constant" "$c/"
"$bin/caseSetup" -case "$c" -noVTK -set dx=0.0015 > "$c/log.caseSetup"
before=$(md5sum "$c/0/particles.h5")
set +e
(ulimit -v 300000; "$bin/sphFoam" -case "$c" -noVTK -set endTime=0.001) > "$c/log.sphFoam" 2>&1
code=$?
set -e
cat "$c/log.sphFoam"
[ "$code" = 1 ] || { echo "FAIL: exit code $code, expected 1" >&2; exit 1; }
grep -Eq '^sphFoam: error: 0/particles\.h5: [0-9]+ particles need about [0-9.e+]+ GiB to run \(h/dx [0-9.]+\), more than the [0-9.e+-]+ GiB this process may take \(MemAvailable in /proc/meminfo, or ulimit -v when lower\)' "$c/log.sphFoam" \
    || { echo "FAIL: no out-of-memory line" >&2; exit 1; }
[ "$(grep -c 'error' "$c/log.sphFoam")" = 1 ] || { echo "FAIL: more than one error line" >&2; exit 1; }
[ "$(md5sum "$c/0/particles.h5")" = "$before" ] || { echo "FAIL: 0/particles.h5 changed" >&2; exit 1; }
rm -rf "$c"
