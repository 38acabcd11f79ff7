#!/usr/bin/env bash
# An installed prefix works away from the source tree:
#   1. `cmake --install BUILD --prefix P` into a fresh folder outside the source tree;
#   2. no installed file names the source or the build tree (nothing compiled in, e.g. a path to
#      the plot scripts): grep -F of both paths finds nothing;
#   3. every application in P/bin runs (-help);
#   4. tutorials/heaveSloshing2D, copied into another fresh folder, runs end to end (caseSetup,
#      sphFoam, vorticityField, freeSurfaceExtract, energyBudget with its plot) with PATH only
#      P/bin and the system's folders, no SPH_* variable, and its logs name neither tree;
#   5. where a mount namespace is allowed (root, unshare), step 4 again with the source tree
#      (and the build tree in it) hidden under an empty tmpfs, and so damBreak2D and
#      hydrostatic2D, whose Allruns run the two etc/plot scripts (else with the tree visible).
# usage: installTest.sh CMAKE BUILD SOURCE
set -euo pipefail
cmake=$1 build=$(cd "$2" && pwd -P) source=$(cd "$3" && pwd -P)
fail() { echo "FAIL: $*" >&2; exit 1; }
work=$(mktemp -d /tmp/sphFoamInstallTest.XXXXXX)
trap 'rm -rf "$work"' EXIT
case $work in "$source"/*|"$build"/*) fail "the temporary folder $work is inside the tree" ;; esac
prefix=$work/prefix

"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
for tree in "$source" "$build"; do
    if named=$(grep -rlF "$tree" "$prefix"); then fail "installed files name $tree: $named"; fi
done
echo "Installed in $prefix: $(find "$prefix" -type f | wc -l) files, none naming $source or $build"

apps=(caseSetup sphFoam vorticityField freeSurfaceExtract energyBudget)
for app in "${apps[@]}"; do
    [ -x "$prefix/bin/$app" ] || fail "no $prefix/bin/$app"
    "$prefix/bin/$app" -help > /dev/null || fail "$app -help"
done

# runCopy LABEL TUTORIAL "KNOBS" [WRAPPER...]: the tutorial on a copy in $work/LABEL, in a bare
# environment (PATH: P/bin and the system's folders), at the size the knobs give.
runCopy() {
    local label=$1 tutorial=$2 knobs=$3; shift 3
    local case=$work/$label/$tutorial
    mkdir -p "$case"
    cp -r "$source/tutorials/$tutorial"/{system,constant,Allrun,Allclean} "$case/"
    # shellcheck disable=SC2086
    "$@" env -i HOME="$work" PATH="$prefix/bin:/usr/bin:/bin" OMP_NUM_THREADS=1 $knobs \
        bash -c "cd / && '$case/Allrun'" > "$case/log.Allrun" 2>&1 || { cat "$case/log.Allrun"; fail "$label $tutorial: Allrun"; }
    cat "$case/log.Allrun"
    for app in $(grep -oE '^ *runApplication +[A-Za-z]+' "$case/Allrun" | awk '{ print $2 }'); do
        [ -s "$case/log.$app" ] || fail "$label $tutorial: no log.$app"
    done
    for tree in "$source" "$build"; do
        if grep -lF "$tree" "$case"/log.*; then fail "$label $tutorial: a log names $tree"; fi
    done
    grep -q '^End: ' "$case/log.sphFoam" || fail "$label $tutorial: log.sphFoam has no End: line"
    # The plots (runPlot's etc/plot scripts, energyBudget's) found their script and interpreter.
    if grep -h 'Skipping' "$case"/log.*; then
        if grep -q 'not found' "$case"/log.*; then fail "$label $tutorial: a plot script was not found"; fi
    elif grep -qE '^(Plotting with|Running energyBudget)' "$case/log.Allrun"; then
        [ -n "$(find "$case" -name '*.png' -size +0)" ] || fail "$label $tutorial: a plot ran, no .png"
    fi
    echo "OK $label $tutorial"
}
# heaveSloshing2D runs all five applications and energyBudget's plot; damBreak2D and
# hydrostatic2D the two runPlot scripts (damBreak2D with the reference data of etc/reference).
tutorials=("heaveSloshing2D N=6.25 ENDTIME=0.02" "damBreak2D ENDTIME=0.02" "hydrostatic2D ENDTIME=0.05")
runCopy copied "${tutorials[0]%% *}" "${tutorials[0]#* }"
# The hidden tree: a private mount namespace, the source folder covered by an empty tmpfs.
if unshare -m --propagation private true 2> /dev/null; then
    for t in "${tutorials[@]}"; do
        # shellcheck disable=SC2016
        runCopy hidden "${t%% *}" "${t#* }" unshare -m --propagation private \
            sh -c 'mount -t tmpfs none "$0" && [ -z "$(ls -A "$0")" ] && exec "$@"' "$source"
    done
else
    echo "Not allowed to make a mount namespace here: the tutorials run with the source tree visible only"
    for t in "${tutorials[@]:1}"; do runCopy copied "${t%% *}" "${t#* }"; done
fi
