#!/usr/bin/env bash
# Meshes a fixed set of inputs with two vdbmesh binaries and reports which outputs differ.
# Output bytes are a contract: a change that alters them on purpose shows the differences with
# this script, any other change leaves it silent.
#
# Usage: scripts/compare_outputs.sh [--match-coordinates] OLD_BINARY NEW_BINARY [WORK_DIR]
#   WORK_DIR (default: a temporary folder, removed at the end) keeps old/ and new/ for a look.
#   --match-coordinates: a .inp or .vtu whose bytes differ is compared again as a mesh, nodes
#   and elements matched by coordinates whatever their ids (scripts/match_meshes.py); one that
#   is the same mesh up to numbering is listed as renumbered, with how many nodes sit elsewhere,
#   and does not count as differing. For a change that renumbers on purpose.
#   The real CT samples come from $VDBMESH_SHARED_DATA, else the data folder beside the checkout;
#   cases whose sample is missing are listed as not run.
#
# Ignored, and only these: the report's "timings_s", "profile", "peak_rss_mb" and "allocator"
# (they measure the machine, not the mesh), and the version after "vdbmesh " in headings and
# in the report's "version". Everything else, stdout excepted (it holds timings), is compared
# byte for byte. Exit 0: no output differs; 1: some differ (listed); 2: bad usage.
set -euo pipefail

match=0
if [ "${1:-}" = --match-coordinates ]; then
    match=1
    shift
