#!/usr/bin/env bash
# Sets everything up and runs every test; this is what CI runs (.ci/run). Phases
# (docs/testing.md says what each checks and how long it takes):
#   normal  build/ (GCC, RelWithDebInfo): every case
#   asan    build-asan/ (clang, ASan + UBSan + libFuzzer coverage, -O1): every case but the
#           quadratic torsion solves
#   fuzz    each libFuzzer target for 20 s, built in the asan tree (scripts/fuzz.sh)
#   tsan    build-tsan/ against oneTBB built with TSan: the cases of the parallel stages
#   tidy    clang-tidy over cli/: no function longer than 120 lines (scripts/tidy_cli.sh)
#   format  clang-format --dry-run -Werror over every C++ file (scripts/format_check.sh)
# Every phase runs to its end whatever failed before it; then one line per phase and
# "N passed, M failed" over all of them; the exit status is non-zero if anything failed.
# Under CI (CI set) a skipped case counts as failed: CI has the CT samples and every tool.
# Usage: scripts/test.sh           everything (what CI runs)
#        scripts/test.sh --quick   the edit loop: build/ built incrementally, the `unit` cases
#                                  minus `exhaustive` and `slow` (under 3 minutes after a touch)
#   VDBMESH_SKIP_SANITIZE=1  the normal phase only
#   VDBMESH_FUZZ_SECONDS=N   seconds per fuzz target (default 20)
#   VDBMESH_JOBS=N           parallel jobs (default 2, the CI machine's cores)
set -uo pipefail
cd "$(dirname "$0")/.."

quick=0
case "${1:-}" in
    --quick) quick=1 ;;
    "") ;;
    *) echo "usage: scripts/test.sh [--quick]" >&2; exit 2 ;;
esac

bash scripts/setup.sh || { echo "test: scripts/setup.sh failed" >&2; exit 1; }
jobs=${VDBMESH_JOBS:-2}
logs=build-logs
mkdir -p "$logs"
rm -f "$logs"/summary.txt
total_passed=0 total_failed=0

# record PHASE PASSED FAILED START_SECONDS: one summary line, added to the totals.
record() {
    local minutes
    minutes=$(awk -v s="$4" -v e="$(date +%s)" 'BEGIN { printf "%.1f", (e - s) / 60 }')
    printf '%-8s %5d passed %4d failed %6s min\n' "$1" "$2" "$3" "$minutes" | tee -a "$logs/summary.txt"
    total_passed=$((total_passed + $2))
    total_failed=$((total_failed + $3))
}

# run_ctest PHASE TREE_DIR START [ctest args...]: runs the cases, records them.
run_ctest() {
    local phase=$1 dir=$2 start=$3
    shift 3
    local junit="$PWD/$logs/$phase.xml"
    rm -f "$junit"
    ctest --test-dir "$dir" --output-on-failure -j "$jobs" --output-junit "$junit" "$@"
    if [ ! -f "$junit" ]; then
        record "$phase" 0 1 "$start"
        return
    fi
    local passed failed skipped disabled
    read -r passed failed skipped disabled < <(python3 scripts/test_timings.py counts "$junit")
    if [ "$skipped" -gt 0 ]; then
        python3 scripts/test_timings.py failures "$junit" | grep '(skipped)' | sed "s/^/$phase: /"
        if [ -n "${CI:-}" ]; then
            echo "$phase: $skipped skipped, counted as failed (CI has ../shared and every tool)"
            failed=$((failed + skipped))
        fi
    fi
    record "$phase" "$passed" "$failed" "$start"
}

# build_phase PHASE TREE [TARGET...]: builds a tree; a failed build is one failure of PHASE.
build_phase() {
    local phase=$1
    shift
    echo "== $phase: build ($1 tree) =="
    if ! bash scripts/build_tree.sh "$@"; then
        echo "$phase: build failed"
        return 1
    fi
}

# One CalculiX solve per deck over the phases (scripts/ccx_cache/ccx says why that is sound).
if real_ccx=$(command -v ccx); then
    rm -rf "$logs/ccx-cache"
    export VDBMESH_REAL_CCX=$real_ccx VDBMESH_CCX_CACHE=$PWD/$logs/ccx-cache
    export PATH="$PWD/scripts/ccx_cache:$PATH"
fi

start=$(date +%s)
if [ "$quick" -eq 1 ]; then
    if build_phase quick normal vdbmesh_tests; then
        echo "== quick: unit cases, not exhaustive or slow =="
        run_ctest quick build "$start" -L unit -LE 'exhaustive|slow'
    else
        record quick 0 1 "$start"
    fi
