#!/usr/bin/env bash
# Sets everything up and runs the main job on the bundled default input: a vertebra phantom
# (the bundled input: generated, so nothing large is shipped) meshed for ABAQUS and ParaView.
# Output goes to out/ (override with VDBMESH_OUT).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "${VDBMESH_JOBS:-2}" --target vdbmesh
out=${VDBMESH_OUT:-out}
mkdir -p "$out"
build/vdbmesh phantom vertebra --noise 40 -o "$out/vertebra.nii.gz"
build/vdbmesh mesh "$out/vertebra.nii.gz" --iso 150 -o "$out/vertebra.inp" --report "$out/vertebra.json"
build/vdbmesh mesh "$out/vertebra.nii.gz" --iso 150 -o "$out/vertebra.vtu" --quiet
echo "ABAQUS/CalculiX mesh: $out/vertebra.inp   ParaView: $out/vertebra.vtu   report: $out/vertebra.json"
