#!/usr/bin/env bash
# Runs what docs/quality.md's tables are made of with two vdbmesh binaries and says, table by
# table, whether they agree: the four sweeps of the L3 CT and the paper-size vertebra phantom
# (relaxed and --relax 0), the modes table's sweeps, and the 32 meshes of the "Results at SDF 1"
# table (elements, errors, warnings, volume to 0.1 mm^3). For a change that may move quality:
# where a table differs, redo it from NEW's files (kept in WORK_DIR) and say so in the docs.
#
# Usage: scripts/quality_tables.sh OLD_BINARY NEW_BINARY [WORK_DIR]
#   The L3 CT comes from $VDBMESH_SHARED_DATA, else the data folder beside the checkout.
#   Exit 0: every table agrees; 1: some differ (listed); 2: bad usage or a missing input.
set -euo pipefail
if [ $# -lt 2 ] || [ $# -gt 3 ]; then
    echo "usage: scripts/quality_tables.sh OLD_BINARY NEW_BINARY [WORK_DIR]" >&2
    exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
repo=$(cd "$(dirname "$0")/.." && pwd)
data=${VDBMESH_SHARED_DATA:-$repo/../shared/data}
l3=$data/tptbox-l3-ct/sub-ct_label-22_ct.nii.gz
[ -e "$l3" ] || { echo "quality_tables: $l3 is missing" >&2; exit 2; }
if [ $# -eq 3 ]; then
    work=$(realpath -m "$3")
    mkdir -p "$work"
else
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
fi
cd "$work"
"$new" phantom vertebra --dims 256,256,53 --spacing 0.664,0.664,1.0 --noise 40 -o vert.nii.gz -q
# The SDF-1 table's rows (docs/quality.md "Results at SDF 1"), in its order.
rows=("--relax 0" "--relax 0 --warp 0.25" "--relax-shift 0" "--relax-shift 0 --warp 0.25"
    "--relax-shift 0.05" "--relax-shift 0.05 --warp 0.25" "" "--warp 0.25")
for side in old new; do
    bin=$old; [ $side = new ] && bin=$new
    "$bin" sweep "$l3" --iso 250 --paper -o $side-l3.csv -q
    "$bin" sweep "$l3" --iso 250 --paper --relax 0 -o $side-l3-relax0.csv -q
    "$bin" sweep vert.nii.gz --iso 150 --paper -o $side-vert.csv -q
    "$bin" sweep vert.nii.gz --iso 150 --paper --relax 0 -o $side-vert-relax0.csv -q
    for m in hex-tet hex-pyramid-tet tet; do
        for r in "" "--relax 0"; do
            tag=$m${r:+-relax0}
            # shellcheck disable=SC2086
            "$bin" sweep "$l3" --iso 250 --sdf 0,0.2,0.5,1 --mode $m $r -o $side-modes-l3-$tag.csv -q
            # shellcheck disable=SC2086
            "$bin" sweep vert.nii.gz --iso 150 --sdf 0,0.2,0.5,1 --mode $m $r -o $side-modes-vert-$tag.csv -q
        done
    done
    for i in "${!rows[@]}"; do
        for m in hex-tet tet; do
            # shellcheck disable=SC2086
            "$bin" mesh "$l3" --iso 250 --mode $m ${rows[$i]} -o $side-sdf1-$i-l3-$m.vtu \
                --report $side-sdf1-$i-l3-$m.json -q
            # shellcheck disable=SC2086
            "$bin" mesh vert.nii.gz --iso 150 --mode $m ${rows[$i]} -o $side-sdf1-$i-vert-$m.vtu \
                --report $side-sdf1-$i-vert-$m.json -q
        done
    done
done
differ=0
for f in old-*.csv; do
    if cmp -s "$f" "new-${f#old-}"; then
        echo "same     ${f#old-}"
    else
        echo "differs  ${f#old-}"
        diff "$f" "new-${f#old-}" | head -8 | sed 's/^/    /'
        differ=1
    fi
done
python3 - "${rows[@]}" <<'PY' || differ=1
import glob, json, sys
rows = sys.argv[1:]
bad = 0
for path in sorted(glob.glob("old-sdf1-*.json")):
    name = path[len("old-"):-len(".json")]
    row = int(name.split("-")[1])
    a, b = (json.load(open(p))["quality"] for p in (path, "new-" + path[len("old-"):]))
    key = lambda q: (q["elements"], q["errors"], q["warnings"], round(q["volume_mm3"], 1))
    same = key(a) == key(b)
    bad += not same
    pct = 100.0 * b["warnings"] / b["elements"]
    print(f"{'same' if same else 'differs':8s} {name:24s} [{rows[row] or 'defaults'}] "
          f"old {key(a)}, new {key(b)}: {pct:.3f}% warnings")
sys.exit(1 if bad else 0)
PY
exit $differ
