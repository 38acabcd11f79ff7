#!/usr/bin/env bash
# Line and branch coverage of the dictionary sources by the fuzz corpora that bench/fuzz/run.sh
# left in build-fuzz/corpus/: builds the targets with llvm-cov instrumentation in
# build-fuzzcov/, runs every corpus input once (-runs=0) and prints llvm-cov's report for
# libsph/dictionary and libsph/case/overrides.cpp.
#   bench/fuzz/coverage.sh [TARGET ...]   default: dictionaryFuzz overridesFuzz
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$root/build-fuzzcov
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(dictionaryFuzz overridesFuzz)
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPH_FUZZ=ON -DSPH_FUZZ_COVERAGE=ON -DSPH_BUILD_TESTS=OFF \
    -DSPH_WITH_OPENMP=OFF > "$build/build.log" 2>&1 || { tail -n 20 "$build/build.log"; exit 1; }
cmake --build "$build" -j "${SPH_BUILD_JOBS:-2}" --target "${targets[@]}" >> "$build/build.log" 2>&1 \
    || { grep -E "error" "$build/build.log" | head -n 20; exit 1; }
rm -f "$build"/*.profraw
objects=()
for target in "${targets[@]}"; do
    corpus=$root/build-fuzz/corpus/$target
    [ -d "$corpus" ] || { echo "no corpus $corpus: run bench/fuzz/run.sh first" >&2; exit 1; }
    LLVM_PROFILE_FILE="$build/$target-%p.profraw" "$build/tests/fuzz/$target" -runs=0 "$corpus" \
        > "$build/$target-replay.log" 2>&1
    objects+=(-object "$build/tests/fuzz/$target")
done
llvm-profdata merge -sparse "$build"/*.profraw -o "$build/fuzz.profdata"
llvm-cov report "${objects[@]:1}" -instr-profile="$build/fuzz.profdata" \
    "$root"/libsph/dictionary/*.cpp "$root/libsph/case/overrides.cpp"
