#!/usr/bin/env bash
# Sets everything up and runs every test: installs missing Debian packages, configures, builds
# and runs ctest; then the same suite under AddressSanitizer + UBSan; then a short run of each
# libFuzzer target (scripts/fuzz.sh); then the tests of the parallel stages under
# ThreadSanitizer.
# Usage: scripts/test.sh            (everything)
#        VDBMESH_SKIP_SANITIZE=1 scripts/test.sh   (the release-like build only)
#        VDBMESH_FUZZ_SECONDS=N    seconds per fuzz target (default 20)
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
jobs=${VDBMESH_JOBS:-2}   # OpenVDB translation units need ~1 GB each: keep -j small

echo "== build (RelWithDebInfo) =="
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "$jobs"
echo "== tests =="
ctest --test-dir build --output-on-failure -j "$jobs"

if [ -z "${VDBMESH_SKIP_SANITIZE:-}" ]; then
    echo "== build (ASan + UBSan) =="
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DVDBMESH_SANITIZE=ON >/dev/null
    cmake --build build-asan -j "$jobs"
    echo "== tests under ASan + UBSan =="
    # The exhaustive tests keep their full size; the random-block count is lowered because
    # the sanitizers make each block ~10x slower. The quadratic torsion runs are left to the
    # first build: they are minutes of CalculiX (not instrumented) on code the linear runs and
    # QuadraticMesh.* already take through the sanitizers.
    VDBMESH_RANDOM_BLOCKS=10000 VDBMESH_RANDOM_VOLUMES=12 ctest --test-dir build-asan --output-on-failure -j "$jobs" -E 'CylinderTorsion.*order2'
fi

if [ -z "${VDBMESH_SKIP_SANITIZE:-}" ]; then
    echo "== fuzz smoke (${VDBMESH_FUZZ_SECONDS:-20} s per target) =="
    bash scripts/fuzz.sh "${VDBMESH_FUZZ_SECONDS:-20}"

    echo "== build (ThreadSanitizer) =="
    cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVDBMESH_TSAN=ON >/dev/null
    cmake --build build-tsan -j "$jobs"
    echo "== oneTBB from its Debian source, instrumented (scripts/tsan_tbb.sh) =="
    tbb=$(bash scripts/tsan_tbb.sh build-tsan/tbb)
    echo "== parallel stages under ThreadSanitizer =="
    # The tests that run the TBB passes (classify, number, emit, quality, quadratic elevation,
    # the sweep), the streamed read (a reading thread beside TBB) and the CLI with --threads,
    # against the instrumented libtbb (libopenvdb.so loads it too). die_after_fork=0: the tests fork+exec the CLI from a threaded process.
    LD_LIBRARY_PATH="$tbb" \
    TSAN_OPTIONS="suppressions=$PWD/tests/tsan.supp halt_on_error=1 die_after_fork=0 second_deadlock_stack=1" \
        VDBMESH_RANDOM_VOLUMES=12 ctest --test-dir build-tsan --output-on-failure -j "$jobs" \
        -R '^(MeshScan|QualityCommand|Modes/QuadraticMesh|SdfSweep|Cli|Faults|StreamScan)\.'
fi