fi
if [ $# -lt 2 ] || [ $# -gt 3 ]; then
    echo "usage: scripts/compare_outputs.sh [--match-coordinates] OLD_BINARY NEW_BINARY [WORK_DIR]" >&2
    exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
for b in "$old" "$new"; do
    [ -x "$b" ] || { echo "compare_outputs: $b: not an executable" >&2; exit 2; }
done
repo=$(cd "$(dirname "$0")/.." && pwd)
data=${VDBMESH_SHARED_DATA:-$repo/../shared/data}
if [ $# -eq 3 ]; then
    work=$(realpath -m "$3")
    rm -rf "$work/old" "$work/new" "$work/inputs"
else
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
fi
mkdir -p "$work/old" "$work/new" "$work/inputs"

# Phantoms: each binary writes its own (compared below); both mesh the old binary's.
phantoms=("vertebra --noise 40 --seed 7" "sphere --dims 40,40,40" "spine --dims 64,64,120 --noise 40")
for p in "${phantoms[@]}"; do
    name=${p%% *}
    for side in old new; do
        bin=$old; [ $side = new ] && bin=$new
        # shellcheck disable=SC2086
        "$bin" phantom $p -o "$work/$side/phantom_$name.nii.gz" -q
    done
    cp "$work/old/phantom_$name.nii.gz" "$work/inputs/$name.nii.gz"
done
# The spine in the other formats too (compressed, as every vdbmesh writes them), for the
# readers of each.
for ext in mha nhdr; do
    "$old" phantom spine --dims 64,64,120 --noise 40 -o "$work/inputs/spine.$ext" -q
done

l3=$data/tptbox-l3-ct/sub-ct_label-22_ct.nii.gz
l3_vert=$data/tptbox-l3-ct/sub-ct_seg-vert_label-22_msk.nii.gz
dicom=$data/totalseg-ct-dicom/dicom
in=$work/inputs

# NAME|ARGUMENTS (paths relative to the side's folder are outputs; inputs are absolute).
cases=(
    "vertebra_default|mesh $in/vertebra.nii.gz --iso 150 -o vertebra.inp --report vertebra.json"
    "vertebra_vtu|mesh $in/vertebra.nii.gz --iso 150 -o vertebra.vtu"
    "vertebra_vtu_compressed|mesh $in/vertebra.nii.gz --iso 150 -o vertebra_z.vtu --compress"
    "vertebra_msh|mesh $in/vertebra.nii.gz --iso 150 -o vertebra.msh"
    "vertebra_stl|mesh $in/vertebra.nii.gz --iso 150 -o vertebra.stl"
    "vertebra_ply|mesh $in/vertebra.nii.gz --iso 150 -o vertebra.ply"
    "vertebra_calculix|mesh $in/vertebra.nii.gz --iso 150 --dialect calculix --mode hex-pyramid-tet -o vertebra_ccx.inp"
    "vertebra_grids|mesh $in/vertebra.nii.gz --iso 150 -o vertebra_g.inp --grids vertebra_grids.vdb"
    "vertebra_bone|mesh $in/vertebra.nii.gz --iso 150 --bone-materials --density 0,0.001 --deck compression --displacement 0.1 --largest -o vertebra_bone.inp --report vertebra_bone.json"
    "sphere_modes_hex_tet|mesh $in/sphere.nii.gz -o sphere_hex_tet.inp --mode hex-tet --report sphere_hex_tet.json"
    "sphere_modes_hex_pyramid_tet|mesh $in/sphere.nii.gz -o sphere_hpt.inp --mode hex-pyramid-tet --report sphere_hpt.json"
    "sphere_modes_tet|mesh $in/sphere.nii.gz -o sphere_tet.inp --mode tet --report sphere_tet.json"
    "sphere_modes_voxel|mesh $in/sphere.nii.gz -o sphere_voxel.inp --mode voxel --report sphere_voxel.json"
    "sphere_order2|mesh $in/sphere.nii.gz -o sphere_o2.inp --order 2 --report sphere_o2.json"
    "sphere_warp_sdf|mesh $in/sphere.nii.gz -o sphere_warp.inp --warp 0.2 --sdf 0.5 --relax 2 --relax-shift 0.1"
    "sphere_torsion_ras|mesh $in/sphere.nii.gz -o sphere_torsion.inp --material 10000,0.3 --deck torsion --angle 1 --ras"
    "spine_default|mesh $in/spine.nii.gz --iso 150 -o spine.inp --report spine.json"
    "spine_mha|mesh $in/spine.mha --iso 150 -o spine_mha.inp --report spine_mha.json"
    "spine_nhdr|mesh $in/spine.nhdr --iso 150 -o spine_nhdr.vtu --largest"
    "spine_threads1|mesh $in/spine.nii.gz --iso 150 -o spine_t1.inp --threads 1"
    "spine_morphology|mesh $in/spine.nii.gz --iso 150 -o spine_close.inp --close 1 --smooth 0.5"
    "spine_sweep|sweep $in/spine.nii.gz --iso 150 -o spine_sweep.csv --plot spine_sweep.svg"
    "spine_sweep_no_islands|sweep $in/spine.nii.gz --iso 150 --sdf 0,1 --mode tet -o spine_sweep_tet.csv"
    "l3_default|mesh $l3 -o l3.inp --report l3.json"
    "l3_no_streaming|mesh $l3 -o l3_dense.inp --no-streaming --report l3_dense.json"
    "l3_order2|mesh $l3 -o l3_o2.inp --order 2 --largest"
    "l3_labels|mesh $l3 -o l3_label.inp --labels $l3_vert --label 22 --report l3_label.json"
    "l3_plates|mesh $l3 -o l3_plates.inp --largest --material 12000,0.3 --deck compression --displacement 0.05 --plates --dialect calculix --report l3_plates.json"
    "l3_roi_resample|mesh $l3 -o l3_roi.vtu --roi 5,5,5,60,40,60 --voxel-size 2 --hysteresis 150 --fill-cavities"
    "l3_sweep|sweep $l3 -o l3_sweep.csv"
    "dicom_default|mesh $dicom -o dicom.inp --report dicom.json"
    "dicom_tet|mesh $dicom -o dicom_tet.vtu --mode tet --iso 300"
)

differ=0; missing=0
note() { printf '%-34s %s\n' "$1" "$2"; }
for c in "${cases[@]}"; do
    name=${c%%|*}
    args=${c#*|}
    need=""
    for a in $args; do
        case $a in "$data"/*) [ -e "$a" ] || need=$a ;; esac
    done
    if [ -n "$need" ]; then
        note "$name" "not run: $need is missing"
        missing=$((missing + 1))
        continue
    fi
    for side in old new; do
        bin=$old; [ $side = new ] && bin=$new
        mkdir -p "$work/$side/$name"
        # shellcheck disable=SC2086
        (cd "$work/$side/$name" && "$bin" $args -q >stdout.txt 2>stderr.txt; echo $? >exit_code.txt) || true
        rm -f "$work/$side/$name/stdout.txt"
    done
done

# Normalizes the ignored parts away and compares every file of old/ with its twin in new/.
python3 - "$work/old" "$work/new" "$match" "$repo/scripts/match_meshes.py" <<'EOF' || differ=1
import json, os, re, subprocess, sys, difflib
old_root, new_root, match, matcher = sys.argv[1], sys.argv[2], sys.argv[3] == "1", sys.argv[4]
IGNORED = ("timings_s", "profile", "peak_rss_mb", "allocator", "version")
VERSION = re.compile(rb"vdbmesh \d+\.\d+\.\d+")

def files(root):
    out = set()
    for d, _, names in os.walk(root):
        for n in names:
            out.add(os.path.relpath(os.path.join(d, n), root))
    return out

def normalized(path):
    data = open(path, "rb").read()
    if path.endswith(".json"):
        try:
            doc = json.loads(data)
            for k in IGNORED:
                doc.pop(k, None)
            return json.dumps(doc, indent=1, sort_keys=True).encode()
        except ValueError:
            pass
    return VERSION.sub(b"vdbmesh VERSION", data)

bad = renumbered = 0
for rel in sorted(files(old_root) | files(new_root)):
    a, b = os.path.join(old_root, rel), os.path.join(new_root, rel)
    if not os.path.exists(a) or not os.path.exists(b):
        print(f"{rel:50s} only in {'old' if os.path.exists(a) else 'new'}")
        bad += 1
        continue
    x, y = normalized(a), normalized(b)
    if x == y:
        continue
    if match and rel.endswith((".inp", ".vtu")):
        run = subprocess.run([sys.executable, matcher, a, b], capture_output=True, text=True)
        if run.returncode == 0:
            renumbered += 1
            print(f"{rel:50s} renumbered: {run.stdout.strip()}")
            continue
        print(f"{rel:50s} differs as a mesh: {(run.stdout + run.stderr).strip()}")
        bad += 1
        continue
    bad += 1
    print(f"{rel:50s} differs ({len(x)} vs {len(y)} bytes)")
    try:
        xl, yl = x.decode().splitlines(), y.decode().splitlines()
    except UnicodeDecodeError:
        continue
    if len(xl) + len(yl) > 40000:  # difflib is quadratic in the worst case: the first difference
        first = next((i for i, (p, q) in enumerate(zip(xl, yl)) if p != q), min(len(xl), len(yl)))
        for side, lines in (("old", xl), ("new", yl)):
            print(f"    first difference at line {first + 1}, {side}: " + (lines[first][:140] if first < len(lines) else "(end)"))
        continue
    for i, line in enumerate(difflib.unified_diff(xl, yl, "old", "new", n=1, lineterm="")):
        if i >= 24:
            print("    ...")
            break
        print("    " + line[:160])
total = len(files(old_root))
print(f"compare_outputs: {total} files, {bad} differ" + (f", {renumbered} renumbered" if match else ""))
sys.exit(1 if bad else 0)
EOF
[ $missing -eq 0 ] || echo "compare_outputs: $missing case(s) not run (samples missing)"
exit $differ
