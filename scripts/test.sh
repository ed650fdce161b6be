#!/usr/bin/env bash
# Sets everything up and runs every test: installs missing Debian packages, configures, builds
# and runs ctest; then builds and runs the same suite under AddressSanitizer + UBSan.
# Usage: scripts/test.sh            (both builds)
#        VDBMESH_SKIP_SANITIZE=1 scripts/test.sh   (the release-like build only)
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
