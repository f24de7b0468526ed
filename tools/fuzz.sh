#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang + ASan + UBSan) and runs each for a time budget from the seed
# corpus kept in fuzz/corpus/<target>/. Prints executions and coverage per target; exits 1 when any target
# found a crash, a leak, a sanitizer report or a too-slow input (the input is left in BUILD/fuzz-findings/).
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: tools/fuzz.sh [--build DIR] [--seconds S] [--seed N] [TARGET...]

Builds fuzz/ with clang into DIR (default build-fuzz) and fuzzes each TARGET (default: all of
mesh_obj mesh_stl scenario_json path_csv map_image omplapp_cfg) for S seconds (default 60) with libFuzzer seed N
(default 1, so a run is repeatable). New inputs go to DIR/fuzz-work/TARGET, never into the repository.

A finding (crash, sanitizer report, leak, input slower than 10 s) fails the run. To keep it as a
regression test: copy the input into fuzz/corpus/TARGET/crash-<what>, fix the code, and commit both;
CTest replays every corpus file in the normal and the sanitizer builds (fuzz_regression_TARGET).
USAGE
}

root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-fuzz"
seconds=60
seed=1
targets=()
while [ $# -gt 0 ]; do
    case "$1" in
        --build) build="$(realpath -m "$2")"; shift 2 ;;
        --seconds) seconds="$2"; shift 2 ;;
        --seed) seed="$2"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        -*) echo "fuzz.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
        *) targets+=("$1"); shift ;;
    esac
done
[ ${#targets[@]} -gt 0 ] || targets=(mesh_obj mesh_stl scenario_json path_csv map_image omplapp_cfg)
case "$seconds" in ''|*[!0-9]*) echo "fuzz.sh: --seconds expects a whole number, got '$seconds'" >&2; exit 2 ;; esac
for t in "${targets[@]}"; do
    [ -d "$root/fuzz/corpus/$t" ] || { echo "fuzz.sh: unknown target '$t' (no fuzz/corpus/$t)" >&2; exit 2; }
done
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found; run tools/install-deps.sh" >&2; exit 2; }

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUNBOLT_FUZZ=ON \
    -DUNBOLT_BUILD_TESTS=OFF -DUNBOLT_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j2 --target unbolt_fuzzers

# Leaks inside third-party libraries are suppressed by name only (tools/sanitizers/lsan.supp says why).
export LSAN_OPTIONS="suppressions=$root/tools/sanitizers/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
findings="$build/fuzz-findings"
mkdir -p "$findings"
summary=()
failed=0
for t in "${targets[@]}"; do
    work="$build/fuzz-work/$t"
    rm -rf "$work" && mkdir -p "$work"
    log="$build/fuzz-$t.log"
    echo "== fuzz_$t: ${seconds} s from $(ls "$root/fuzz/corpus/$t" | wc -l) seed inputs (log $log)"
    status=0
    # Single process, fixed seed: the same binary and corpus replay the same sequence of inputs.
    "$build/fuzz/fuzz_$t" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
        -print_final_stats=1 -artifact_prefix="$findings/$t-" "$work" "$root/fuzz/corpus/$t" >"$log" 2>&1 || status=$?
    done_line="$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 || true)"
    execs="$(grep -E '^stat::number_of_executed_units:' "$log" | awk '{print $2}' || true)"
    cov="$(sed -nE 's/.* cov: ([0-9]+) .*/\1/p' <<<"$done_line")"
    ft="$(sed -nE 's/.* ft: ([0-9]+) .*/\1/p' <<<"$done_line")"
    corp="$(sed -nE 's/.* corp: ([0-9]+)\/.*/\1/p' <<<"$done_line")"
    if [ "$status" -ne 0 ]; then
        failed=1
        summary+=("fuzz_$t: FINDING (exit $status): $(ls "$findings" | grep "^$t-" | tr '\n' ' ')")
        grep -E 'ERROR|SUMMARY|==[0-9]+==' "$log" | head -20 >&2 || true
    else
        summary+=("fuzz_$t: ${execs:-?} executions, cov ${cov:-?} edges, ft ${ft:-?} features, corpus ${corp:-?} inputs")
    fi
done
echo "== fuzz summary (seed $seed, $seconds s each)"
printf '%s\n' "${summary[@]}" | tee "$build/fuzz-summary.txt"
if [ "$failed" -ne 0 ]; then
    echo "fuzz.sh: findings are in $findings; copy each into fuzz/corpus/<target>/crash-<what>, fix, commit (see --help)" >&2
    exit 1
fi
