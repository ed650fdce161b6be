#!/usr/bin/env bash
# Benchmarks (never part of the tests): the mesher alone with Google Benchmark, and the whole
# CLI run (read, mesh, write) with its wall time and peak RSS. Quote medians; machines are noisy.
# Usage: scripts/bench.sh [repetitions]   (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
bash scripts/setup.sh
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DVDBMESH_BENCH=ON -DVDBMESH_BUILD_TESTS=OFF >/dev/null
cmake --build build-bench -j "${VDBMESH_JOBS:-2}" --target vdbmesh vdbmesh_bench

echo "== mesher alone (Google Benchmark, median of $reps) =="
build-bench/vdbmesh_bench --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
    --benchmark_filter='.*' 2>/dev/null | grep -E "Benchmark|median"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build-bench/vdbmesh phantom vertebra --dims 256,256,256 --noise 40 -o "$work/vertebra256.nii.gz" -q
build-bench/vdbmesh phantom spine --dims 160,160,400 --noise 40 -o "$work/spine.nii.gz" -q

# One JSON field as a number.
field() { grep -o "\"$2\": *[0-9.e+-]*" "$1" | head -1 | sed 's/.*: *//'; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

echo "== whole run: vdbmesh mesh ... -o X.inp (median of $reps) =="
printf "%-22s %8s %10s %12s %14s %10s\n" input threads elements "wall s" "elements/s" "RSS MB"
for input in vertebra256 spine; do
    for threads in 1 2; do
        walls=(); rss=(); elements=0
        for ((r = 0; r < reps; r++)); do
            build-bench/vdbmesh mesh "$work/$input.nii.gz" --iso 150 --threads "$threads" \
                -o "$work/out.inp" --report "$work/r.json" -q
            walls+=("$(field "$work/r.json" total)")
            rss+=("$(field "$work/r.json" peak_rss_mb)")
            elements=$(field "$work/r.json" elements)
        done
        wall=$(printf "%s\n" "${walls[@]}" | median)
        mem=$(printf "%s\n" "${rss[@]}" | median)
        printf "%-22s %8d %10d %12.3f %14.0f %10.0f\n" "$input" "$threads" "$elements" "$wall" \
            "$(awk -v e="$elements" -v w="$wall" 'BEGIN {print e / w}')" "$mem"
    done
done
