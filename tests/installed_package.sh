#!/usr/bin/env bash
# The installed library: `cmake --install` of a build tree into a fresh prefix, examples/ built
# out of tree against it with find_package(vdbmesh) and nothing else of the source or build
# tree, and its mesh_file run on a phantom: the same bytes as the build tree's own mesh_file.
# Usage: tests/installed_package.sh BUILD_DIR   (ctest: InstalledPackage.ExampleBuildsAgainstIt)
set -euo pipefail
build=$(realpath "$1")
source=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
cmake -S "$source/examples" -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/example" >"$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/prefix/bin/vdbmesh" phantom vertebra --dims 48,48,32 --noise 40 -o "$work/v.nii.gz" -q
"$work/example/mesh_file" "$work/v.nii.gz" "$work/installed.inp" 150
"$build/mesh_file" "$work/v.nii.gz" "$work/tree.inp" 150
[ "$(wc -c <"$work/installed.inp")" -gt 10000 ] || { echo "installed_package: the mesh is too small"; exit 1; }
cmp "$work/installed.inp" "$work/tree.inp"
echo "installed_package: the example built against $work/prefix writes the build tree's bytes"
