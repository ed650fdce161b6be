#!/usr/bin/env bash
# Configures and builds one of the project's build trees: the one place their settings live, so
# that scripts/run.sh, test.sh and fuzz.sh build the same tree the same way and never twice.
#   normal  build/       GCC, RelWithDebInfo: what users run; the whole suite
#   asan    build-asan/  clang, ASan + UBSan + libFuzzer's coverage, Debug at -O1: the sanitized
#                        suite and the fuzz targets, one build for both
#   tsan    build-tsan/  GCC, ThreadSanitizer, RelWithDebInfo: the tests of the parallel stages
# Usage: scripts/build_tree.sh TREE [TARGET...]   (default: every target of the tree)
#   VDBMESH_JOBS=N  parallel compile jobs (default 2: OpenVDB translation units need ~1 GB each)
set -euo pipefail
cd "$(dirname "$0")/.."

tree=${1:?usage: scripts/build_tree.sh normal|asan|tsan [TARGET...]}
shift
targets=("$@")
case "$tree" in
    normal) dir=build; args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo) ;;
    asan) dir=build-asan
          args=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug
                -DVDBMESH_FUZZ=ON) ;;
    tsan) dir=build-tsan
          args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DVDBMESH_TSAN=ON)
          # What its ctest selection runs: the suite, the CLI and the example it launches, the memory probe.
          [ ${#targets[@]} -gt 0 ] || targets=(vdbmesh_tests vdbmesh peak_rss_probe mesh_file) ;;
    *) echo "build_tree: unknown tree '$tree' (normal, asan, tsan)" >&2; exit 2 ;;
esac

# Ninja for a new tree (it schedules the link steps beside compiles); an existing tree keeps
# the generator it was made with.
generator=()
[ -f "$dir/CMakeCache.txt" ] || generator=(-G Ninja)
cmake -S . -B "$dir" "${generator[@]}" "${args[@]}" >/dev/null
build=(cmake --build "$dir" -j "${VDBMESH_JOBS:-2}")
[ ${#targets[@]} -eq 0 ] || build+=(--target "${targets[@]}")
"${build[@]}"
