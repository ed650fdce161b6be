#!/usr/bin/env bash
# Builds the libFuzzer targets in the asan tree (scripts/build_tree.sh: clang, ASan + UBSan and
# libFuzzer's coverage over the whole library, the tree the sanitized suite runs in) and runs
# each for a while on its corpus.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     (default 600 s, every target)
#   FUZZ_PARALLEL=N  targets run at once (default 2: this project's machines have 2 cores)
#   FUZZ_ITK_LEAKS=suppress  ignore leaks inside ITK's readers on files they refuse
#                    (tests/fuzz/lsan_itk_error_paths.supp): scripts/test.sh's short runs only
# The corpus grows in build-asan/fuzz/corpus/TARGET (seeded from tests/fuzz/seeds/TARGET);
# crashing inputs go to build-asan/fuzz/artifacts/TARGET; each run's libFuzzer log is
# build-asan/fuzz/logs/TARGET.log.
# Prints executions, coverage and findings per target; exits non-zero on any finding.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_mesher fuzz_mesh_readers fuzz_ccx_results fuzz_scan_inputs)
parallel=${FUZZ_PARALLEL:-2}

bash scripts/setup.sh
echo "== build (asan tree: clang, libFuzzer + ASan + UBSan) =="
bash scripts/build_tree.sh asan "${targets[@]}"
fuzz=build-asan/fuzz

run_target() {
    local t=$1 dir=$fuzz
    mkdir -p "$dir/corpus/$t" "$dir/artifacts/$t" "$dir/logs" "$dir/tmp/$t"
    local lsan=${LSAN_OPTIONS:-}
    [ "${FUZZ_ITK_LEAKS:-}" = suppress ] &&
        lsan="suppressions=$PWD/tests/fuzz/lsan_itk_error_paths.supp${lsan:+:$lsan}"
    # -rss_limit_mb: a header that makes a reader allocate without bound is a finding.
    LSAN_OPTIONS="$lsan" TMPDIR="$dir/tmp/$t" "build-asan/tests/fuzz/$t" -max_total_time="$seconds" -timeout=30 \
        -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$dir/artifacts/$t/" \
        "$dir/corpus/$t" "tests/fuzz/seeds/$t" >"$dir/logs/$t.log" 2>&1
}

echo "== fuzzing ${targets[*]}: ${seconds} s each, ${parallel} at a time =="
pids=() names=() failed=0
for t in "${targets[@]}"; do
    run_target "$t" & pids+=($!) names+=("$t")
    if [ ${#pids[@]} -ge "$parallel" ]; then
        wait "${pids[0]}" || { echo "${names[0]}: FAILED ($fuzz/logs/${names[0]}.log)"; failed=1; }
        pids=("${pids[@]:1}") names=("${names[@]:1}")
    fi
done
for i in "${!pids[@]}"; do
    wait "${pids[$i]}" || { echo "${names[$i]}: FAILED ($fuzz/logs/${names[$i]}.log)"; failed=1; }
done

printf '%-20s %12s %10s %8s %10s %9s\n' target executions exec/s cov features findings
for t in "${targets[@]}"; do
    log=$fuzz/logs/$t.log
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | awk '{print $2}' | tail -1 || true)
    rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | awk '{print $2}' | tail -1 || true)
    cov=$(grep -o 'cov: [0-9]*' "$log" | awk '{print $2}' | tail -1 || true)
    ft=$(grep -o 'ft: [0-9]*' "$log" | awk '{print $2}' | tail -1 || true)
    findings=$(find "$fuzz/artifacts/$t" -type f | wc -l)
    printf '%-20s %12s %10s %8s %10s %9s\n' "$t" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "$findings"
    [ "$findings" -eq 0 ] || failed=1
done
exit "$failed"
