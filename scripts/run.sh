#!/usr/bin/env bash
# Sets everything up and runs the main job on the bundled default input.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "${VDBMESH_JOBS:-2}" --target vdbmesh
# Until the mesher lands: regenerate the cut-cell tables and check them against the source.
build/vdbmesh tables --check src/cell_table/cell_tables.inc
