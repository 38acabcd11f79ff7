#!/usr/bin/env bash
# Smoke test of one tutorial: its Allrun, unchanged, on a copy in WORK (the source tree stays
# clean, parallel tests do not collide) with the applications of BIN on PATH, at the size or end
# time the VAR=VALUE knobs give (N=, DX=, ENDTIME=: see the Allrun); then what it wrote:
# every step's log, its last lines, the time folders, the .pvd, the postProcessing files, and
# that the numbers there are finite; last, that Allclean removes all of it.
# usage: smokeTest.sh BIN TUTORIAL WORK [VAR=VALUE ...]
set -euo pipefail
bin=$(cd "$1" && pwd) source=$(cd "$2" && pwd) work=$(mkdir -p "$3" && cd "$3" && pwd)
shift 3
name=$(basename "$source")
case=$work/$name
fail() { echo "FAIL $name: $*" >&2; exit 1; }

rm -rf "$case"
mkdir -p "$case"
cp -r "$source/system" "$source/constant" "$source/Allrun" "$source/Allclean" "$case/"
start=$SECONDS
env PATH="$bin:$PATH" "$@" "$case/Allrun" > "$case/log.Allrun" 2>&1 || { cat "$case/log.Allrun"; fail "Allrun failed"; }
cat "$case/log.Allrun"
echo "Allrun took $((SECONDS - start)) s"
cd "$case"

# Every step of the Allrun ran and left its log; none reports a NaN or an infinity.
for app in $(grep -oE '^ *runApplication +[A-Za-z]+' Allrun | awk '{ print $2 }'); do
    [ -s "log.$app" ] || fail "no log.$app"
    if grep -qiwE 'nan|[-+]?inf' "log.$app"; then fail "log.$app reports a NaN or an infinity"; fi
done
grep -q '^Wrote \./0/particles\.h5' log.caseSetup || fail "log.caseSetup does not end with the particles written"
# NP=N: sphFoam ran on N MPI ranks.
for knob in "$@"; do
    case $knob in
        NP=*) grep -q "^Parallel: ${knob#NP=} ranks" log.sphFoam || fail "log.sphFoam has no 'Parallel: ${knob#NP=} ranks' line" ;;
    esac
done
steps=$(awk '/^End: / { print $2 }' log.sphFoam)
[ "${steps:-0}" -gt 0 ] || fail "log.sphFoam has no End: line with the steps taken"

# Time folders: 0 and at least one the solver wrote, each with its particles; the .pvd lists them.
mapfile -t folders < <(find . -maxdepth 1 -type d -regextype posix-extended -regex '\./[0-9.eE+-]+')
times=${#folders[@]}
[ "$times" -ge 2 ] || fail "$times time folder(s), expected 0 and a written one"
for t in "${folders[@]}"; do
    [ -s "$t/particles.h5" ] || fail "no $t/particles.h5"
done
[ -s "$name.pvd" ] || fail "no $name.pvd"
[ "$(grep -c '<DataSet' "$name.pvd")" -ge 2 ] || fail "$name.pvd lists fewer than two times"

# postProcessing: every .dat has data rows, and the last row is all finite numbers.
dats=$(find postProcessing -name '*.dat' | sort)
[ -n "$dats" ] || fail "no postProcessing/*/*/*.dat"
for f in $dats; do
    awk '!/^#/ && NF { last = $0; rows++ }
         END { if (!rows) { print FILENAME ": no data row"; exit 1 }
               n = split(last, v, /[ \t]+/)
               for (k = 1; k <= n; ++k)
                   if (v[k] != "" && v[k] !~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/) {
                       print FILENAME ": not a finite number in the last row: " v[k]; exit 1 } }' "$f" \
        || fail "$f"
done
# A plot step that ran wrote its picture.
if grep -q '^Plotting with' log.Allrun && [ -z "$(find . -name '*.png' -size +0)" ]; then fail "a plot ran but no .png"; fi
# Allclean leaves the case as copied.
env PATH="$bin:$PATH" ./Allclean || fail "Allclean failed"
left=$(ls -A | tr '\n' ' ')
[ "$left" = "Allclean Allrun constant system " ] || fail "Allclean left: $left"
echo "OK $name: $steps steps, $times time folders, $(echo "$dats" | wc -w) postProcessing file(s)"
