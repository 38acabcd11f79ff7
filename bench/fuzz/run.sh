#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and fuzzes each for a
# bounded time, then prints executions, executions/s and coverage.
#   bench/fuzz/run.sh [SECONDS] [TARGET ...]   default: 300 s each of dictionaryFuzz overridesFuzz
# Seeds: every tutorial dictionary (tutorials/*/system/*, tutorials/*/constant/*), the hand-written
# bench/fuzz/dictionarySeeds (numbers at the integer limits, strings, comments) for dictionaryFuzz;
# bench/fuzz/overridesSeeds for overridesFuzz; and each target's saved regression inputs. The growing
# corpus stays in build-fuzz/corpus/TARGET, so later runs continue from it. A crash, hang
# (-timeout) or sanitizer report stops the target and leaves the input in build-fuzz/artifacts/;
# minimise it (TARGET -minimize_crash=1 FILE), save it under tests/dictionary/fuzzRegressions/
# and fix it (docs/robustness.md, "Fuzzing").
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
here=$root/bench/fuzz
build=$root/build-fuzz
seconds=${1:-300}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(dictionaryFuzz overridesFuzz)

mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPH_FUZZ=ON -DSPH_BUILD_TESTS=OFF -DSPH_WITH_OPENMP=OFF \
    > "$build/build.log" 2>&1 || { tail -n 20 "$build/build.log"; exit 1; }
cmake --build "$build" -j "${SPH_BUILD_JOBS:-2}" --target "${targets[@]}" >> "$build/build.log" 2>&1 \
    || { grep -E "error" "$build/build.log" | head -n 20; exit 1; }

seeds=$build/seeds
rm -rf "$seeds" && mkdir -p "$seeds/dictionaryFuzz" "$seeds/overridesFuzz" "$build/artifacts"
for f in "$root"/tutorials/*/system/* "$root"/tutorials/*/constant/*; do
    case=$(basename "$(dirname "$(dirname "$f")")")
    cp "$f" "$seeds/dictionaryFuzz/$case.$(basename "$f")"
done
cp "$here"/dictionarySeeds/* "$seeds/dictionaryFuzz/"
cp "$root"/tests/dictionary/fuzzRegressions/dictionary-* "$seeds/dictionaryFuzz/" 2>/dev/null || true
cp "$root"/tests/dictionary/fuzzRegressions/overrides-* "$seeds/overridesFuzz/" 2>/dev/null || true
cp "$here"/overridesSeeds/* "$seeds/overridesFuzz/"

status=0
for target in "${targets[@]}"; do
    dict=$here/dictionary.dict
    [ "$target" = overridesFuzz ] && dict=$here/overrides.dict
    corpus=$build/corpus/$target
    mkdir -p "$corpus"
    log=$build/$target.log
    echo "fuzzing $target for $seconds s (log: $log)"
    # One process (the machine is shared); inputs up to 8 kB; 5 s per input is a hang.
    if ! "$build/tests/fuzz/$target" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
        -max_len=8192 -dict="$dict" -artifact_prefix="$build/artifacts/$target-" \
        -print_final_stats=1 "$corpus" "$seeds/$target" > "$log" 2>&1; then
        status=1
        echo "$target: FOUND A BUG, see $log and $build/artifacts/"
        grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -n 5
    fi
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
    last=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
    cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
    ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
    echo "$target: ${runs:-?} executions, ${rate:-?}/s, coverage ${cov:-?} edges, ${ft:-?} features," \
         "corpus $(ls "$corpus" | wc -l) inputs"
done
exit $status