else
    if build_phase normal normal; then
        echo "== normal: every case =="
        run_ctest normal build "$start"
    else
        record normal 0 1 "$start"
    fi

    start=$(date +%s)
    echo "== tidy: no CLI function longer than 120 lines (cli/.clang-tidy) =="
    if bash scripts/tidy_cli.sh; then record tidy 1 0 "$start"; else record tidy 0 1 "$start"; fi

    start=$(date +%s)
    echo "== format: every C++ file as .clang-format lays it out =="
    if bash scripts/format_check.sh; then record format 1 0 "$start"; else record format 0 1 "$start"; fi

    if [ -z "${VDBMESH_SKIP_SANITIZE:-}" ]; then
        start=$(date +%s)
        if build_phase asan asan; then
            echo "== asan: every case under ASan + UBSan =="
            # The exhaustive proofs keep their full size; the random counts are lowered because
            # the sanitizers make each block ~10x slower. The quadratic torsion solves are left
            # to the normal phase: minutes of CalculiX (not instrumented) on code the linear
            # solves and QuadraticMesh.* already take through the sanitizers. So is the option
            # walk: ~150 short CLI runs in a row that check the option table, not memory (each
            # option's code runs under the sanitizers in its own suite's cases), the slab runs'
            # comparisons with whole runs (SlabsCli, MeshInSlabs.SameMesh*: 2 minutes here; the
            # slab code runs under the sanitizers in the other MeshInSlabs cases) and the ghost
            # bound's check (MeshInSlabs.ADifference*: the improvement twice, no slab code). So
            # is the memory estimate's check: it measures the allocator's peaks, and ASan's
            # shadow is not them. And so are the mesher's and the relaxation's thread-count
            # comparisons (the same passes again at 1..8 threads, 50 s here; the tsan phase runs
            # them for races, the normal one for bytes) and the batch's shard and kill-rerun
            # cases (batches of whole runs, 48 s here; its loop and records run here in the
            # other Batch cases), and the boundary leash's bound (20 s here; a geometric bound
            # that the normal phase checks on the relaxation the NodeRelax cases run here).
            VDBMESH_RANDOM_BLOCKS=10000 VDBMESH_RANDOM_VOLUMES=12 \
                run_ctest asan build-asan "$start" \
                -E 'CylinderTorsion.*order2|OptionContract|SlabsCli|MeshInSlabs.(SameMesh|ADifference)|Profile.MemoryEstimate|(MeshScan|NodeRelax).OutputIsByteIdenticalForAnyThreadCount|Batch.(ShardsTogether|AKilledBatchRerun)|NodeColours.BoundaryNodesStayWithinAQuarterVoxelOnEveryAxis'
        else
            record asan 0 1 "$start"
        fi

        start=$(date +%s)
        # The instrumented oneTBB and the tsan tree build while the fuzzers run: fuzzing is
        # timed, not counted, so the builds take nothing from its minutes.
        bash scripts/tsan_tbb.sh build-tsan/tbb >"$logs/tsan_tbb.out" 2>"$logs/tsan_tbb.err" &
        tbb_pid=$!
        bash scripts/build_tree.sh tsan >"$logs/tsan_build.log" 2>&1 &
        tsan_build_pid=$!
        echo "== fuzz: ${VDBMESH_FUZZ_SECONDS:-20} s per target (the tsan tree builds beside it) =="
        fuzz_failed=0
        # The short runs ignore leaks inside ITK's readers on refused files (fuzz.sh says why).
        FUZZ_ITK_LEAKS=suppress bash scripts/fuzz.sh "${VDBMESH_FUZZ_SECONDS:-20}" |
            tee "$logs/fuzz.txt" || fuzz_failed=1
        targets=$(awk '/^fuzz_/ && NF == 6' "$logs/fuzz.txt" | wc -l)
        with_findings=$(awk '/^fuzz_/ && NF == 6 && $6 != "0"' "$logs/fuzz.txt" | wc -l)
        if [ "$fuzz_failed" -eq 1 ] && [ "$with_findings" -eq 0 ]; then with_findings=1; fi
        record fuzz $((targets - with_findings)) "$with_findings" "$start"

        start=$(date +%s)
        echo "== tsan: build (tsan tree; begun beside the fuzz phase) =="
        tbb_ok=1
        wait "$tbb_pid" || { tbb_ok=0; cat "$logs/tsan_tbb.err" >&2; }
        tbb=$(tail -1 "$logs/tsan_tbb.out")
        tsan_built=1
        wait "$tsan_build_pid" || { tsan_built=0; tail -40 "$logs/tsan_build.log"; echo "tsan: build failed"; }
        if [ "$tbb_ok" -eq 1 ] && [ "$tsan_built" -eq 1 ]; then
            echo "== tsan: the parallel stages under ThreadSanitizer =="
            # Every case the tree holds: it builds the test files of the parallel stages alone
            # (tests/CMakeLists.txt says which), against the instrumented libtbb (libopenvdb.so
            # loads it too). die_after_fork=0: the cases fork+exec the CLI from a threaded process.
            # Half the asan phase's random volumes: a race shows on any volume whose passes run
            # on both threads, and the random shapes' checks are the other phases' subject. So
            # are the analytic shapes' accuracy in every mode and SDF and the boundary leash's
            # bound (68 s here): the same mesher and relaxation passes run here in the
            # thread-count cases.
            LD_LIBRARY_PATH="$tbb" \
            TSAN_OPTIONS="suppressions=$PWD/tests/tsan.supp halt_on_error=1 die_after_fork=0 second_deadlock_stack=1" \
            VDBMESH_RANDOM_VOLUMES=6 \
                run_ctest tsan build-tsan "$start" \
                -E 'MeshScan.AnalyticShapesInEveryModeAndSdf|NodeColours.BoundaryNodesStayWithinAQuarterVoxelOnEveryAxis'
        else
            record tsan 0 1 "$start"
        fi
    fi
fi

echo "== summary =="
cat "$logs/summary.txt"
echo "$total_passed passed, $total_failed failed"
[ "$total_failed" -eq 0 ]
