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
#      (and the build tree in it) hidden under an empty tmpfs.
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

# runCopy LABEL [WRAPPER...]: the tutorial on a copy in $work/LABEL, with a bare environment.
runCopy() {
    local label=$1; shift
    local case=$work/$label/heaveSloshing2D
    mkdir -p "$case"
    cp -r "$source"/tutorials/heaveSloshing2D/{system,constant,Allrun,Allclean} "$case/"
    "$@" env -i HOME="$work" PATH="$prefix/bin:/usr/bin:/bin" N=6.25 ENDTIME=0.02 OMP_NUM_THREADS=1 \
        bash -c "cd / && '$case/Allrun'" > "$work/$label.log" 2>&1 || { cat "$work/$label.log"; fail "$label: Allrun"; }
    cat "$work/$label.log"
    for app in "${apps[@]}"; do [ -s "$case/log.$app" ] || fail "$label: no log.$app"; done
    for tree in "$source" "$build"; do
        if grep -lF "$tree" "$work/$label.log" "$case"/log.*; then fail "$label: a log names $tree"; fi
    done
    grep -q '^End: ' "$case/log.sphFoam" || fail "$label: log.sphFoam has no End: line"
    [ -s "$case/postProcessing/energyBudget/0/energyBudget.dat" ] || fail "$label: no energyBudget.dat"
    if grep -q 'Skipping the plot' "$case/log.energyBudget"; then
        grep 'Skipping the plot' "$case/log.energyBudget"
        if grep -q 'not found' "$case/log.energyBudget"; then fail "$label: energyBudget did not find its plot script"; fi
    else
        [ -s "$case/postProcessing/energyBudget/0/energyBudget.png" ] || fail "$label: no energyBudget.png"
    fi
    echo "OK $label"
}
runCopy copied
# The hidden tree: a private mount namespace, the source folder covered by an empty tmpfs.
if unshare -m --propagation private true 2> /dev/null; then
    # shellcheck disable=SC2016
    runCopy hidden unshare -m --propagation private sh -c 'mount -t tmpfs none "$0" && [ -z "$(ls -A "$0")" ] && exec "$@"' "$source"
else
    echo "Not allowed to make a mount namespace here: the run with the source tree hidden is left out"
fi
