#!/usr/bin/env bash
# Benchmark of reading a scan in each input format: the same voxels (the spine phantom,
# 512x512x1000 floats, 1 GB) as .nii, .nii.gz, uncompressed and compressed MetaImage and NRRD,
# meshed with the default options at iso 150 (`--profile`). The `read` stage is read + grid:
# every format is streamed slice by slice into the sparse grid (stream_scan.h). One row more:
# the uncompressed MetaImage read whole (`--no-streaming`), as every format but NIfTI was
# before. Medians of the repetitions; ratios against the NIfTI file of the same compression.
# Usage: scripts/bench_formats.sh [repetitions] [vdbmesh binary]   (defaults 5, build-bench's)
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
bin=${2:-build-bench/vdbmesh}
if [ $# -lt 2 ]; then
    cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DVDBMESH_BENCH=ON \
        -DVDBMESH_BUILD_TESTS=OFF >/dev/null
    cmake --build build-bench -j "${VDBMESH_JOBS:-2}" --target vdbmesh >/dev/null
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
phantom=(phantom spine --dims 512,512,1000 --spacing 0.5,0.5,0.5 --noise 40 -q)
# One folder an input: ITK's NIfTI reader would read x.nii for x.nii.gz, and a detached
# MetaImage and NRRD would both name x.raw.
for input in spine.nii spine.mhd spine.nhdr spine.nii.gz spine.mha spine.nrrd; do
    mkdir "$work/${input#spine.}"
    extra=()
    case $input in *.mhd | *.nhdr) extra=(--uncompressed) ;; esac
    "$bin" "${phantom[@]}" -o "$work/${input#spine.}/$input" "${extra[@]}"
done

# The report's profile: a stage's wall seconds, the total's, the peak RSS.
profiled() {
    python3 -c 'import json, sys
r = json.load(open(sys.argv[1]))["profile"]
wall = {s["stage"]: s["wall_s"] for s in r["stages"]}
print(wall["read"] + wall.get("grid", 0), r["total_wall_s"], r["peak_rss_mb"])' "$1"
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

echo "== read + grid by input format: spine 512x512x1000 float, iso 150, default options, median of $reps =="
printf "%-28s %12s %10s %10s %10s %12s\n" input "read+grid s" ratio "total s" "RSS MB" "file MB"
declare -A base
for entry in nii/spine.nii mhd/spine.mhd nhdr/spine.nhdr "mhd/spine.mhd --no-streaming" \
    nii.gz/spine.nii.gz mha/spine.mha nrrd/spine.nrrd; do
    read -r input extra <<<"$entry"
    reads=(); totals=(); rss=()
    for ((r = 0; r < reps; r++)); do
        rm -f "$work/out.inp"
        # shellcheck disable=SC2086
        "$bin" mesh "$work/$input" --iso 150 $extra -o "$work/out.inp" --report "$work/r.json" \
            --profile -q >/dev/null
        read -r t total mem <<<"$(profiled "$work/r.json")"
        reads+=("$t"); totals+=("$total"); rss+=("$mem")
    done
    t=$(printf "%s\n" "${reads[@]}" | median)
    # Against the NIfTI file of the same compression: the first row of each kind.
    kind=plain
    case $input in *.gz | *.mha | *.nrrd) kind=compressed ;; esac
    [ -z "${base[$kind]:-}" ] && base[$kind]=$t
    size=$(du -sb "$work/${input%%/*}" | cut -f1)
    printf "%-28s %12.3f %9.2fx %10.3f %10.0f %12.1f\n" "$input${extra:+ $extra}" "$t" \
        "$(awk -v a="$t" -v b="${base[$kind]}" 'BEGIN {print a / b}')" \
        "$(printf "%s\n" "${totals[@]}" | median)" "$(printf "%s\n" "${rss[@]}" | median)" \
        "$(awk -v s="$size" 'BEGIN {print s / 1e6}')"
done
