#!/usr/bin/env bash
# Slabs against none (`mesh --slabs N`, docs/design.md §10), never part of the tests: per input
# and slab count one default run's wall time and peak RSS (the report's), and whether its file
# is the unsliced run's byte for byte. The spine and the 300^3 trabecular core of bench.sh;
# with --big also the 600^3 trabecular core (about 8 GB and 6 minutes a run).
# Usage: scripts/bench_slabs.sh [--big]   (Release build in build-bench/, 2 threads)
set -euo pipefail
cd "$(dirname "$0")/.."
big=0
[ "${1:-}" = --big ] && big=1
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DVDBMESH_BUILD_TESTS=OFF >/dev/null
cmake --build build-bench -j "${VDBMESH_JOBS:-2}" --target vdbmesh
cli=build-bench/vdbmesh
work=$(mktemp -d -p "${VDBMESH_BENCH_DIR:-$PWD}")
trap 'rm -rf "$work"' EXIT
$cli phantom spine --dims 512,512,1000 --spacing 0.5,0.5,0.5 --noise 40 -o "$work/spine512.nii" -q
$cli phantom trabecular --dims 300,300,300 --noise 40 --type int16 -o "$work/trabecular300.nii" -q
inputs=(spine512.nii:150 trabecular300.nii:500)
if [ "$big" -eq 1 ]; then
    $cli phantom trabecular --dims 600,600,600 --noise 40 --type int16 --bone-fraction 0.23 \
        -o "$work/trabecular600.nii" -q
    inputs+=(trabecular600.nii:500)
fi

field() { grep -o "\"$2\": *[0-9.e+-]*" "$1" | head -1 | sed 's/.*: *//'; }
printf '%-20s %6s %9s %9s %11s %7s  %s\n' input slabs wall_s peak_mb peak/whole wall/x same
for entry in "${inputs[@]}"; do
    input=${entry%%:*} iso=${entry##*:}
    whole_peak="" whole_wall=""
    for slabs in 0 1 2 4 7 8; do
        out="$work/out$slabs.vtu"
        start=$(date +%s.%N)
        $cli mesh "$work/$input" --iso "$iso" --threads 2 --slabs "$slabs" -q -o "$out" \
            --report "$work/r.json"
        wall=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }')
        peak=$(field "$work/r.json" peak_rss_mb)
        if [ "$slabs" -eq 0 ]; then
            whole_peak=$peak whole_wall=$wall same=-
            mv "$out" "$work/whole.vtu"
        else
            same=$(cmp -s "$out" "$work/whole.vtu" && echo yes || echo NO)
            rm -f "$out"
        fi
        printf '%-20s %6s %9s %9.0f %11.2f %7.2f  %s\n' "$input" "$slabs" "$wall" "$peak" \
            "$(awk -v a="$peak" -v b="$whole_peak" 'BEGIN { print a / b }')" \
            "$(awk -v a="$wall" -v b="$whole_wall" 'BEGIN { print a / b }')" "$same"
    done
    rm -f "$work/whole.vtu"
done
